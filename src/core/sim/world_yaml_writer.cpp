// Writing a World as YAML (format in worlds/README.md), the inverse of world_yaml.cpp's reader.
#include <cstdio>
#include <sstream>
#include <string>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
// 17 significant digits: the shortest width that gives every double back exactly; "%.17g" keeps
// the output independent of the stream's locale and flags.
std::string num(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buffer;
}

// A double-quoted YAML scalar, so names and descriptions never turn into numbers, booleans or
// syntax.
std::string quoted(const std::string& text)
{
  std::string out = "\"";
  for (const char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\x%02x", static_cast<unsigned char>(c));
          out += buffer;
        }
        else
        {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string point(const Vec2& p)
{
  return "[" + num(p.x) + ", " + num(p.y) + "]";
}
}  // namespace

std::string worldToYaml(const World& world)
{
  std::ostringstream out;
  out << "name: " << quoted(world.name) << "\n";
  if (!world.description.empty())
  {
    out << "description: " << quoted(world.description) << "\n";
  }
  out << "walls:\n";
  for (const Wall& w : world.walls)
  {
    out << "  - {name: " << quoted(w.name) << ", box: {center: " << point(w.center) << ", size: " << point(w.size)
        << ", yaw: " << num(w.yaw) << "}}\n";
  }
  out << "starts:\n";
  for (const Start& s : world.starts)
  {
    out << "  - {name: " << quoted(s.name) << ", pose: [" << num(s.pose.x) << ", " << num(s.pose.y) << ", "
        << num(s.pose.yaw) << "]}\n";
  }
  if (!world.regions.empty())
  {
    out << "regions:\n";
    for (const Region& r : world.regions)
    {
      out << "  - {name: " << quoted(r.name) << ", polygon: [";
      for (std::size_t i = 0; i < r.polygon.size(); ++i)
      {
        out << (i ? ", " : "") << point(r.polygon[i]);
      }
      out << "]}\n";
    }
  }
  if (!world.lap.empty())
  {
    out << "lap: [";
    for (std::size_t i = 0; i < world.lap.size(); ++i)
    {
      out << (i ? ", " : "") << quoted(world.lap[i]);
    }
    out << "]\n";
  }
  if (world.task)
  {
    out << "task:\n"
        << "  behaviour: " << quoted(world.task->behaviour) << "\n"
        << "  start: " << quoted(world.task->start) << "\n"
        << "  goal: " << quoted(world.task->goal) << "\n"
        << "  time_limit: " << num(world.task->time_limit) << "\n";
  }
  return out.str();
}

}  // namespace wallfollow_rl

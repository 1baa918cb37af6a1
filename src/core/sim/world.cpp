#include "wallfollow_rl/world.hpp"

#include <cmath>

namespace wallfollow_rl
{

std::array<Vec2, 4> Wall::corners() const
{
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double hx = 0.5 * size.x;
  const double hy = 0.5 * size.y;
  const std::array<Vec2, 4> local = {{{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}};
  std::array<Vec2, 4> out;
  for (std::size_t i = 0; i < 4; ++i)
  {
    out[i] = {center.x + c * local[i].x - s * local[i].y, center.y + s * local[i].x + c * local[i].y};
  }
  return out;
}

bool Wall::contains(double x, double y) const
{
  const double dx = x - center.x;
  const double dy = y - center.y;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return std::abs(c * dx + s * dy) < 0.5 * size.x && std::abs(-s * dx + c * dy) < 0.5 * size.y;
}

bool Region::contains(double x, double y) const
{
  // Even-odd rule: count crossings of a ray towards +x.
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x)
    {
      inside = !inside;
    }
  }
  return inside;
}

const Start* World::findStart(const std::string& name) const
{
  for (const Start& s : starts)
  {
    if (s.name == name)
    {
      return &s;
    }
  }
  return nullptr;
}

const Region* World::findRegion(const std::string& name) const
{
  for (const Region& g : regions)
  {
    if (g.name == name)
    {
      return &g;
    }
  }
  return nullptr;
}

std::string resolveWorldPath(const std::string& world, const std::string& worlds_dir, const std::string& base_dir)
{
  const bool bare = world.find('/') == std::string::npos && world.find('.') == std::string::npos;
  if (bare && !world.empty())
  {
    return worlds_dir + "/" + world + ".yaml";
  }
  if (!world.empty() && world[0] != '/' && !base_dir.empty())
  {
    return base_dir + "/" + world;
  }
  return world;
}

}  // namespace wallfollow_rl

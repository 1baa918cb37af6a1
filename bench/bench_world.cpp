// Deterministic large worlds for bench_scan and train_fast (bench/README.md):
//   tiles N:    N copies of worlds/paper.yaml's arena in a grid, 1 m apart, each with a round
//               pillar (radius 0.15 m) at (5, 3) of its tile: 7 walls and a circle per tile, and
//               around the robot the same as in paper.yaml (walls outside its room are hidden).
//               Starts: paper.yaml's eight in the first tile and in the last.
//   rooms R C:  R x C rooms of 4 x 4 m, 0.1 m walls on the tile lines with a 1 m doorway in the
//               middle of every inner wall, a pillar in every room: 5 walls and circles per room,
//               and beams that reach through the doorways into the rooms beyond.
//               Starts: up to 16 rooms, 0.5 m from the room's south wall, heading east.
// Usage: bench_world tiles N [out.yaml] | bench_world rooms ROWS COLS [out.yaml]  (YAML on stdout
// without a file)
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "wallfollow_rl/world.hpp"

namespace
{
namespace wf = wallfollow_rl;

constexpr double kRoom = 4.0;       // m, tile line to tile line
constexpr double kThickness = 0.1;  // m
constexpr double kDoor = 1.0;       // m

// A wall along a tile line from (x1, y1) to (x2, y2), as a segment with the walls' thickness.
wf::Wall segment(const std::string& name, double x1, double y1, double x2, double y2)
{
  wf::Wall w;
  w.name = name;
  w.center = { 0.5 * (x1 + x2), 0.5 * (y1 + y2) };
  const bool along_x = y1 == y2;
  const double length = along_x ? std::abs(x2 - x1) : std::abs(y2 - y1);
  w.size = { along_x ? length + kThickness : kThickness, along_x ? kThickness : length + kThickness };
  return w;
}

wf::World tiles(int count)
{
  const wf::World paper = wf::loadWorld(std::string(WORLDS_DIR) + "/paper.yaml");
  wf::World w;
  w.name = "tiles_" + std::to_string(count);
  w.description = "bench_world: " + std::to_string(count) + " copies of paper.yaml's arena with a pillar each";
  int cols = 1;
  while (cols * cols < count)
    ++cols;
  for (int t = 0; t < count; ++t)
  {
    const double dx = (t % cols) * 9.2;  // the arena spans [-0.1, 8.1] x [-0.1, 6.1]; 1 m between
    const double dy = (t / cols) * 7.2;
    const std::string suffix = "_t" + std::to_string(t);
    for (wf::Wall wall : paper.walls)
    {
      wall.name += suffix;
      wall.center = { wall.center.x + dx, wall.center.y + dy };
      w.walls.push_back(wall);
    }
    w.circles.push_back({ "pillar" + suffix, { 5.0 + dx, 3.0 + dy }, 0.15 });
    if (t == 0 || t == count - 1)
    {
      for (wf::Start s : paper.starts)
      {
        s.name += suffix;
        s.pose = { s.pose.x + dx, s.pose.y + dy, s.pose.yaw };
        w.starts.push_back(s);
      }
    }
  }
  return w;
}

wf::World rooms(int rows, int cols)
{
  wf::World w;
  w.name = "rooms_" + std::to_string(rows) + "x" + std::to_string(cols);
  w.description = "bench_world: a grid of 4 x 4 m rooms with doorways and a pillar each";
  const double gap = 0.5 * (kRoom - kDoor);  // wall on either side of a doorway
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      const double x = c * kRoom;
      const double y = r * kRoom;
      const std::string id = std::to_string(r) + "_" + std::to_string(c);
      if (r == 0)
        w.walls.push_back(segment("south_" + id, x, y, x + kRoom, y));
      if (c == 0)
        w.walls.push_back(segment("west_" + id, x, y, x, y + kRoom));
      if (r == rows - 1)
      {
        w.walls.push_back(segment("north_" + id, x, y + kRoom, x + kRoom, y + kRoom));
      }
      else
      {
        w.walls.push_back(segment("north_" + id + "_a", x, y + kRoom, x + gap, y + kRoom));
        w.walls.push_back(segment("north_" + id + "_b", x + kRoom - gap, y + kRoom, x + kRoom, y + kRoom));
      }
      if (c == cols - 1)
      {
        w.walls.push_back(segment("east_" + id, x + kRoom, y, x + kRoom, y + kRoom));
      }
      else
      {
        w.walls.push_back(segment("east_" + id + "_a", x + kRoom, y, x + kRoom, y + gap));
        w.walls.push_back(segment("east_" + id + "_b", x + kRoom, y + kRoom - gap, x + kRoom, y + kRoom));
      }
      // Off-centre and varying from room to room, clear of the start's path along the south wall.
      const double k = static_cast<double>((r * 7 + c * 3) % 5);
      w.circles.push_back({ "pillar_" + id, { x + 1.2 + 0.35 * k, y + 2.2 + 0.2 * k }, 0.15 });
    }
  }
  const int rooms_total = rows * cols;
  const int starts = rooms_total < 16 ? rooms_total : 16;
  for (int s = 0; s < starts; ++s)
  {
    const int room = s * rooms_total / starts;
    const double x = (room % cols) * kRoom;
    const double y = (room / cols) * kRoom;
    w.starts.push_back({ "room_" + std::to_string(room), { x + 0.8, y + 0.5, 0.0 } });
  }
  return w;
}
}  // namespace

int main(int argc, char** argv)
{
  const auto count = [](const char* text, long max) {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    return *end == '\0' && v >= 1 && v <= max ? static_cast<int>(v) : 0;
  };
  const std::string kind = argc > 1 ? argv[1] : "";
  const int args = kind == "tiles" ? 3 : 4;  // the kind and its numbers
  const bool ok = (kind == "tiles" && argc >= 3 && argc <= 4 && count(argv[2], 1000) > 0) ||
                  (kind == "rooms" && argc >= 4 && argc <= 5 && count(argv[2], 100) > 0 && count(argv[3], 100) > 0);
  if (!ok)
  {
    std::fprintf(stderr,
                 "usage: bench_world tiles N [out.yaml]   (1..1000 copies of paper.yaml)\n"
                 "       bench_world rooms ROWS COLS [out.yaml]   (1..100 rooms each way)\n");
    return 2;
  }
  try
  {
    const wf::World world =
        kind == "tiles" ? tiles(count(argv[2], 1000)) : rooms(count(argv[2], 100), count(argv[3], 100));
    // Parsed back, so the file is known to load (and its starts to pass the footprint rule).
    const std::string yaml = wf::worldToYaml(world);
    wf::parseWorld(yaml, "bench_world");
    if (argc > args)
    {
      std::ofstream(argv[args]) << yaml;
    }
    else
    {
      std::fputs(yaml.c_str(), stdout);
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_world: %s\n", e.what());
    return 1;
  }
}

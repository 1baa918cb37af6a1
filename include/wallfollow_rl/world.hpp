// A simulator world read from YAML (format in worlds/README.md): wall rectangles, round walls,
// named start poses, named regions, an optional lap and an optional behaviour task. Loading validates
// everything and names the file and the field of the first problem.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/pose2d.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{

// Every coordinate of a world (wall extents, starts, regions) lies within +-kMaxWorldCoordinate
// (m) of the origin: far beyond any room, and small enough that lengths, corners and ray hits stay
// exact to well under a millimetre. A reset pose is held to the same range.
constexpr double kMaxWorldCoordinate = 1000.0;
// A world file (or text given to parseWorld) may hold at most this many bytes: a hand-written or
// generated world is a few kB; a megabyte of YAML (about 16,000 walls) parses in about 1.5 s.
constexpr std::size_t kMaxWorldFileBytes = 1U << 20U;

// The message reads "<file>: <field>: <problem>", e.g. "worlds/x.yaml: walls[3].thickness: must be > 0".
using WorldError = ConfigError;

// Every wall, whether written as a thick segment or as a box, becomes an oriented rectangle.
struct Wall
{
  std::string name;
  Vec2 center;
  Vec2 size;         // full extent along the wall's own x and y axes (m)
  double yaw = 0.0;  // rad
  // Corners in CCW order, so that edge i runs corners[i] -> corners[(i+1)%4] with the outside on
  // its right.
  std::array<Vec2, 4> corners() const;
  bool contains(double x, double y) const;
  // True when the interiors overlap (separating-axis test); rectangles that only touch do not.
  bool overlaps(const Wall& other) const;
};

// The robot's footprint at `pose` (base_footprint in the world frame) as a rectangle: x in
// [x_min, x_max] and y in [-half_width, half_width] in the robot's frame.
Wall footprintAt(const Pose2D& pose, double x_min, double x_max, double half_width);

// A round wall (a pillar, a table leg, a bin): an upright cylinder, as tall as every wall.
struct Circle
{
  std::string name;
  Vec2 center;
  double radius = 0.0;  // m, > 0
  bool contains(double x, double y) const
  {
    const double dx = x - center.x;
    const double dy = y - center.y;
    return dx * dx + dy * dy < radius * radius;
  }
  // True when the interiors overlap; a rectangle that only touches the circle does not.
  bool overlaps(const Wall& rectangle) const;
};

struct Start
{
  std::string name;
  Pose2D pose;
};

struct Region
{
  std::string name;
  // A box is stored as its four corners, so every region is a simple polygon.
  std::vector<Vec2> polygon;
  bool contains(double x, double y) const;
};

struct Task
{
  std::string behaviour;  // straight | inside_corner | outside_corner | i_turn | u_turn
  std::string start;
  std::string goal;
  double time_limit = 0.0;  // s of simulated time
};

struct World
{
  std::string name;
  std::string description;
  std::string source;  // the file it came from (or the label given to parseWorld)
  std::vector<Wall> walls;
  // Round walls (`circle:` entries of `walls:`); their names are unique together with the walls'.
  std::vector<Circle> circles;
  std::vector<Start> starts;
  std::vector<Region> regions;
  std::vector<std::string> lap;
  std::optional<Task> task;

  const Start* findStart(const std::string& name) const;
  const Region* findRegion(const std::string& name) const;
};

// Throws WorldError naming `path` when the file is missing, not a regular file, larger than
// kMaxWorldFileBytes, binary (holds a NUL byte), not YAML, or not a valid world. A valid world has
// every coordinate within +-kMaxWorldCoordinate and every start with the robot's whole default
// footprint (RobotConfig) clear of every wall and circle.
World loadWorld(const std::string& path);
// Same validation on YAML text; `source` names the text in error messages.
World parseWorld(const std::string& yaml_text, const std::string& source);
// The world as YAML that parseWorld reads back to the same walls, circles, starts, regions, lap and
// task (numbers with 17 significant digits, so doubles survive exactly). Every wall is written as a
// box with its yaw, after it every circle, and every region as a polygon, the forms that carry any
// orientation.
std::string worldToYaml(const World& world);

// `world` is either a bare name ("paper" -> <worlds_dir>/paper.yaml) or a path; a relative path
// is taken relative to `base_dir` (the directory the user launched from) when that is not empty.
std::string resolveWorldPath(const std::string& world, const std::string& worlds_dir, const std::string& base_dir);

}  // namespace wallfollow_rl

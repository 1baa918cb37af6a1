// A simulator world read from YAML (format in worlds/README.md): wall rectangles, named start
// poses, named regions, an optional lap and an optional behaviour task. Loading validates
// everything and names the file and the field of the first problem.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/pose2d.hpp"

namespace wallfollow_rl
{

// The message reads "<file>: <field>: <problem>", e.g. "worlds/x.yaml: walls[3].thickness: must be > 0".
class WorldError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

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
  std::vector<Start> starts;
  std::vector<Region> regions;
  std::vector<std::string> lap;
  std::optional<Task> task;

  const Start* findStart(const std::string& name) const;
  const Region* findRegion(const std::string& name) const;
};

// Throws WorldError naming `path` when the file is missing, not YAML, or not a valid world.
World loadWorld(const std::string& path);
// Same validation on YAML text; `source` names the text in error messages.
World parseWorld(const std::string& yaml_text, const std::string& source);
// The world as YAML that parseWorld reads back to the same walls, starts, regions, lap and task
// (numbers with 17 significant digits, so doubles survive exactly). Every wall is written as a
// box with its yaw and every region as a polygon, the forms that carry any orientation.
std::string worldToYaml(const World& world);

// `world` is either a bare name ("paper" -> <worlds_dir>/paper.yaml) or a path; a relative path
// is taken relative to `base_dir` (the directory the user launched from) when that is not empty.
std::string resolveWorldPath(const std::string& world, const std::string& worlds_dir, const std::string& base_dir);

}  // namespace wallfollow_rl

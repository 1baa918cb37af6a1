// The generator's config validation and the footprint clearance its starts are checked with (also
// used by the tests, so "clear of every wall" means one thing).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world_generator.hpp"

namespace wallfollow_rl
{
namespace
{
void check(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("WorldGeneratorConfig: " + what);
}

void range(double lo, double hi, const std::string& name)
{
  check(lo > 0.0 && lo <= hi, name + "_min must be > 0 and <= " + name + "_max");
}

double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}
}  // namespace

void validateWorldGeneratorConfig(const WorldGeneratorConfig& c)
{
  range(c.room_length_min, c.room_length_max, "room_length");
  range(c.room_width_min, c.room_width_max, "room_width");
  range(c.stub_length_min, c.stub_length_max, "stub_length");
  range(c.stub_thickness_min, c.stub_thickness_max, "stub_thickness");
  range(c.thick_wall_thickness_min, c.thick_wall_thickness_max, "thick_wall_thickness");
  range(c.block_length_min, c.block_length_max, "block_length");
  range(c.block_depth_min, c.block_depth_max, "block_depth");
  range(c.corridor_width_min, c.corridor_width_max, "corridor_width");
  range(c.corridor_depth_min, c.corridor_depth_max, "corridor_depth");
  range(c.corridor_wall_thickness_min, c.corridor_wall_thickness_max, "corridor_wall_thickness");
  range(c.notch_size_min, c.notch_size_max, "notch_size");
  check(c.corridors_min >= 1 && c.corridors_min <= c.corridors_max, "need 1 <= corridors_min <= corridors_max");
  check(c.side_features_min >= 0 && c.side_features_min <= c.side_features_max,
        "need 0 <= side_features_min <= side_features_max");
  check(c.starts_min >= 1 && c.starts_min <= c.starts_max, "need 1 <= starts_min <= starts_max");
  check(c.outer_wall_thickness > 0.0, "outer_wall_thickness must be > 0");
  check(c.wall_distance > 0.0, "wall_distance must be > 0");
  check(c.min_gap > 0.0, "min_gap must be > 0");
  check(c.start_clearance >= 0.0 && c.start_end_margin >= 0.0, "start_clearance and start_end_margin must be >= 0");
  check(c.max_translation >= 0.0, "max_translation must be >= 0");
  check(c.world_attempts >= 1 && c.placement_attempts >= 1, "world_attempts and placement_attempts must be >= 1");
}

double footprintClearance(const World& world, const Pose2D& pose)
{
  const RobotConfig robot;
  const Wall footprint = footprintAt(pose, robot.footprint_x_min, robot.footprint_x_max, robot.footprint_half_width);
  const std::array<Vec2, 4> f = footprint.corners();
  double nearest = std::numeric_limits<double>::infinity();
  for (const Wall& wall : world.walls)
  {
    const std::array<Vec2, 4> w = wall.corners();
    if (footprint.overlaps(wall))
      return 0.0;
    // Disjoint convex polygons: the nearest pair of points has a corner of one of them.
    for (std::size_t i = 0; i < 4; ++i)
    {
      for (std::size_t j = 0; j < 4; ++j)
      {
        nearest =
            std::min({ nearest, pointSegment(f[i], w[j], w[(j + 1) % 4]), pointSegment(w[j], f[i], f[(i + 1) % 4]) });
      }
    }
  }
  return nearest;
}

}  // namespace wallfollow_rl

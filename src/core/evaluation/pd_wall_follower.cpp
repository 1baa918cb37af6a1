#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/pose2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallfollow_rl
{

std::string toString(PdMode mode)
{
  switch (mode)
  {
    case PdMode::front_blocked:
      return "front_blocked";
    case PdMode::wall_lost:
      return "wall_lost";
    case PdMode::follow_wall:
      return "follow_wall";
    case PdMode::circle_end:
      return "circle_end";
  }
  return "unknown";
}

PdWallFollower::PdWallFollower(const PdWallFollowerConfig& config) : config_(config)
{
  const PdWallFollowerConfig& c = config;
  if (!(c.linear_speed > 0.0) || !(c.max_angular > 0.0))
  {
    throw std::invalid_argument("pd_wall_follower linear_speed and max_angular must be positive");
  }
  if (!(c.kp >= 0.0) || !(c.kd >= 0.0))
  {
    throw std::invalid_argument("pd_wall_follower gains kp and kd must not be negative");
  }
  if (!(c.wall_distance > 0.0) || !(c.front_turn_distance > 0.0) || !(c.lost_distance > c.wall_distance) ||
      !(c.search_radius > 0.0) || !(c.fit_radius > 0.0) || !(c.corridor_left >= 0.0) ||
      !(c.corridor_wall_distance > 0.0))
  {
    throw std::invalid_argument("pd_wall_follower distances must be positive and lost_distance above wall_distance");
  }
}

PdCommand PdWallFollower::compute(const ScanView& scan) const
{
  const PdWallFollowerConfig& c = config_;
  PdCommand cmd;
  cmd.v = c.linear_speed;
  cmd.distance = scan.range_max;
  cmd.target = c.wall_distance;

  if (sectorMin(scan, c.front) < c.front_turn_distance)
  {
    cmd.mode = PdMode::front_blocked;
    cmd.w = c.max_angular;
    return cmd;
  }

  // Every return of the right sector may belong to the segment; the nearest must be within
  // lost_distance.
  const NearestWall wall = nearestWall(scan, c.right, std::numeric_limits<double>::infinity(), c.fit_radius, 1);
  if (!wall.found || wall.nearest_range >= c.lost_distance)
  {
    cmd.mode = PdMode::wall_lost;
    cmd.w = -c.linear_speed / c.search_radius;
    return cmd;
  }

  const bool is_end = wall.is_end;
  const Vec2 q = wall.point;
  cmd.distance = std::hypot(q.x, q.y);
  cmd.bearing = normalizeAngle(std::atan2(q.y, q.x) + M_PI / 2.0);
  cmd.mode = is_end ? PdMode::circle_end : PdMode::follow_wall;
  if (sectorMin(scan, c.left) < c.corridor_left)
  {
    cmd.target = std::min(c.wall_distance, c.corridor_wall_distance);
  }
  const double feed_forward = is_end ? -c.linear_speed / std::max(cmd.distance, 1e-3) : 0.0;
  const double w = feed_forward - c.kp * (cmd.distance - cmd.target) + c.kd * cmd.bearing;
  cmd.w = std::clamp(w, -c.max_angular, c.max_angular);
  return cmd;
}

}  // namespace wallfollow_rl

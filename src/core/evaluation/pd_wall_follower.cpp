#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/pose2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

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

  std::vector<Vec2> right;
  std::size_t nearest = 0;
  double nearest_range = c.lost_distance;
  for (std::size_t i : sectorBeams(scan, c.right))
  {
    const float r = scan.ranges[i];
    if (!isReturn(r, scan.range_min, scan.range_max))
    {
      continue;
    }
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    if (r < nearest_range)
    {
      nearest_range = r;
      nearest = right.size();
    }
    right.push_back(Vec2{ r * std::cos(a), r * std::sin(a) });
  }
  if (nearest_range >= c.lost_distance)
  {
    cmd.mode = PdMode::wall_lost;
    cmd.w = -c.linear_speed / c.search_radius;
    return cmd;
  }

  const Vec2 p0 = right[nearest];
  std::vector<Vec2> segment;
  for (const Vec2& p : right)
  {
    if (std::hypot(p.x - p0.x, p.y - p0.y) <= c.fit_radius)
    {
      segment.push_back(p);
    }
  }
  bool is_end = true;
  const Vec2 q = segment.size() >= kMinSegmentPoints ? nearestOnWallSegment(segment, &is_end) : p0;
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

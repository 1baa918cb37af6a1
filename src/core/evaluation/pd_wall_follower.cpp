#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/pose2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace wallfollow_rl
{
namespace
{
struct Point
{
  double x = 0.0;
  double y = 0.0;
};

// Fewer returns than this near the nearest one cannot give a line direction.
constexpr std::size_t kMinFitPoints = 3;

// The point of the wall segment through `pts` nearest to the scanner, and whether it is an end.
Point nearestOnSegment(const std::vector<Point>& pts, bool* is_end)
{
  double cx = 0.0;
  double cy = 0.0;
  for (const Point& p : pts)
  {
    cx += p.x;
    cy += p.y;
  }
  cx /= static_cast<double>(pts.size());
  cy /= static_cast<double>(pts.size());
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (const Point& p : pts)
  {
    sxx += (p.x - cx) * (p.x - cx);
    syy += (p.y - cy) * (p.y - cy);
    sxy += (p.x - cx) * (p.y - cy);
  }
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double ux = std::cos(theta);
  const double uy = std::sin(theta);
  double t_min = 0.0;
  double t_max = 0.0;
  for (const Point& p : pts)
  {
    const double t = (p.x - cx) * ux + (p.y - cy) * uy;
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
  }
  const double t_foot = -(cx * ux + cy * uy);
  const double t = std::clamp(t_foot, t_min, t_max);
  *is_end = t != t_foot;
  return Point{ cx + t * ux, cy + t * uy };
}
}  // namespace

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

  std::vector<Point> right;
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
    right.push_back(Point{ r * std::cos(a), r * std::sin(a) });
  }
  if (nearest_range >= c.lost_distance)
  {
    cmd.mode = PdMode::wall_lost;
    cmd.w = -c.linear_speed / c.search_radius;
    return cmd;
  }

  const Point p0 = right[nearest];
  std::vector<Point> segment;
  for (const Point& p : right)
  {
    if (std::hypot(p.x - p0.x, p.y - p0.y) <= c.fit_radius)
    {
      segment.push_back(p);
    }
  }
  bool is_end = true;
  const Point q = segment.size() >= kMinFitPoints ? nearestOnSegment(segment, &is_end) : p0;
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

// Test oracle shared by the ray-caster unit test and the simulator contract test: the distance
// along one beam by intersecting it with every edge of every wall rectangle and every circle.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// 0 when (ox, oy) lies inside a wall, +inf when the beam hits nothing.
inline double bruteForceRange(const World& world, double ox, double oy, double angle)
{
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  for (const Wall& w : world.walls)
  {
    if (w.contains(ox, oy))
      return 0.0;
    const auto c = w.corners();
    for (std::size_t i = 0; i < 4; ++i)
    {
      const Vec2 a = c[i];
      const Vec2 b = c[(i + 1) % 4];
      const double ex = b.x - a.x;
      const double ey = b.y - a.y;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-15)
        continue;
      const double t = ((a.x - ox) * ey - (a.y - oy) * ex) / den;
      const double s = ((a.x - ox) * dy - (a.y - oy) * dx) / den;
      if (t > 0.0 && s >= 0.0 && s <= 1.0)
        best = std::min(best, t);
    }
  }
  for (const Circle& c : world.circles)
  {
    if (c.contains(ox, oy))
      return 0.0;
    // |o + t d - c|^2 = r^2, the nearer root of t^2 + 2 b t + k = 0 by the textbook formula.
    const double mx = ox - c.center.x;
    const double my = oy - c.center.y;
    const double b = mx * dx + my * dy;
    const double k = mx * mx + my * my - c.radius * c.radius;
    const double disc = b * b - k;
    if (disc < 0.0)
      continue;
    const double t = -b - std::sqrt(disc);
    if (t > 0.0)
      best = std::min(best, t);
  }
  return best;
}

}  // namespace wallfollow_rl

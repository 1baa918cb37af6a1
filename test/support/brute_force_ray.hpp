// Test oracle shared by the ray-caster unit test and the simulator contract test: the distance
// along one beam by intersecting it with every edge of every wall rectangle.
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
  return best;
}

}  // namespace wallfollow_rl

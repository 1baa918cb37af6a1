// Constants and small helpers the ray caster's files share (ray_caster.cpp: construction and the
// sweeps; ray_caster_grid.cpp: the ring cast; ray_caster_view.cpp: the view cells' visible sets).
// Internal to the simulator core.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "wallfollow_rl/uniform_grid.hpp"

namespace wallfollow_rl
{
namespace ray_caster_detail
{
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
// Beams within this angle (rad) of an edge's end still count as hitting it, so that a beam through
// a shared corner is never lost to rounding between its two edges.
constexpr double kAngleSlack = 1e-9;
// An origin closer than this (m) to an edge's line is treated as on it: grazing, no hit.
constexpr double kMinLineDistance = 1e-12;
// A cell or ring is skipped only when the hits are nearer than it by this much (m): far more than
// the rounding of a hit distance, so a skipped item could never have given a smaller double.
constexpr double kSkipMargin = 1e-9;
// The grid's cells hold about this many walls each (and are at least kMinCell m wide); 1 to 4 cost
// about the same in bench_world's tiles and rooms, 2 was a little faster.
constexpr double kWallsPerCell = 2.0;
constexpr double kMinCell = 0.5;
// The error of fastAtan2 (rad) is below 1e-5; a cell's angular span is widened by more.
constexpr double kSpanSlack = 1e-4;
// Up to this many edges (a circle counting as four) sweeping them all is cheaper than the grid.
constexpr std::size_t kExhaustiveEdges = 64;
// A cell whose items lie nearer than this many cells to the origin is not tested hidden.
constexpr double kCellTestDistance = 1.0;
// Beams per block of windowWithin's running maxima.
constexpr std::size_t kBlock = 8;
// The view grid's cells (m): small enough that a cell rarely sees both sides of a wall, large
// enough that a robot's cast reuses a cell's lists for many steps.
constexpr double kViewCell = 0.5;
// Casts up to this range (m) use the view cells; beyond it the lists grow long and take long to
// build, and the ring cast's early stop does better.
constexpr double kViewMaxRange = 10.0;
// An occluding wall is shrunk by this much (m) each side: what lies behind the shrunk wall is
// behind the wall's facing edge by at least this, far beyond any rounding of a hit distance.
constexpr double kOccluderShrink = 1e-4;
// An origin within this (m) of a wall takes the ring cast: from there a facing edge can be too
// close to grazing for the shrink's argument (the edge's line within kMinLineDistance).
constexpr double kNearWall = 1e-3;
// Headings (rad) up to this use the view cells: a beam's window is found from its bearing less the
// heading, which loses about 2e-16 of the heading to rounding.
constexpr double kViewMaxHeading = 1e5;
// A range cull keeps what is within this (m) beyond max_range: more than a hit's rounding.
constexpr double kRangeMargin = 1e-6;

inline double wrapTwoPi(double a)
{
  // Within a turn either side fmod returns `a` itself (it is exact), so these give its result
  // without the call.
  if (a >= 0.0 && a < kTwoPi)
  {
    return a;
  }
  if (a < 0.0 && a > -kTwoPi)
  {
    return a + kTwoPi;
  }
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// atan2 to within 1e-5 rad, for the cell spans only (never for a distance).
inline double fastAtan2(double y, double x)
{
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (big == 0.0)
  {
    return 0.0;
  }
  const double a = std::min(ax, ay) / big;
  const double s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax)
    r = 0.5 * M_PI - r;
  if (x < 0.0)
    r = M_PI - r;
  return y < 0.0 ? -r : r;
}

// Distance from (x, y) to the boundary of `b`, which contains it.
inline double insideClearance(const Box2D& b, double x, double y)
{
  return std::min(std::min(x - b.x_lo, b.x_hi - x), std::min(y - b.y_lo, b.y_hi - y));
}

// Every beam from `open` on (cyclically) has a hit no farther than `limit`; else `open` becomes
// the first that has not, where the next check starts.
inline bool allWithin(const std::vector<double>& ranges, double limit, std::size_t& open)
{
  const std::size_t n = ranges.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t i = open + k < n ? open + k : open + k - n;
    if (!(ranges[i] <= limit))
    {
      open = i;
      return false;
    }
  }
  return true;
}

inline void clampToRange(double max_range, std::vector<double>& ranges)
{
  for (double& r : ranges)
  {
    r = r > max_range ? std::numeric_limits<double>::infinity() : r;
  }
}
}  // namespace ray_caster_detail
}  // namespace wallfollow_rl

// The grid traversal of RayCaster::cast (ray_caster.hpp): the choice between the exhaustive sweep,
// the origin cell's visible set (ray_caster_view.cpp) and the rings of cells around the origin,
// cells and edges skipped when every beam towards them already has a nearer hit.
#include <algorithm>
#include <cmath>
#include <limits>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "ray_caster_detail.hpp"
#include "wallfollow_rl/ray_caster.hpp"

namespace wallfollow_rl
{
using namespace ray_caster_detail;

void RayCaster::cast(const Pose2D& origin, double max_range, std::vector<double>& ranges) const
{
  // Far off the grid (or not finite) the cell arithmetic would overflow; no index helps there.
  constexpr double kFarOff = 1e7;
  if (!(std::abs(origin.x) < kFarOff && std::abs(origin.y) < kFarOff))
  {
    castExhaustive(origin, max_range, ranges);
    return;
  }
  if (grid_.empty())
  {
    castExhaustive(origin, max_range, ranges);
    return;
  }
  if (!castFromView(origin, max_range, ranges))
  {
    castRings(origin, max_range, ranges);
  }
}

void RayCaster::castRings(const Pose2D& origin, double max_range, std::vector<double>& ranges) const
{
  ranges.assign(layout_.count, std::numeric_limits<double>::infinity());
  const long ci = grid_.column(origin.x);
  const long cj = grid_.row(origin.y);
  const long nx = grid_.nx();
  const long ny = grid_.ny();
  if (ci >= 0 && ci < nx && cj >= 0 && cj < ny)
  {
    // A wall or circle that contains the origin is listed in the origin's cell of solids_ (its
    // edges need not be: the wall may be larger than a cell).
    for (const std::uint32_t* it = solids_.begin(ci, cj); it != solids_.end(ci, cj); ++it)
    {
      const bool inside = *it < walls_.size() ? walls_[*it].contains(origin.x, origin.y)
                                              : circles_[*it - walls_.size()].contains(origin.x, origin.y);
      if (inside)
      {
        std::fill(ranges.begin(), ranges.end(), 0.0);
        return;
      }
    }
  }
  // The heading's rotation, once per cast (each sweep used to take its own cosine and sine).
  const Vec2 turn{ std::cos(origin.yaw), std::sin(origin.yaw) };
  std::fill(block_max_.begin(), block_max_.end(), std::numeric_limits<double>::infinity());
  if (++cast_count_ == 0)
  {
    std::fill(visited_.begin(), visited_.end(), 0);
    cast_count_ = 1;
  }
  // Ring k holds the cells k columns or rows from the origin's; past `last` none is on the grid.
  const long last = std::max(std::max(ci, nx - 1 - ci), std::max(cj, ny - 1 - cj));
  std::size_t open = 0;
  for (long k = 0; k <= last; ++k)
  {
    if (k > 0)
    {
      // Everything not yet visited lies outside the square of rings 0..k-1.
      const Box2D lo = grid_.cellBox(ci - k + 1, cj - k + 1);
      const Box2D hi = grid_.cellBox(ci + k - 1, cj + k - 1);
      const double bound = insideClearance({ lo.x_lo, lo.y_lo, hi.x_hi, hi.y_hi }, origin.x, origin.y);
      if (bound > max_range || allWithin(ranges, bound - kSkipMargin, open))
      {
        break;
      }
    }
    const long i0 = std::max(ci - k, 0L);
    const long i1 = std::min(ci + k, nx - 1);
    for (const long j : { cj - k, cj + k })
    {
      if (j >= 0 && j < ny)
      {
        for (long i = i0; i <= i1; ++i)
        {
          visitCell(i, j, origin, turn, max_range, ranges);
        }
      }
      if (k == 0)
      {
        break;
      }
    }
    const long j0 = std::max(cj - k + 1, 0L);
    const long j1 = std::min(cj + k - 1, ny - 1);
    for (const long i : { ci - k, ci + k })
    {
      if (k > 0 && i >= 0 && i < nx)
      {
        for (long j = j0; j <= j1; ++j)
        {
          visitCell(i, j, origin, turn, max_range, ranges);
        }
      }
    }
  }
  clampToRange(max_range, ranges);
}

void RayCaster::visitCell(long i, long j, const Pose2D& origin, const Vec2& turn, double max_range,
                          std::vector<double>& ranges) const
{
  const std::uint32_t* begin = grid_.begin(i, j);
  const std::uint32_t* end = grid_.end(i, j);
  if (begin == end || cellIsHidden(i, j, origin, max_range, ranges))
  {
    return;
  }
  for (const std::uint32_t* it = begin; it != end; ++it)
  {
    if (visited_[*it] == cast_count_)
    {
      continue;
    }
    visited_[*it] = cast_count_;
    if (*it < edges_.size())
    {
      const Edge& e = edges_[*it];
      if (!edgeIsHidden(e, origin, ranges))
      {
        sweepEdge(e, origin.x, origin.y, origin.yaw, turn, max_range, ranges);
      }
    }
    else
    {
      const Circle& c = circles_[*it - edges_.size()];
      if (!circleIsHidden(c, origin, ranges))
      {
        sweepCircle(c, origin.x, origin.y, turn, max_range, ranges);
      }
    }
  }
}

bool RayCaster::windowWithin(double from, double span, double limit, const std::vector<double>& ranges) const
{
  const double slack = kSpanSlack + layout_.angle_increment;
  const double start = wrapTwoPi(from - layout_.angle_min - slack);
  const double end = start + span + 2.0 * slack;
  if (!(end < 2.0 * kTwoPi))
  {
    return false;  // not a number, or wider than a turn: nothing to skip
  }
  const std::size_t last_beam = layout_.count - 1;
  // Beam indices rounded outwards (the slack already holds a beam's width): start >= 0 truncates
  // to its floor, and the truncation of x + 1 is at least ceil(x).
  const auto first = static_cast<std::size_t>(start * inverse_increment_);
  if (first <= last_beam &&
      !beamsWithin(first, std::min(last_beam, static_cast<std::size_t>(end * inverse_increment_ + 1.0)), limit, ranges))
  {
    return false;
  }
  // The part past a whole turn: beams from 0 on.
  const double wrapped = (end - kTwoPi) * inverse_increment_;
  return !(wrapped > -1.0) ||
         beamsWithin(0, std::min(last_beam, static_cast<std::size_t>(wrapped + 1.0)), limit, ranges);
}

bool RayCaster::beamsWithin(std::size_t f, std::size_t l, double limit, const std::vector<double>& ranges) const
{
  // Block by block: a block's stored maximum is never below its beams' (ranges only fall), so a
  // block within the limit needs no look at its beams; otherwise its maximum is refreshed.
  for (std::size_t b = f / kBlock; b <= l / kBlock; ++b)
  {
    if (block_max_[b] <= limit)
    {
      continue;
    }
    const std::size_t begin = b * kBlock;
    const std::size_t end = std::min(begin + kBlock, ranges.size());
    double m = ranges[begin];
#ifdef __SSE2__
    if (end - begin == kBlock)
    {
      const double* r = &ranges[begin];
      const __m128d m2 = _mm_max_pd(_mm_max_pd(_mm_loadu_pd(r), _mm_loadu_pd(r + 2)),
                                    _mm_max_pd(_mm_loadu_pd(r + 4), _mm_loadu_pd(r + 6)));
      m = std::max(_mm_cvtsd_f64(m2), _mm_cvtsd_f64(_mm_unpackhi_pd(m2, m2)));
    }
    else
#endif
    {
      for (std::size_t k = begin + 1; k < end; ++k)
      {
        m = std::max(m, ranges[k]);
      }
    }
    block_max_[b] = m;
    if (m <= limit)
    {
      continue;
    }
    for (std::size_t k = std::max(begin, f); k < end && k <= l; ++k)
    {
      if (!(ranges[k] <= limit))
      {
        return false;
      }
    }
  }
  return true;
}

bool RayCaster::edgeIsHidden(const Edge& e, const Pose2D& origin, const std::vector<double>& ranges) const
{
  // An edge seen from behind is skipped by sweepEdge at once.
  const double dist = e.normal.x * (e.a.x - origin.x) + e.normal.y * (e.a.y - origin.y);
  if (dist > -kMinLineDistance)
  {
    return true;
  }
  // The nearest point of the edge, and the beams between its ends (from b to a, counter-clockwise).
  const double ax = e.a.x - origin.x;
  const double ay = e.a.y - origin.y;
  const double bx = e.b.x - origin.x;
  const double by = e.b.y - origin.y;
  const double ex = ax - bx;
  const double ey = ay - by;
  const double t = std::clamp(-(bx * ex + by * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  const double nx = bx + t * ex;
  const double ny = by + t * ey;
  const double from = fastAtan2(by, bx);
  return windowWithin(from - origin.yaw, wrapTwoPi(fastAtan2(ay, ax) - from),
                      std::sqrt(nx * nx + ny * ny) - kSkipMargin, ranges);
}

bool RayCaster::circleIsHidden(const Circle& c, const Pose2D& origin, const std::vector<double>& ranges) const
{
  const double mx = c.center.x - origin.x;
  const double my = c.center.y - origin.y;
  const double dist = std::sqrt(mx * mx + my * my);
  // asin(x) <= x pi / 2 on [0, 1]: a half-angle at least the circle's.
  const double half = std::min(0.5 * M_PI * c.radius / dist, M_PI);
  return windowWithin(fastAtan2(my, mx) - half - origin.yaw, 2.0 * half, dist - c.radius - kSkipMargin, ranges);
}

bool RayCaster::cellIsHidden(long i, long j, const Pose2D& origin, double max_range,
                             const std::vector<double>& ranges) const
{
  // What the cell's items cover of it: a hit in the cell lies in this box.
  const Box2D& b = cell_items_[static_cast<std::size_t>(j * grid_.nx() + i)];
  const double dx = std::max(std::max(b.x_lo - origin.x, origin.x - b.x_hi), 0.0);
  const double dy = std::max(std::max(b.y_lo - origin.y, origin.y - b.y_hi), 0.0);
  const double near = std::sqrt(dx * dx + dy * dy);  // only compared with a margin: no need for hypot
  if (near > max_range)
  {
    return true;
  }
  if (near < kCellTestDistance * grid_.cell())
  {
    return false;  // a box this close subtends too wide an angle to be worth the test
  }
  // The box's outline seen from the origin runs counter-clockwise from corner (sx, sy) to (ex, ey):
  // below the box from its right side to its left, above it from left to right, level with it
  // along its near side.
  const bool below = origin.y < b.y_lo;
  const bool above = origin.y > b.y_hi;
  const bool left = origin.x < b.x_lo;  // the box lies to the right
  const bool right = origin.x > b.x_hi;
  const double sx = below ? b.x_hi : above ? b.x_lo : left ? b.x_lo : b.x_hi;
  const double ex = below ? b.x_lo : above ? b.x_hi : left ? b.x_lo : b.x_hi;
  const double sy = left ? b.y_lo : right ? b.y_hi : below ? b.y_lo : b.y_hi;
  const double ey = left ? b.y_hi : right ? b.y_lo : below ? b.y_lo : b.y_hi;
  const double from = fastAtan2(sy - origin.y, sx - origin.x);
  return windowWithin(from - origin.yaw, wrapTwoPi(fastAtan2(ey - origin.y, ex - origin.x) - from), near - kSkipMargin,
                      ranges);
}

}  // namespace wallfollow_rl

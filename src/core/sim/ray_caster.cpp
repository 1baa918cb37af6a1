// RayCaster (ray_caster.hpp): construction, the exhaustive cast and the sweeps of one edge or circle;
// the grid traversal is in ray_caster_grid.cpp, the view cells' visible sets in ray_caster_view.cpp.
#include "wallfollow_rl/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "ray_caster_detail.hpp"

namespace wallfollow_rl
{
using namespace ray_caster_detail;

RayCaster::RayCaster(const World& world, BeamLayout layout)
  : layout_(layout), walls_(world.walls), circles_(world.circles)
{
  if (layout_.count == 0 || !(layout_.angle_increment > 0.0) ||
      layout_.angle_increment * static_cast<double>(layout_.count - 1) >= kTwoPi)
  {
    throw std::invalid_argument("beam layout needs count > 0 and 0 < (count - 1) * increment < 2 pi");
  }
  for (const Wall& w : walls_)
  {
    const auto c = w.corners();
    for (std::size_t i = 0; i < 4; ++i)
    {
      const Vec2 a = c[i];
      const Vec2 b = c[(i + 1) % 4];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      // Corners run CCW, so the outward normal is the edge direction turned clockwise.
      edges_.push_back({ a, b, { (b.y - a.y) / len, -(b.x - a.x) / len } });
    }
  }
  for (std::size_t i = 0; i < layout_.count; ++i)
  {
    const double a = layout_.angle_min + static_cast<double>(i) * layout_.angle_increment;
    cos_.push_back(std::cos(a));
    sin_.push_back(std::sin(a));
  }
  inverse_increment_ = 1.0 / layout_.angle_increment;
  if (edges_.size() + 4 * circles_.size() <= kExhaustiveEdges)
  {
    return;  // no grid: every cast sweeps everything
  }
  std::vector<Box2D> boxes;
  for (const Edge& e : edges_)
  {
    boxes.push_back({ std::min(e.a.x, e.b.x), std::min(e.a.y, e.b.y), std::max(e.a.x, e.b.x), std::max(e.a.y, e.b.y) });
  }
  for (const Circle& c : circles_)
  {
    boxes.push_back({ c.center.x - c.radius, c.center.y - c.radius, c.center.x + c.radius, c.center.y + c.radius });
  }
  Box2D all = boxes.front();
  for (const Box2D& b : boxes)
  {
    all = { std::min(all.x_lo, b.x_lo), std::min(all.y_lo, b.y_lo), std::max(all.x_hi, b.x_hi),
            std::max(all.y_hi, b.y_hi) };
  }
  const double area = std::max(all.x_hi - all.x_lo, kMinCell) * std::max(all.y_hi - all.y_lo, kMinCell);
  const double shapes = static_cast<double>(walls_.size() + circles_.size());
  grid_ = UniformGrid(all, std::max(kMinCell, std::sqrt(area * kWallsPerCell / shapes)));
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    grid_.add(boxes[k], static_cast<std::uint32_t>(k));
  }
  grid_.finish();
  solids_ = UniformGrid(all, grid_.cell());  // the same bounds and cell: the same cells as grid_
  for (std::size_t w = 0; w < walls_.size(); ++w)
  {
    const auto c = walls_[w].corners();
    Box2D b{ c[0].x, c[0].y, c[0].x, c[0].y };
    for (const Vec2& p : c)
    {
      b = { std::min(b.x_lo, p.x), std::min(b.y_lo, p.y), std::max(b.x_hi, p.x), std::max(b.y_hi, p.y) };
    }
    solids_.add(b, static_cast<std::uint32_t>(w));
  }
  for (std::size_t k = 0; k < circles_.size(); ++k)
  {
    solids_.add(boxes[edges_.size() + k], static_cast<std::uint32_t>(walls_.size() + k));
  }
  solids_.finish();
  cell_items_.assign(static_cast<std::size_t>(grid_.nx() * grid_.ny()), Box2D{});
  for (long j = 0; j < grid_.ny(); ++j)
  {
    for (long i = 0; i < grid_.nx(); ++i)
    {
      const Box2D c = grid_.cellBox(i, j);
      Box2D& u = cell_items_[static_cast<std::size_t>(j * grid_.nx() + i)];
      u = { c.x_hi, c.y_hi, c.x_lo, c.y_lo };  // empty
      for (const std::uint32_t* it = grid_.begin(i, j); it != grid_.end(i, j); ++it)
      {
        // The item's box clipped to the cell (a box listed within the boundary slack may only
        // touch it: clipped to the cell's side).
        const Box2D& b = boxes[*it];
        const double x_lo = std::clamp(b.x_lo, c.x_lo, c.x_hi);
        const double x_hi = std::clamp(b.x_hi, c.x_lo, c.x_hi);
        const double y_lo = std::clamp(b.y_lo, c.y_lo, c.y_hi);
        const double y_hi = std::clamp(b.y_hi, c.y_lo, c.y_hi);
        u = { std::min(u.x_lo, x_lo), std::min(u.y_lo, y_lo), std::max(u.x_hi, x_hi), std::max(u.y_hi, y_hi) };
      }
    }
  }
  for (const Wall& w : walls_)
  {
    frames_.push_back({ w.center.x, w.center.y, std::cos(w.yaw), std::sin(w.yaw), 0.5 * w.size.x, 0.5 * w.size.y });
  }
  view_grid_ = UniformGrid(all, kViewCell);
  views_.assign(static_cast<std::size_t>(view_grid_.nx() * view_grid_.ny()), ViewCell{});
  visited_.assign(boxes.size(), 0);
  block_max_.assign((layout_.count + kBlock - 1) / kBlock, std::numeric_limits<double>::infinity());
}

void RayCaster::castExhaustive(const Pose2D& origin, double max_range, std::vector<double>& ranges) const
{
  ranges.assign(layout_.count, std::numeric_limits<double>::infinity());
  for (const Wall& w : walls_)
  {
    if (w.contains(origin.x, origin.y))
    {
      std::fill(ranges.begin(), ranges.end(), 0.0);
      return;
    }
  }
  for (const Circle& c : circles_)
  {
    if (c.contains(origin.x, origin.y))
    {
      std::fill(ranges.begin(), ranges.end(), 0.0);
      return;
    }
  }
  const Vec2 turn{ std::cos(origin.yaw), std::sin(origin.yaw) };
  for (const Edge& e : edges_)
  {
    sweepEdge(e, origin.x, origin.y, origin.yaw, turn, max_range, ranges);
  }
  for (const Circle& c : circles_)
  {
    sweepCircle(c, origin.x, origin.y, turn, max_range, ranges);
  }
  clampToRange(max_range, ranges);
}

void RayCaster::sweepEdge(const Edge& e, double ox, double oy, double heading, const Vec2& turn, double max_range,
                          std::vector<double>& ranges) const
{
  // Distance from the origin to the edge's line, positive when the origin is outside. A ray from
  // outside a convex rectangle meets a facing edge first, so edges seen from behind are skipped.
  const double dist = e.normal.x * (e.a.x - ox) + e.normal.y * (e.a.y - oy);
  if (dist > -kMinLineDistance || -dist > max_range)
  {
    return;
  }
  // Seen from the origin, a facing edge runs CCW from b to a (outside on its right).
  const double bearing_b = std::atan2(e.b.y - oy, e.b.x - ox);
  const double from = bearing_b - heading - layout_.angle_min;
  const double span = wrapTwoPi(std::atan2(e.a.y - oy, e.a.x - ox) - bearing_b);
  const double start = wrapTwoPi(from);
  // The window may wrap past 2 pi: its beams are found both at [start, start+span] and one turn lower.
  // Edge normal expressed in the sensor frame, reversed: the hit distance is dist / cos(beam, -normal).
  const double ch = turn.x;
  const double sh = turn.y;
  const Vec2 facing_dir{ -(ch * e.normal.x + sh * e.normal.y), -(-sh * e.normal.x + ch * e.normal.y) };
  sweepWindow(start, start + span, facing_dir, -dist, ranges);
  sweepWindow(start - kTwoPi, start + span - kTwoPi, facing_dir, -dist, ranges);
}

bool RayCaster::beamsIn(double from, double to, std::size_t& lo, std::size_t& hi) const
{
  const double inc = layout_.angle_increment;
  // A window a whole beam below the first or above the last holds none (what the rounding below
  // would find too, without its two divisions).
  if (to < -inc || from > static_cast<double>(layout_.count) * inc)
  {
    return false;
  }
  const double first = std::max(0.0, std::ceil(from / inc - kAngleSlack));
  const double last = std::min(static_cast<double>(layout_.count - 1), std::floor(to / inc + kAngleSlack));
  if (last < first)
  {
    return false;
  }
  lo = static_cast<std::size_t>(first);
  hi = static_cast<std::size_t>(last);
  return true;
}

void RayCaster::sweepWindow(double from, double to, const Vec2& facing_dir, double dist,
                            std::vector<double>& ranges) const
{
  std::size_t lo = 0;
  std::size_t end = 0;
  if (!beamsIn(from, to, lo, end))
  {
    return;
  }
  std::size_t i = lo;
#ifdef __SSE2__
  // Two beams at a time, with the same multiplications, addition and division per beam as the
  // scalar loop below (IEEE, no fused multiply-add): the same doubles.
  const __m128d fx = _mm_set1_pd(facing_dir.x);
  const __m128d fy = _mm_set1_pd(facing_dir.y);
  const __m128d d = _mm_set1_pd(dist);
  const __m128d zero = _mm_setzero_pd();
  for (; i + 1 <= end; i += 2)
  {
    const __m128d facing = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&cos_[i]), fx), _mm_mul_pd(_mm_loadu_pd(&sin_[i]), fy));
    const __m128d r = _mm_loadu_pd(&ranges[i]);
    // t < r ? t : r where the beam faces the edge, else r.
    const __m128d t = _mm_min_pd(_mm_div_pd(d, facing), r);
    const __m128d faces = _mm_cmpgt_pd(facing, zero);
    _mm_storeu_pd(&ranges[i], _mm_or_pd(_mm_and_pd(faces, t), _mm_andnot_pd(faces, r)));
  }
#endif
  for (; i <= end; ++i)
  {
    const double facing = cos_[i] * facing_dir.x + sin_[i] * facing_dir.y;
    if (facing > 0.0)
    {
      const double t = dist / facing;
      if (t < ranges[i])
      {
        ranges[i] = t;
      }
    }
  }
}

void RayCaster::sweepCircle(const Circle& c, double ox, double oy, const Vec2& turn, double max_range,
                            std::vector<double>& ranges) const
{
  const double mx = c.center.x - ox;
  const double my = c.center.y - oy;
  const double dist = std::hypot(mx, my);
  if (dist - c.radius > max_range)
  {
    return;
  }
  // The centre in the sensor frame; the beams that can meet the circle lie within its angular
  // radius asin(r / dist) of the centre's bearing.
  const double ch = turn.x;
  const double sh = turn.y;
  const Vec2 centre{ ch * mx + sh * my, -sh * mx + ch * my };
  const double half = std::asin(std::min(1.0, c.radius / dist));
  const double start = wrapTwoPi(std::atan2(centre.y, centre.x) - half - layout_.angle_min);
  // |origin - centre|^2 - r^2: the product of the two roots, > 0 for an origin outside.
  const double outside = (dist - c.radius) * (dist + c.radius);
  sweepCircleWindow(start, start + 2.0 * half, centre, c.radius, outside, ranges);
  sweepCircleWindow(start - kTwoPi, start + 2.0 * half - kTwoPi, centre, c.radius, outside, ranges);
}

void RayCaster::sweepCircleWindow(double from, double to, const Vec2& centre, double radius, double outside,
                                  std::vector<double>& ranges) const
{
  std::size_t lo = 0;
  std::size_t end = 0;
  if (!beamsIn(from, to, lo, end))
  {
    return;
  }
  for (std::size_t i = lo; i <= end; ++i)
  {
    // Along the beam to the centre's foot point, and across it to the centre.
    const double along = cos_[i] * centre.x + sin_[i] * centre.y;
    const double across = std::abs(cos_[i] * centre.y - sin_[i] * centre.x);
    if (along <= 0.0 || across > radius)
    {
      continue;
    }
    // The nearer root along - sqrt(r^2 - across^2), written as outside / (along + sqrt(...)) so
    // that it keeps its precision when the origin is close to the circle.
    const double t = outside / (along + std::sqrt((radius - across) * (radius + across)));
    if (t < ranges[i])
    {
      ranges[i] = t;
    }
  }
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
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
// Beams per block of windowWithin's running maxima.
constexpr std::size_t kBlock = 8;

double wrapTwoPi(double a)
{
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// atan2 to within 1e-5 rad, for the cell spans only (never for a distance).
double fastAtan2(double y, double x)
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
double insideClearance(const Box2D& b, double x, double y)
{
  return std::min(std::min(x - b.x_lo, b.x_hi - x), std::min(y - b.y_lo, b.y_hi - y));
}

// Every beam from `open` on (cyclically) has a hit no farther than `limit`; else `open` becomes
// the first that has not, where the next check starts.
bool allWithin(const std::vector<double>& ranges, double limit, std::size_t& open)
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

void clampToRange(double max_range, std::vector<double>& ranges)
{
  for (double& r : ranges)
  {
    r = r > max_range ? std::numeric_limits<double>::infinity() : r;
  }
}
}  // namespace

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
  visited_.assign(boxes.size(), 0);
  block_max_.assign((layout_.count + kBlock - 1) / kBlock, std::numeric_limits<double>::infinity());
}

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
  ranges.assign(layout_.count, std::numeric_limits<double>::infinity());
  const long ci = grid_.column(origin.x);
  const long cj = grid_.row(origin.y);
  const long nx = grid_.nx();
  const long ny = grid_.ny();
  if (ci >= 0 && ci < nx && cj >= 0 && cj < ny)
  {
    // A wall or circle that contains the origin lists its edges or itself in the origin's cell.
    for (const std::uint32_t* it = grid_.begin(ci, cj); it != grid_.end(ci, cj); ++it)
    {
      const bool inside = *it < edges_.size() ? walls_[*it / 4].contains(origin.x, origin.y)
                                              : circles_[*it - edges_.size()].contains(origin.x, origin.y);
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
  const double last_beam = static_cast<double>(layout_.count - 1);
  for (const double lo : { start, start - kTwoPi })
  {
    // Rounded outwards: the slack already holds a beam's width.
    const double first = std::max(0.0, std::floor(lo * inverse_increment_));
    const double last = std::min(last_beam, std::ceil((lo + span + 2.0 * slack) * inverse_increment_));
    if (last < first)
    {
      continue;
    }
    const auto f = static_cast<std::size_t>(first);
    const auto l = static_cast<std::size_t>(last);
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
      for (std::size_t k = begin + 1; k < end; ++k)
      {
        m = std::max(m, ranges[k]);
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
  const Box2D b = grid_.cellBox(i, j);
  const double dx = std::max(std::max(b.x_lo - origin.x, origin.x - b.x_hi), 0.0);
  const double dy = std::max(std::max(b.y_lo - origin.y, origin.y - b.y_hi), 0.0);
  const double near = std::sqrt(dx * dx + dy * dy);  // only compared with a margin: no need for hypot
  if (near > max_range)
  {
    return true;
  }
  // Cells beside the origin's subtend too wide an angle to be worth the test.
  const double cx = 0.5 * (b.x_lo + b.x_hi) - origin.x;
  const double cy = 0.5 * (b.y_lo + b.y_hi) - origin.y;
  if (cx * cx + cy * cy < 4.0 * grid_.cell() * grid_.cell())
  {
    return false;
  }
  // The cell's corners seen from the origin, as angles either side of its centre's bearing (all
  // within a quarter turn of it: the cell is at least two cells away).
  double lo = 0.0;
  double hi = 0.0;
  for (const double px : { b.x_lo - origin.x, b.x_hi - origin.x })
  {
    for (const double py : { b.y_lo - origin.y, b.y_hi - origin.y })
    {
      const double a = fastAtan2(cx * py - cy * px, cx * px + cy * py);
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  }
  return windowWithin(fastAtan2(cy, cx) + lo - origin.yaw, hi - lo, near - kSkipMargin, ranges);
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
  const double from = std::atan2(e.b.y - oy, e.b.x - ox) - heading - layout_.angle_min;
  const double span = wrapTwoPi(std::atan2(e.a.y - oy, e.a.x - ox) - std::atan2(e.b.y - oy, e.b.x - ox));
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
  for (std::size_t i = lo; i <= end; ++i)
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

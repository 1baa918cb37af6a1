// RayCaster's per-cell potentially visible sets (ray_caster.hpp): the cast from the origin's view
// cell, and the lazy build of a cell's lists.
//
// Why a list can leave an item out (cast() must equal castExhaustive() bit for bit): a beam's
// reading is the minimum over the items of their computed hits. An item X that cannot be within
// max_range of the cell, or that faces away from every point of it (sweepEdge skips it), never
// gives a reading. Otherwise X is left out only if one wall Y, shrunk by kOccluderShrink, hides it
// from all of the cell: for an origin o in the cell, every point p where a beam can meet X (X
// widened by the sweep's angular slack) then has the segment o-p crossing shrunk Y, so the beam
// enters Y through one of its facing edges at least kOccluderShrink nearer than p, and that hit is
// smaller than X's. So the item giving a beam's minimum is never left out. With o at least
// kNearWall from every wall, that facing edge is far from grazing (its line at least
// kNearWall * kOccluderShrink / (the wall's diagonal) > kMinLineDistance from o for walls of up
// to 2.8 km).
// Hidden from the whole cell is checked at its four corners only: the viewpoints from which a
// point lies behind a convex occluder form a convex set (the occluder's shadow seen from that
// point), so a point hidden from the corners is hidden from the cell; and the shadow seen from
// one origin is convex too, so an edge whose two (widened) end points are hidden is hidden.
// Single occluders only: conservative (behind a corner where two walls meet, an item may stay
// listed though hidden).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "ray_caster_detail.hpp"
#include "wallfollow_rl/ray_caster.hpp"

namespace wallfollow_rl
{
using namespace ray_caster_detail;

namespace
{
// A wall shrunk by kOccluderShrink, with the cell's corners in its frame.
struct Occluder
{
  double cx;
  double cy;
  double c;
  double s;
  double hx;
  double hy;
  std::array<Vec2, 4> corners;  // of the view cell, in the wall's frame
};

Vec2 toFrame(const Occluder& y, const Vec2& p)
{
  const double dx = p.x - y.cx;
  const double dy = p.y - y.cy;
  return { y.c * dx + y.s * dy, -y.s * dx + y.c * dy };
}

// Whether the segment p-q meets the box |u| <= hx, |v| <= hy (Liang-Barsky clipping).
bool segmentMeetsBox(const Vec2& p, const Vec2& q, double hx, double hy)
{
  double t0 = 0.0;
  double t1 = 1.0;
  // Clips t to where num * t <= den.
  const auto clip = [&t0, &t1](double num, double den) {
    if (num == 0.0)
    {
      return den >= 0.0;
    }
    const double r = den / num;
    if (num < 0.0)
    {
      if (r > t1)
        return false;
      t0 = std::max(t0, r);
    }
    else
    {
      if (r < t0)
        return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  const double du = q.x - p.x;
  const double dv = q.y - p.y;
  return clip(-du, p.x + hx) && clip(du, hx - p.x) && clip(-dv, p.y + hy) && clip(dv, hy - p.y);
}

// Every point is behind `y` from every corner of the cell.
bool hides(const Occluder& y, const Vec2* points, std::size_t n)
{
  for (std::size_t k = 0; k < n; ++k)
  {
    const Vec2 p = toFrame(y, points[k]);
    for (const Vec2& c : y.corners)
    {
      if (!segmentMeetsBox(c, p, y.hx, y.hy))
      {
        return false;
      }
    }
  }
  return true;
}

// Squared distances (the build compares them with a squared reach: no square roots).
double pointBoxDistance2(const Vec2& p, const Box2D& b)
{
  const double dx = std::max(std::max(b.x_lo - p.x, p.x - b.x_hi), 0.0);
  const double dy = std::max(std::max(b.y_lo - p.y, p.y - b.y_hi), 0.0);
  return dx * dx + dy * dy;
}

double pointSegmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const double ex = b.x - a.x;
  const double ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / len2, 0.0, 1.0) : 0.0;
  const double dx = a.x + t * ex - p.x;
  const double dy = a.y + t * ey - p.y;
  return dx * dx + dy * dy;
}

// Squared distance from the segment a-b to the box (0 when they meet).
double segmentBoxDistance2(const Vec2& a, const Vec2& b, const Box2D& box, const std::array<Vec2, 4>& corners)
{
  const Vec2 centre{ 0.5 * (box.x_lo + box.x_hi), 0.5 * (box.y_lo + box.y_hi) };
  const double hx = 0.5 * (box.x_hi - box.x_lo);
  const double hy = 0.5 * (box.y_hi - box.y_lo);
  if (segmentMeetsBox({ a.x - centre.x, a.y - centre.y }, { b.x - centre.x, b.y - centre.y }, hx, hy))
  {
    return 0.0;
  }
  double d = std::min(pointBoxDistance2(a, box), pointBoxDistance2(b, box));
  for (const Vec2& c : corners)
  {
    d = std::min(d, pointSegmentDistance2(c, a, b));
  }
  return d;
}
}  // namespace

bool RayCaster::castFromView(const Pose2D& origin, double max_range, std::vector<double>& ranges) const
{
  if (!(max_range <= kViewMaxRange) || !(std::abs(origin.yaw) <= kViewMaxHeading) || view_grid_.empty())
  {
    return false;
  }
  const long i = view_grid_.column(origin.x);
  const long j = view_grid_.row(origin.y);
  if (i < 0 || i >= view_grid_.nx() || j < 0 || j >= view_grid_.ny())
  {
    return false;
  }
  ViewCell* v = &views_[static_cast<std::size_t>(j * view_grid_.nx() + i)];
  if (v->range < max_range)
  {
    buildView(i, j, max_range);
  }
  bool near_wall = false;
  for (std::uint32_t k = v->solids; k < v->solids + v->solid_count; ++k)
  {
    const std::uint32_t s = view_solids_[k];
    if (s < walls_.size())
    {
      // Wall::contains's arithmetic on its stored cosine and sine.
      const WallFrame& f = frames_[s];
      const double dx = origin.x - f.cx;
      const double dy = origin.y - f.cy;
      const double u = std::abs(f.c * dx + f.s * dy);
      const double w = std::abs(-f.s * dx + f.c * dy);
      if (u < f.hx && w < f.hy)
      {
        ranges.assign(layout_.count, 0.0);
        return true;
      }
      near_wall = near_wall || (u < f.hx + kNearWall && w < f.hy + kNearWall);
    }
    else if (circles_[s - walls_.size()].contains(origin.x, origin.y))
    {
      ranges.assign(layout_.count, 0.0);
      return true;
    }
  }
  if (near_wall)
  {
    return false;
  }
  ranges.assign(layout_.count, std::numeric_limits<double>::infinity());
  const Vec2 turn{ std::cos(origin.yaw), std::sin(origin.yaw) };
  for (std::uint32_t k = v->edges; k < v->edges + v->edge_count; ++k)
  {
    sweepEdge(view_edges_[k], origin.x, origin.y, origin.yaw, turn, max_range, ranges);
  }
  for (std::uint32_t k = v->circles; k < v->circles + v->circle_count; ++k)
  {
    sweepCircle(circles_[view_circles_[k]], origin.x, origin.y, turn, max_range, ranges);
  }
  clampToRange(max_range, ranges);
  return true;
}

void RayCaster::buildView(long vi, long vj, double range) const
{
  const Box2D cell = view_grid_.cellBox(vi, vj);
  const std::array<Vec2, 4> corners{
    { { cell.x_lo, cell.y_lo }, { cell.x_hi, cell.y_lo }, { cell.x_hi, cell.y_hi }, { cell.x_lo, cell.y_hi } }
  };
  ViewCell& v = views_[static_cast<std::size_t>(vj * view_grid_.nx() + vi)];
  v.range = range;

  // The walls and circles that may contain an origin in the cell or lie within kNearWall of it
  // (solids_ has grid_'s cells).
  const auto cellsAround = [this, &cell](double margin, long& i0, long& i1, long& j0, long& j1) {
    i0 = std::max(0L, grid_.column(cell.x_lo - margin));
    i1 = std::min(grid_.nx() - 1, grid_.column(cell.x_hi + margin));
    j0 = std::max(0L, grid_.row(cell.y_lo - margin));
    j1 = std::min(grid_.ny() - 1, grid_.row(cell.y_hi + margin));
  };
  long i0 = 0;
  long i1 = 0;
  long j0 = 0;
  long j1 = 0;
  std::vector<std::uint32_t> solids;
  cellsAround(kNearWall, i0, i1, j0, j1);
  for (long j = j0; j <= j1; ++j)
  {
    for (long i = i0; i <= i1; ++i)
    {
      solids.insert(solids.end(), solids_.begin(i, j), solids_.end(i, j));
    }
  }
  std::sort(solids.begin(), solids.end());
  solids.erase(std::unique(solids.begin(), solids.end()), solids.end());
  v.solids = static_cast<std::uint32_t>(view_solids_.size());
  for (const std::uint32_t s : solids)
  {
    Box2D b;
    if (s < walls_.size())
    {
      const WallFrame& f = frames_[s];
      const double ex = std::abs(f.c) * f.hx + std::abs(f.s) * f.hy + kNearWall;
      const double ey = std::abs(f.s) * f.hx + std::abs(f.c) * f.hy + kNearWall;
      b = { f.cx - ex, f.cy - ey, f.cx + ex, f.cy + ey };
    }
    else
    {
      const Circle& c = circles_[s - walls_.size()];
      const double r = c.radius + kNearWall;
      b = { c.center.x - r, c.center.y - r, c.center.x + r, c.center.y + r };
    }
    if (b.x_lo <= cell.x_hi && b.x_hi >= cell.x_lo && b.y_lo <= cell.y_hi && b.y_hi >= cell.y_lo)
    {
      view_solids_.push_back(s);
    }
  }
  v.solid_count = static_cast<std::uint32_t>(view_solids_.size()) - v.solids;

  // Candidates: the items listed in grid_ cells within reach, once each.
  const double reach = range + kRangeMargin;
  if (++cast_count_ == 0)
  {
    std::fill(visited_.begin(), visited_.end(), 0);
    cast_count_ = 1;
  }
  std::vector<std::uint32_t> candidates;
  cellsAround(reach, i0, i1, j0, j1);
  for (long j = j0; j <= j1; ++j)
  {
    for (long i = i0; i <= i1; ++i)
    {
      for (const std::uint32_t* it = grid_.begin(i, j); it != grid_.end(i, j); ++it)
      {
        if (visited_[*it] != cast_count_)
        {
          visited_[*it] = cast_count_;
          candidates.push_back(*it);
        }
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());  // the world's order, whatever the cells'

  // Occluders: the walls of the candidate edges, nearest first (they hide the most).
  std::vector<std::pair<double, Occluder>> by_distance;
  const Vec2 mid{ 0.5 * (cell.x_lo + cell.x_hi), 0.5 * (cell.y_lo + cell.y_hi) };
  std::size_t last_wall = walls_.size();
  for (const std::uint32_t k : candidates)
  {
    // Edge k is wall k / 4's; the candidates are sorted, so a wall's edges come in a row.
    if (k >= edges_.size() || k / 4 == last_wall)
    {
      continue;
    }
    last_wall = k / 4;
    const WallFrame& f = frames_[last_wall];
    Occluder y{ f.cx, f.cy, f.c, f.s, f.hx - kOccluderShrink, f.hy - kOccluderShrink, {} };
    if (!(y.hx > 0.0 && y.hy > 0.0))
    {
      continue;
    }
    for (std::size_t c = 0; c < 4; ++c)
    {
      y.corners[c] = toFrame(y, corners[c]);
    }
    by_distance.emplace_back((y.cx - mid.x) * (y.cx - mid.x) + (y.cy - mid.y) * (y.cy - mid.y), y);
  }
  std::stable_sort(by_distance.begin(), by_distance.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Occluder> occluders;
  for (const auto& y : by_distance)
  {
    occluders.push_back(y.second);
  }
  std::size_t last_hider = 0;
  const auto hidden = [&occluders, &last_hider](const Vec2* points, std::size_t n) {
    if (!occluders.empty() && hides(occluders[last_hider], points, n))
    {
      return true;
    }
    for (std::size_t y = 0; y < occluders.size(); ++y)
    {
      if (y != last_hider && hides(occluders[y], points, n))
      {
        last_hider = y;
        return true;
      }
    }
    return false;
  };

  // A beam counts as meeting an edge up to this angle (rad) beyond its ends: beamsIn's slack, with
  // room for the rounding of the bearings less the heading (below 1e-10 rad for headings within
  // kViewMaxHeading). It widens the edge the hit can lie on.
  const double slack = 4.0 * kAngleSlack * layout_.angle_increment + 1e-9;
  v.edges = static_cast<std::uint32_t>(view_edges_.size());
  v.circles = static_cast<std::uint32_t>(view_circles_.size());
  for (const std::uint32_t k : candidates)
  {
    if (k >= edges_.size())
    {
      const Circle& c = circles_[k - edges_.size()];
      if (pointBoxDistance2(c.center, cell) > (reach + c.radius) * (reach + c.radius))
      {
        continue;
      }
      const double r = c.radius + 1e-7;  // a computed hit lies in the disc but for rounding
      const std::array<Vec2, 4> square{ { { c.center.x - r, c.center.y - r },
                                          { c.center.x + r, c.center.y - r },
                                          { c.center.x + r, c.center.y + r },
                                          { c.center.x - r, c.center.y + r } } };
      if (!hidden(square.data(), square.size()))
      {
        view_circles_.push_back(k - static_cast<std::uint32_t>(edges_.size()));
      }
      continue;
    }
    const Edge& e = edges_[k];
    // sweepEdge's distance to the edge's line at each corner (> 0: seen from behind); linear in the
    // origin, so its extremes over the cell are at the corners.
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    double far2 = 0.0;
    for (const Vec2& c : corners)
    {
      const double d = e.normal.x * (e.a.x - c.x) + e.normal.y * (e.a.y - c.y);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
      const double ax = e.a.x - c.x;
      const double ay = e.a.y - c.y;
      const double bx = e.b.x - c.x;
      const double by = e.b.y - c.y;
      far2 = std::max(far2, std::max(ax * ax + ay * ay, bx * bx + by * by));
    }
    if (lo >= 1e-9 || segmentBoxDistance2(e.a, e.b, cell, corners) > reach * reach)
    {
      continue;  // behind from all of the cell, or out of range
    }
    const double far = std::sqrt(far2);
    // From an origin at distance d >= dmin of the edge's line and within `far` of its ends, a beam
    // `slack` beyond an end meets the line at most far * slack / (dmin / far - slack) beyond it.
    const double dmin = -hi;
    if (dmin > 2.0 * slack * far)
    {
      const double widen = 2.0 * slack * far * far / dmin + 1e-9;
      const double len = std::hypot(e.b.x - e.a.x, e.b.y - e.a.y);
      const double ux = (e.b.x - e.a.x) / len;
      const double uy = (e.b.y - e.a.y) / len;
      const std::array<Vec2, 2> ends{ { { e.a.x - widen * ux, e.a.y - widen * uy },
                                        { e.b.x + widen * ux, e.b.y + widen * uy } } };
      if (hidden(ends.data(), ends.size()))
      {
        continue;
      }
    }
    view_edges_.push_back(e);
  }
  v.edge_count = static_cast<std::uint32_t>(view_edges_.size()) - v.edges;
  v.circle_count = static_cast<std::uint32_t>(view_circles_.size()) - v.circles;
}

}  // namespace wallfollow_rl

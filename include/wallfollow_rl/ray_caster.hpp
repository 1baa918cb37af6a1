// Exact 2D ray casting of an evenly spaced fan of beams against the world's wall rectangles and
// circles. Instead of testing every beam against every edge, each edge that faces the origin is
// turned into the run of beam indices its angular interval covers, and only those beams are
// intersected (a per-segment angular interval sweep); each hit then costs a multiply-add and a
// division. A circle is swept the same way over the beams its angular radius covers, each meeting it
// at the nearer root of the ray-circle quadratic.
//
// A world of up to 64 edges (a circle counting as 4) sweeps everything: cheaper there than any
// index (paper.yaml). Larger worlds keep the cost near that of their visible scene in two ways
// (bench/README.md, "Cost against world size"):
// - Per cell of a fine grid (ray_caster_view.cpp), built on the first cast from the cell, a
//   potentially visible set: the edges and circles that can be the nearest hit of a beam from some
//   origin in the cell within max_range. Every other candidate is within range of no point of the
//   cell, faces away from all of it, or lies in the shadow of one wall (shrunk by a margin) from
//   all four of the cell's corners, which puts it in that wall's shadow from every point of the
//   cell (the viewpoints that see a point behind one convex occluder form a convex set). The cast
//   then sweeps that list. Origins off that grid or within 1 mm of a wall, casts beyond 10 m (or
//   unlimited) and headings beyond 1e5 rad use the ring cast instead.
// - The ring cast: a uniform grid (uniform_grid.hpp) visited in rings of growing distance around
//   the origin; a cell or an edge is skipped when every beam that could reach it already has a hit
//   nearer than it; it stops when every beam's hit is nearer than the next ring or the ring lies
//   beyond max_range.
// The nearest hit of a beam is a minimum over the items it can meet, so sweeping any superset of
// the items that can be nearest gives the same double, bit for bit: cast() equals castExhaustive()
// exactly (test_ray_caster checks it on random poses in random large worlds).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "wallfollow_rl/pose2d.hpp"
#include "wallfollow_rl/uniform_grid.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

struct BeamLayout
{
  std::size_t count = 360;
  double angle_min = 0.0;                                   // rad, relative to the sensor's heading
  double angle_increment = 3.14159265358979323846 / 180.0;  // rad, > 0; count * increment <= 2 pi
};

class RayCaster
{
public:
  RayCaster(const World& world, BeamLayout layout);

  // Distance (m) from `origin` along each beam (beam i at origin.yaw + angle_min + i * increment)
  // to the nearest wall or circle, or +inf when nothing is hit within `max_range`. An origin inside a
  // wall or a circle gives 0 for every beam. `ranges` is resized to the beam count. Not for
  // concurrent calls on one caster (it marks the items it visited and builds the cells' visible
  // sets on first use, both in mutable members): one caster per thread.
  void cast(const Pose2D& origin, double max_range, std::vector<double>& ranges) const;
  // The same result from every edge and circle of the world, without the grid: the reference cast()
  // must match bit for bit (tests, bench_scan).
  void castExhaustive(const Pose2D& origin, double max_range, std::vector<double>& ranges) const;

  const BeamLayout& layout() const
  {
    return layout_;
  }

private:
  struct Edge
  {
    Vec2 a;
    Vec2 b;
    Vec2 normal;  // unit, pointing out of the rectangle
  };

  // `turn` is (cos, sin) of the heading.
  void sweepEdge(const Edge& e, double ox, double oy, double heading, const Vec2& turn, double max_range,
                 std::vector<double>& ranges) const;
  void sweepWindow(double from, double to, const Vec2& facing_dir, double dist, std::vector<double>& ranges) const;
  void sweepCircle(const Circle& c, double ox, double oy, const Vec2& turn, double max_range,
                   std::vector<double>& ranges) const;
  void sweepCircleWindow(double from, double to, const Vec2& centre, double radius, double outside,
                         std::vector<double>& ranges) const;
  // The beams from..to (rad from the first beam) covers, as indices lo..hi; false when none.
  bool beamsIn(double from, double to, std::size_t& lo, std::size_t& hi) const;
  // True when no beam that can pass through cell (i, j) may still meet anything there: each has a
  // hit nearer than the part of the cell its items cover, or that part lies beyond max_range.
  bool cellIsHidden(long i, long j, const Pose2D& origin, double max_range, const std::vector<double>& ranges) const;
  // True when every beam within the angles from..from+span (rad from the heading, widened by a beam
  // and the error of the fast arctangent) has a hit no farther than `limit`.
  bool windowWithin(double from, double span, double limit, const std::vector<double>& ranges) const;
  // True when every beam f..l has a hit no farther than `limit`.
  bool beamsWithin(std::size_t f, std::size_t l, double limit, const std::vector<double>& ranges) const;
  // True when the edge (circle) cannot give any beam a nearer hit: seen from behind, or every beam
  // towards it already has a hit nearer than its nearest point.
  bool edgeIsHidden(const Edge& e, const Pose2D& origin, const std::vector<double>& ranges) const;
  bool circleIsHidden(const Circle& c, const Pose2D& origin, const std::vector<double>& ranges) const;
  void visitCell(long i, long j, const Pose2D& origin, const Vec2& turn, double max_range,
                 std::vector<double>& ranges) const;
  // The ring cast over grid_ (ray_caster_grid.cpp).
  void castRings(const Pose2D& origin, double max_range, std::vector<double>& ranges) const;
  // The cast from the origin's cell's visible set (ray_caster_view.cpp); false when it cannot
  // answer (off the view grid, max_range beyond kViewMaxRange, the heading beyond kViewMaxHeading,
  // the origin within kNearWall of a wall) and `ranges` is left for the ring cast.
  bool castFromView(const Pose2D& origin, double max_range, std::vector<double>& ranges) const;
  // Builds view cell (i, j)'s lists for casts up to `range` m.
  void buildView(long i, long j, double range) const;

  // A wall in its own frame: the same cosine, sine and half sizes as Wall::contains computes, so
  // containment decides as there.
  struct WallFrame
  {
    double cx;
    double cy;
    double c;
    double s;
    double hx;
    double hy;
  };
  struct ViewCell
  {
    double range = -1.0;      // the max_range its lists hold (< 0: not built yet)
    std::uint32_t edges = 0;  // into view_edges_
    std::uint32_t edge_count = 0;
    std::uint32_t circles = 0;  // into view_circles_
    std::uint32_t circle_count = 0;
    std::uint32_t solids = 0;  // into view_solids_
    std::uint32_t solid_count = 0;
  };

  BeamLayout layout_;
  std::vector<Edge> edges_;
  std::vector<Wall> walls_;
  std::vector<Circle> circles_;
  // Items: edge e is e, circle c is edges_.size() + c.
  UniformGrid grid_;
  // The same cells listing whole walls (w) and circles (walls_.size() + c) by their boxes: the
  // ones that may contain the origin.
  UniformGrid solids_;
  // Per cell (j * nx + i), the box the cell's items cover of it: a hit inside the cell lies in it.
  std::vector<Box2D> cell_items_;
  // The cast that last visited each item, so an item listed in several cells is swept once.
  mutable std::vector<std::uint32_t> visited_;
  mutable std::uint32_t cast_count_ = 0;
  // Per block of beams, a value no smaller than their largest range in the current cast.
  mutable std::vector<double> block_max_;
  std::vector<WallFrame> frames_;
  // The view grid: geometry only (no items), cells of about kViewCell m.
  UniformGrid view_grid_;
  // Per view cell (j * nx + i), built lazily by the cast (hence mutable): its potentially visible
  // edges (copied, so the sweep reads them in a row), circles, and the walls (w) and circles
  // (walls_.size() + c) that may contain or nearly touch an origin in it. A rebuild for a longer
  // range appends new lists and leaves the old ones unused.
  mutable std::vector<ViewCell> views_;
  mutable std::vector<Edge> view_edges_;
  mutable std::vector<std::uint32_t> view_circles_;
  mutable std::vector<std::uint32_t> view_solids_;
  // Beam directions relative to the sensor heading; rotated by the heading once per cast.
  std::vector<double> cos_;
  std::vector<double> sin_;
  double inverse_increment_ = 1.0;
};

}  // namespace wallfollow_rl

// Exact 2D ray casting of an evenly spaced fan of beams against the world's wall rectangles and
// circles. Instead of testing every beam against every edge, each edge that faces the origin is
// turned into the run of beam indices its angular interval covers, and only those beams are
// intersected (a per-segment angular interval sweep); each hit then costs a multiply-add and a
// division. A circle is swept the same way over the beams its angular radius covers, each meeting it
// at the nearer root of the ray-circle quadratic.
#pragma once

#include <cstddef>
#include <vector>

#include "wallfollow_rl/pose2d.hpp"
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
  // wall or a circle gives 0 for every beam. `ranges` is resized to the beam count.
  void cast(const Pose2D& origin, double max_range, std::vector<double>& ranges) const;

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

  void sweepEdge(const Edge& e, double ox, double oy, double heading, double max_range,
                 std::vector<double>& ranges) const;
  void sweepWindow(double from, double to, const Vec2& facing_dir, double dist, std::vector<double>& ranges) const;
  void sweepCircle(const Circle& c, double ox, double oy, double heading, double max_range,
                   std::vector<double>& ranges) const;
  void sweepCircleWindow(double from, double to, const Vec2& centre, double radius, double outside,
                         std::vector<double>& ranges) const;
  // The beams from..to (rad from the first beam) covers, as indices lo..hi; false when none.
  bool beamsIn(double from, double to, std::size_t& lo, std::size_t& hi) const;

  BeamLayout layout_;
  std::vector<Edge> edges_;
  std::vector<Wall> walls_;
  std::vector<Circle> circles_;
  // Beam directions relative to the sensor heading; rotated by the heading once per cast.
  std::vector<double> cos_;
  std::vector<double> sin_;
};

}  // namespace wallfollow_rl

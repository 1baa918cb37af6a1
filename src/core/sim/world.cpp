#include "wallfollow_rl/world.hpp"

#include <algorithm>
#include <cmath>

namespace wallfollow_rl
{

std::array<Vec2, 4> Wall::corners() const
{
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double hx = 0.5 * size.x;
  const double hy = 0.5 * size.y;
  const std::array<Vec2, 4> local = { { { -hx, -hy }, { hx, -hy }, { hx, hy }, { -hx, hy } } };
  std::array<Vec2, 4> out;
  for (std::size_t i = 0; i < 4; ++i)
  {
    out[i] = { center.x + c * local[i].x - s * local[i].y, center.y + s * local[i].x + c * local[i].y };
  }
  return out;
}

bool Wall::contains(double x, double y) const
{
  const double dx = x - center.x;
  const double dy = y - center.y;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return std::abs(c * dx + s * dy) < 0.5 * size.x && std::abs(-s * dx + c * dy) < 0.5 * size.y;
}

bool Wall::overlaps(const Wall& other) const
{
  const std::array<Vec2, 4> a = corners();
  const std::array<Vec2, 4> b = other.corners();
  // Two rectangles are disjoint exactly when one of their four edge normals separates them.
  for (const double axis : { yaw, yaw + M_PI / 2, other.yaw, other.yaw + M_PI / 2 })
  {
    const double cx = std::cos(axis);
    const double cy = std::sin(axis);
    double lo_a = 1e300, hi_a = -1e300, lo_b = 1e300, hi_b = -1e300;
    for (std::size_t i = 0; i < 4; ++i)
    {
      const double pa = a[i].x * cx + a[i].y * cy;
      const double pb = b[i].x * cx + b[i].y * cy;
      lo_a = std::min(lo_a, pa);
      hi_a = std::max(hi_a, pa);
      lo_b = std::min(lo_b, pb);
      hi_b = std::max(hi_b, pb);
    }
    if (hi_a <= lo_b || hi_b <= lo_a)
      return false;
  }
  return true;
}

bool Circle::overlaps(const Wall& rectangle) const
{
  // The rectangle's point nearest the centre, in the rectangle's own frame: the centre clamped to it.
  const double c = std::cos(rectangle.yaw);
  const double s = std::sin(rectangle.yaw);
  const double dx = center.x - rectangle.center.x;
  const double dy = center.y - rectangle.center.y;
  const double u = c * dx + s * dy;
  const double v = -s * dx + c * dy;
  const double hx = 0.5 * rectangle.size.x;
  const double hy = 0.5 * rectangle.size.y;
  const double gap_x = u - std::clamp(u, -hx, hx);
  const double gap_y = v - std::clamp(v, -hy, hy);
  return gap_x * gap_x + gap_y * gap_y < radius * radius;
}

Wall footprintAt(const Pose2D& pose, double x_min, double x_max, double half_width)
{
  Wall f;
  f.name = "footprint";
  const Pose2D centre = compose(pose, { 0.5 * (x_min + x_max), 0.0, 0.0 });
  f.center = { centre.x, centre.y };
  f.size = { x_max - x_min, 2.0 * half_width };
  f.yaw = pose.yaw;
  return f;
}

bool Region::contains(double x, double y) const
{
  // Even-odd rule: count crossings of a ray towards +x.
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x)
    {
      inside = !inside;
    }
  }
  return inside;
}

const Start* World::findStart(const std::string& name) const
{
  for (const Start& s : starts)
  {
    if (s.name == name)
    {
      return &s;
    }
  }
  return nullptr;
}

const Region* World::findRegion(const std::string& name) const
{
  for (const Region& g : regions)
  {
    if (g.name == name)
    {
      return &g;
    }
  }
  return nullptr;
}

std::string resolveWorldPath(const std::string& world, const std::string& worlds_dir, const std::string& base_dir)
{
  const bool bare = world.find('/') == std::string::npos && world.find('.') == std::string::npos;
  if (bare && !world.empty())
  {
    return worlds_dir + "/" + world + ".yaml";
  }
  if (!world.empty() && world[0] != '/' && !base_dir.empty())
  {
    return base_dir + "/" + world;
  }
  return world;
}

}  // namespace wallfollow_rl

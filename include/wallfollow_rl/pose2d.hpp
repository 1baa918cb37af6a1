// Planar geometry shared by the simulator core: points and poses in the world frame (m, rad).
#pragma once

#include <cmath>

namespace wallfollow_rl
{

struct Vec2
{
  double x = 0.0;
  double y = 0.0;
};

struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // rad, CCW from the world x axis
};

inline double normalizeAngle(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

// a ⊕ b: the pose b, given in a's frame, expressed in a's parent frame.
inline Pose2D compose(const Pose2D& a, const Pose2D& b)
{
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return { a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.yaw + b.yaw) };
}

// The pose whose composition with p is the identity.
inline Pose2D inverse(const Pose2D& p)
{
  const double c = std::cos(p.yaw);
  const double s = std::sin(p.yaw);
  return { -(c * p.x + s * p.y), s * p.x - c * p.y, -p.yaw };
}

}  // namespace wallfollow_rl

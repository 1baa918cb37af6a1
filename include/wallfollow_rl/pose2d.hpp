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

}  // namespace wallfollow_rl

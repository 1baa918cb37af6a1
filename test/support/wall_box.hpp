// Test helper shared by the ray-caster and simulator tests: a wall rectangle by its centre, size
// and yaw.
#pragma once

#include <string>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

inline Wall box(const std::string& name, double cx, double cy, double sx, double sy, double yaw = 0.0)
{
  Wall w;
  w.name = name;
  w.center = { cx, cy };
  w.size = { sx, sy };
  w.yaw = yaw;
  return w;
}

}  // namespace wallfollow_rl

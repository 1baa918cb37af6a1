// Test helpers shared by the ray-caster and simulator tests: a wall rectangle by its centre, size
// and yaw, and a seeded world of random rectangles and circles.
#pragma once

#include <cmath>
#include <random>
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

// A world of `n` random rectangles (any size, yaw, thin or thick) and n / 4 random circles over a
// square of `side` m: a uniform grid's cells then hold one to a handful of items.
inline World randomWorld(std::mt19937& gen, int n, double side)
{
  std::uniform_real_distribution<double> at(0.0, side);
  std::uniform_real_distribution<double> length(0.05, 4.0);
  std::uniform_real_distribution<double> thickness(0.02, 0.6);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> radius(0.02, 0.8);
  World w;
  w.name = "random";
  for (int i = 0; i < n; ++i)
  {
    w.walls.push_back(
        box("w" + std::to_string(i), at(gen), at(gen), length(gen), thickness(gen), i % 3 ? yaw(gen) : 0.0));
  }
  for (int i = 0; i < n / 4; ++i)
  {
    w.circles.push_back({ "c" + std::to_string(i), { at(gen), at(gen) }, radius(gen) });
  }
  return w;
}

}  // namespace wallfollow_rl

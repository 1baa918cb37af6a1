// Synthetic scans for the learner tests.
#pragma once

#include <cmath>
#include <vector>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{
namespace test
{

// A 360-beam LDS-01-like scan (angle_min 0, 1 degree) that owns its ranges.
struct TestScan
{
  std::vector<float> ranges = std::vector<float>(360, 0.0F);  // 0.0: no return, as the LDS-01 driver
  double angle_min = 0.0;
  double angle_increment = M_PI / 180.0;
  ScanView view() const
  {
    ScanView v;
    v.angle_min = angle_min;
    v.angle_increment = angle_increment;
    v.range_min = 0.12;
    v.range_max = 3.5;
    v.ranges = ranges.data();
    v.size = ranges.size();
    return v;
  }
};

// A wall on the right only: beams 245..329 degrees at d (330..335 would also be "front"), so the
// state is right=bin(d) front=far diag=bin(d) left=far.
inline TestScan rightWallScan(float d)
{
  TestScan s;
  for (int i = 245; i <= 329; ++i)
  {
    s.ranges[static_cast<std::size_t>(i)] = d;
  }
  return s;
}

}  // namespace test
}  // namespace wallfollow_rl

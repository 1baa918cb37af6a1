// The one bridge from sensor_msgs/LaserScan to the core's ScanView, for every ROS adapter.
#pragma once

#include <sensor_msgs/LaserScan.h>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{

// A view into `scan`: valid as long as the message lives.
inline ScanView scanViewOf(const sensor_msgs::LaserScan& scan)
{
  ScanView v;
  v.angle_min = scan.angle_min;
  v.angle_increment = scan.angle_increment;
  v.range_min = scan.range_min;
  v.range_max = scan.range_max;
  v.ranges = scan.ranges.data();
  v.size = scan.ranges.size();
  return v;
}

}  // namespace wallfollow_rl

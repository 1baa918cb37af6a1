// The one bridge from sensor_msgs/LaserScan to the core's ScanView, for every ROS adapter.
#pragma once

#include <ros/time.h>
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

// The lockstep simulator sends its last scan again when a controller connects; a controller that
// answered both copies would put two commands on one period and leave lockstep a command behind.
// A copy has the stamp of the scan before it. The first scan is always new, also at stamp 0.0
// (the lockstep clock starts there, so a zero stamp cannot mean "none yet").
class ResentScanFilter
{
public:
  bool isNew(const ros::Time& stamp)
  {
    if (seen_ && stamp == last_)
    {
      return false;
    }
    seen_ = true;
    last_ = stamp;
    return true;
  }

private:
  bool seen_ = false;
  ros::Time last_;
};

}  // namespace wallfollow_rl

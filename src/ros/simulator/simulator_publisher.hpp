// What the simulator publishes: /clock, scan, odom, ground_truth, tf, collisions and the RViz
// markers (the robot's footprint and trail, the walls and circles), built from the SimWorld's state.
#pragma once

#include <geometry_msgs/Point.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/simulator_ros.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

class SimulatorPublisher
{
public:
  // `sim` and `params` outlive this; `period` is the control period (s).
  SimulatorPublisher(ros::NodeHandle nh, const SimulatorParams& params, SimWorld& sim, double period);
  // A scan rate drawn at a reset (randomise_scan_rate): the scans' scan_time from now on.
  void setPeriod(double period)
  {
    period_ = period;
  }

  // Every topic above, and the static base_footprint -> base_scan mount.
  void advertise();
  void publishClock();
  bool publishCollisions();  // true when there was one
  void publishState();       // odom, ground truth, tf, then the scan
  void publishWorldMarkers();
  void publishRobotMarkers(bool force);
  // The last scan once more (a new cmd_vel publisher in lockstep, docs/design.md).
  void resendScan()
  {
    if (last_scan_)
    {
      scan_pub_.publish(last_scan_);
    }
  }
  void clearTrail()
  {
    trail_.clear();
  }
  // The time /clock last said (ns; -1 before the first).
  std::int64_t clockNs() const
  {
    return clock_ns_;
  }
  const ros::WallTime& lastScanWall() const
  {
    return last_scan_wall_;
  }

private:
  std::string frame(const std::string& name) const
  {
    return params_.frame_prefix + name;
  }

  ros::NodeHandle nh_;
  const SimulatorParams& params_;
  SimWorld& sim_;
  double period_;
  ros::Publisher clock_pub_;
  ros::Publisher scan_pub_;
  ros::Publisher odom_pub_;
  ros::Publisher truth_pub_;
  ros::Publisher collision_pub_;
  ros::Publisher world_markers_pub_;
  ros::Publisher robot_markers_pub_;
  ros::Publisher tf_pub_;  // /tf (own publisher: tf2_ros's broadcaster has a fixed queue of 100)
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_;
  ros::WallTime last_scan_wall_;
  // Sent again to a controller that connects late.
  sensor_msgs::LaserScanConstPtr last_scan_;
  std::vector<float> readings_;
  std::deque<geometry_msgs::Point> trail_;
  WallThrottle marker_throttle_;
  std::int64_t clock_ns_ = -1;
};

}  // namespace wallfollow_rl

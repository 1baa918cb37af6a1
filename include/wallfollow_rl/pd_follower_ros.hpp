// ROS adapter of the PD wall-follower baseline: one cmd_vel per scan (so it drives the lockstep
// simulator exactly like the learner does), parameters under ~ named as PdWallFollowerConfig.
#pragma once

#include <ros/ros.h>

#include <memory>

#include <sensor_msgs/LaserScan.h>

#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

class PdFollowerRos
{
public:
  PdFollowerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

  // Reads, checks and logs the parameters; subscribes. False after one clear error.
  bool init();

private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Subscriber scan_sub_;
  ResentScanFilter resent_;
  ros::Publisher cmd_pub_;
  std::unique_ptr<PdWallFollower> follower_;
  // A scan with fewer real returns (or bad metadata) stops the robot, as in the learner.
  int min_scan_returns_ = kDefaultMinScanReturns;
  ros::WallTimer master_timer_;
  MasterWatch master_watch_{ "pd_follower" };
  PrivateParams private_params_{ pnh_ };
};

}  // namespace wallfollow_rl

// Evaluate mode on a played bag (docs/rosbag.md): the table's greedy action on each scan beside the
// recorded one (recorded/transition, or recorded/cmd_vel), with the agreement and the state visits.
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include <fstream>
#include <memory>

#include "learner_setup.hpp"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/recorded_actions.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

namespace wallfollow_rl
{

class BagComparison
{
public:
  BagComparison(ros::NodeHandle nh, LearnerSetup& setup) : nh_(nh), setup_(setup) {}

  // Subscribes to the recorded actions and opens <out>/bag_steps.csv.
  void start();
  void compareScan(const ScanView& view, const ros::Time& stamp);
  // The bag is over: no scan for ~bag_end_timeout wall s after the first.
  bool ended(const ros::WallTime& now) const;
  // The report, once; false when it could not be written.
  bool writeReport();

private:
  void recordedTransitionCallback(const Transition::ConstPtr& msg);
  void recordedCommandCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void logComparison(const ActionComparison& c);

  ros::NodeHandle nh_;
  LearnerSetup& setup_;
  RecordedActions recorded_;
  ros::Subscriber recorded_transition_sub_;
  ros::Subscriber recorded_cmd_sub_;
  std::ofstream comparison_csv_;
  ros::WallTime last_scan_wall_;
  bool report_written_ = false;
};

}  // namespace wallfollow_rl

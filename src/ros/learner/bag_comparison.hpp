// Evaluate mode on a played bag (docs/rosbag.md): the table's greedy action on each scan beside the
// recorded one (recorded/transition, or recorded/cmd_vel), with the agreement and the state visits.
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include <fstream>
#include <memory>
#include <string>

#include "learner_setup.hpp"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/greedy_policy.hpp"
#include "wallfollow_rl/recorded_actions.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

namespace wallfollow_rl
{

// The scans (topic scan or /scan) that `rosbag play -s start` plays from the bag files `bags`
// (space separated, relative to `launch_dir`). Throws std::runtime_error naming the bag when one
// cannot be opened (empty, truncated: no index) or none holds a message.
long scansInBags(const std::string& bags, const std::string& launch_dir, double start);

class BagComparison
{
public:
  BagComparison(ros::NodeHandle nh, LearnerSetup& setup)
    : nh_(nh), setup_(setup), policy_(setup.agent().stateSpace(), setup.agent().table())
  {
  }

  // Checks and counts the scans of ~bag when it is set, subscribes to the recorded actions and
  // opens <out>/bag_steps.csv. False, after a logged error, when the bag cannot be played.
  bool start();
  // Every scan message that arrives, usable or not (the count the bag's is checked against).
  void scanArrived();
  void compareScan(const ScanView& view, const ros::Time& stamp);
  // The bag is over: no scan for ~bag_end_timeout wall s after the first (or, with ~bag, none
  // within ~bag_start_timeout of the start).
  bool ended(const ros::WallTime& now) const;
  // The report, once; false when it could not be written, or (with ~bag) when fewer scans came
  // than the bag holds.
  bool writeReport();

private:
  void recordedTransitionCallback(const Transition::ConstPtr& msg);
  void recordedCommandCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void logComparison(const ActionComparison& c);

  ros::NodeHandle nh_;
  LearnerSetup& setup_;
  RecordedActions recorded_;
  // The table's choices as if it drove the bag (the action being driven is its own last one).
  GreedyPolicy policy_;
  ros::Subscriber recorded_transition_sub_;
  ros::Subscriber recorded_cmd_sub_;
  std::ofstream comparison_csv_;
  ros::WallTime last_scan_wall_;
  ros::WallTime start_wall_;
  long expected_scans_ = 0;  // the bag's scans from ~bag_start on; 0: not known
  long arrived_ = 0;
  bool report_written_ = false;
};

}  // namespace wallfollow_rl

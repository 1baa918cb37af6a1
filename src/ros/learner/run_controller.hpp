// Run mode (docs/nodes.md): greedy from a table, scan in and cmd_vel out only, as on a real robot.
// Its steps go out as `transition` messages, so a recorded demo carries stamped actions.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>

#include "learner_output.hpp"
#include "learner_setup.hpp"
#include "wallfollow_rl/greedy_policy.hpp"
#include "wallfollow_rl/reward.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

class RunController
{
public:
  RunController(LearnerSetup& setup, LearnerOutput& output);

  void handleScan(const sensor_msgs::LaserScan& msg);
  // No scan on `scan_sub`'s topic for ~scan_timeout wall s: stop rather than drive blind, or, while
  // nothing subscribes to cmd_vel (nothing to stop), say what the node waits for.
  void onTimer(const ros::WallTime& now, const ros::Subscriber& scan_sub);
  // The node stops: a real robot must not keep the last command after the node is gone.
  void stop();
  // Transitions published so far (the recorder's step count).
  int steps() const
  {
    return step_;
  }

private:
  // The scan's sector distances and state, as the greedy choice read them.
  void publishTransition(const SectorDistances& d, int state, const ros::Time& stamp, int action);
  // Once, from the stamps of the first scans: a rate far from ~scan_rate (the rate the table was
  // trained at) is warned about; the robot then drives a different distance between decisions.
  void checkScanRate(const ros::Time& stamp);

  LearnerSetup& setup_;
  LearnerOutput& output_;
  UnusableScans unusable_;
  ResentScanFilter resent_;
  Reward reward_;
  GreedyPolicy policy_;  // remembers the action being driven (state.previous_action)
  ros::WallTime scan_wall_;  // when the last scan arrived (watchdog)
  // The previous scan's state and action, for its `transition`.
  bool has_previous_ = false;
  int state_ = 0;
  int action_ = 0;
  int step_ = 0;
  ros::Time stamp_;
  ros::Time first_scan_stamp_;
  int scans_seen_ = 0;
};

}  // namespace wallfollow_rl

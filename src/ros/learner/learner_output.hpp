// What the learner publishes: the command answering each scan, its steps (`transition`), its
// episodes and, when recorded, the counts for bag_recorder (docs/rosbag.md).
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/record_ledger.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

namespace wallfollow_rl
{

constexpr double kStepMarkerRate = 10.0;  // Hz of wall time, at most, for `step_marker`

class LearnerOutput
{
public:
  LearnerOutput(ros::NodeHandle nh, const LearnerSettings& settings, const Agent& agent);

  // cmd_vel and transition, then the ledger when recorded, then (unless in run mode) episode.
  void advertise();

  // One of the agent's actions, paced by ~max_step_rate.
  void publishCommand(int action);
  // Zero cmd_vel: the answer to a scan that cannot be driven on.
  void publishStop();
  // A zero cmd_vel outside the answers to scans (no scan for a while, the node stopping).
  void publishZero();
  // The answer to the last scan once more (lockstep watchdog).
  void resendCommand();
  // A scan arrived: the last command was answered.
  void commandAnswered()
  {
    cmd_outstanding_ = false;
  }
  bool commandOutstanding() const
  {
    return cmd_outstanding_;
  }
  const ros::WallTime& lastCommandWall() const
  {
    return last_cmd_wall_;
  }
  int commandSubscribers() const
  {
    return cmd_pub_.getNumSubscribers();
  }
  std::string commandTopic() const
  {
    return cmd_pub_.getTopic();
  }

  void publishTransition(const StepRecord& r, const ros::Time& stamp);
  void publishEpisode(const EpisodeSummary& s, const ros::Time& stamp);

  // The recorder is taken to listen once `transition` has a subscriber and `cmd_vel` one besides
  // the simulator. Any other subscriber counts too (a `rostopic echo transition` started before the
  // recorder makes the bag begin late), so tests count progress on `scan`.
  bool recorderReady() const
  {
    return !settings_.wait_for_recorder || (transition_pub_.getNumSubscribers() > 0 &&
                                            cmd_pub_.getNumSubscribers() > 1 && (!ledger_ || ledger_->listening()));
  }
  bool episodeSubscriberReady() const
  {
    return !settings_.wait_for_episode_subscriber || episode_pub_.getNumSubscribers() > 0;
  }
  // Recording: true once the bag holds everything this node published (or when not recorded).
  bool finishRecording(std::uint64_t steps, double timeout);

private:
  ros::NodeHandle nh_;
  const LearnerSettings& settings_;
  const Agent& agent_;
  ros::Publisher cmd_pub_;
  ros::Publisher transition_pub_;
  ros::Publisher episode_pub_;
  // RViz: the last step's state, action and reward as text over the robot, only while someone
  // listens and at most kStepMarkerRate per wall second (a lockstep run is not slowed).
  void publishStepMarker(const StepRecord& r);
  ros::Publisher step_marker_pub_;
  ros::WallTime last_step_marker_;
  // Recording (wait_for_recorder): tells bag_recorder what was published.
  std::unique_ptr<RecordLedger> ledger_;
  // The command answering the last scan, until the next scan arrives (lockstep watchdog).
  geometry_msgs::Twist last_cmd_;
  ros::WallTime last_cmd_wall_;
  bool cmd_outstanding_ = false;
};

// Scans that cannot be driven on (docs/design.md, "Safety and faults"): checked, counted and
// reported with a throttled warning.
class UnusableScans
{
public:
  UnusableScans(const Agent& agent, int min_scan_returns) : agent_(agent), min_scan_returns_(min_scan_returns) {}

  // False (after the warning) when no state can be read from the scan.
  bool usable(const ScanView& view, const ros::Time& stamp);

private:
  const Agent& agent_;
  int min_scan_returns_;
  long count_ = 0;
};

}  // namespace wallfollow_rl

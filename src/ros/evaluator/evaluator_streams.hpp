// The evaluator's inputs: what of scan, ground_truth, cmd_vel and collision counts for the
// evaluation, handed to the core's SamplePairing (sample_pairing.hpp), and the counts of what came in.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <string>
#include <vector>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/evaluation_report.hpp"
#include "wallfollow_rl/sample_pairing.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

class EvaluatorStreams
{
public:
  static constexpr double kStampTolerance = SamplePairing::kStampTolerance;

  // `pairing` outlives this; `scan_period` (s) is for counting gaps.
  EvaluatorStreams(ros::NodeHandle nh, SamplePairing& pairing, double scan_period);

  void subscribe();
  // Waits (wall time, up to `timeout` s) for publishers of scan, ground_truth and cmd_vel; false
  // (after one error) when they do not come.
  bool waitForPublishers(double timeout, MasterWatch& master_watch);

  // Messages count once the evaluation has started, from `stamp` (the reset's) on.
  void setStarted(bool started)
  {
    started_ = started;
  }
  void setStartStamp(double stamp)
  {
    start_stamp_ = stamp;
  }
  // The reset came with the simulator paused and the controller quiet.
  void setSettled(bool settled)
  {
    settled_ = settled;
  }
  // The robot was placed again: the stamps counted so far do not count.
  void restart();
  void markScanWall()
  {
    last_scan_wall_ = ros::WallTime::now();
  }
  const ros::WallTime& lastScanWall() const
  {
    return last_scan_wall_;
  }
  std::size_t commandsReceived() const
  {
    return cmds_received_;
  }
  // Set when a scan is older than the newest: the run ends.
  const std::string& clockWentBack() const
  {
    return clock_went_back_;
  }

  // pairing.assemble, with a warning when it dropped scans out of order.
  void assemble(bool flush);
  // Lockstep: re-pairs samples and commands when the ground truth shows a shifted pairing.
  void checkCommandAlignment();
  // The counts of what was stamped up to `end_time`.
  void countMessages(double end_time);
  const MessageCounts& counts() const
  {
    return counts_;
  }

private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void groundTruthCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void collisionCallback(const wallfollow_rl::Collision::ConstPtr& msg);
  // True for messages stamped inside the evaluation (after its start, before it is done).
  bool counting(double stamp) const;

  ros::NodeHandle nh_;
  SamplePairing& pairing_;
  double scan_period_;
  ros::Subscriber scan_sub_;
  ros::Subscriber ground_truth_sub_;
  ros::Subscriber cmd_sub_;
  ros::Subscriber collision_sub_;
  MessageCounts counts_;

  double start_stamp_ = 0.0;  // messages stamped earlier belong to before the evaluation
  bool started_ = false;
  bool settled_ = false;
  std::vector<double> scan_stamps_;          // of every scan and ground truth inside the evaluation,
  std::vector<double> ground_truth_stamps_;  // to count them over the evaluated span at the end
  std::size_t cmds_received_ = 0;            // all, also before the evaluation
  double last_scan_stamp_ = -1.0;
  double newest_scan_stamp_ = -1.0;  // of any scan, also before the evaluation
  std::string clock_went_back_;
  ros::WallTime last_scan_wall_;
};

}  // namespace wallfollow_rl

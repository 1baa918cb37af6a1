// Producer side of lossless recording (docs/rosbag.md): a node that publishes recorded topics
// tells bag_recorder how many messages it published on them, starts only once the recorder
// listens, and leaves only once the bag holds them. The counts are roscpp's own per-topic publish
// sequence, so no publishing call site needs to count.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <csignal>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "wallfollow_rl/RecordStatus.h"

namespace wallfollow_rl
{

class RecordLedger
{
public:
  // `topics` are names as the node advertises them (relative to nh); they must be advertised.
  RecordLedger(ros::NodeHandle nh, const std::vector<std::string>& topics);

  // True once the recorder is connected to all of this node's recorded topics. Counting starts
  // then: what was published before is not expected in the bag.
  bool listening();
  // Blocks (wall time) until listening() or `stop`; false on stop or shutdown.
  bool waitUntilListening(const volatile std::sig_atomic_t& stop);
  // Sends the final counts and waits up to `timeout` wall s for the recorder to hold them. False
  // (after one ROS_ERROR) when it does not: the bag misses some of this node's messages.
  bool finish(std::uint64_t steps, double timeout);

private:
  void publishCounts(std::uint64_t steps, bool final);
  void onStatus(const RecordStatus::ConstPtr& msg);
  std::uint64_t sequence(const std::string& topic) const;
  bool listed(const std::vector<std::string>& names) const;

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;         // status only, polled here: independent of the node's own loop
  std::vector<std::string> topics_;  // resolved
  std::map<std::string, std::uint64_t> baseline_;
  bool listening_ = false;
  RecordStatus status_;
  ros::Publisher counts_pub_;
  ros::Subscriber status_sub_;
};

}  // namespace wallfollow_rl

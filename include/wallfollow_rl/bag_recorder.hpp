// bag_recorder: records topics into a bag through the rosbag C++ API without ever dropping a
// message (unbounded subscriber queues), and checks at the end that the bag holds what the
// producing nodes report having published (RecordLedger). Replaces `rosbag record` in
// record.launch (docs/rosbag.md).
#pragma once

#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

#include <csignal>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wallfollow_rl/RecordCounts.h"
#include "wallfollow_rl/RecordStatus.h"
#include "wallfollow_rl/record_check.hpp"

namespace wallfollow_rl
{

struct BagRecorderParams
{
  std::vector<std::string> topics;  // as given (relative names are stored relative, like rosbag record)
  std::string name = "run";         // bag path without ".bag"
  bool stamp = false;               // append _YYYY-MM-DD-HH-MM-SS
  double split_size = 1024.0;       // MB per part (name_0.bag, name_1.bag, ...); 0: one file
  int max_splits = 0;               // keep the newest N parts; 0: all
  bool lz4 = true;
  double finish_timeout = 10.0;  // wall s to wait, at the end, for the producers' final counts
};

class SplitBag;

// The recorder: what is subscribed, the producers' counts and the verdict; the bag files are
// SplitBag's (src/ros/bag).
class BagRecorder
{
public:
  BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~BagRecorder();
  bool init();
  // Records until every producer has settled after sending final counts, or until `stop` (then
  // waits up to finish_timeout for them). Returns 0 when the bag is complete, 1 otherwise.
  int run(const volatile std::sig_atomic_t& stop);

private:
  void onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& event, const std::string& topic);
  void onCounts(const RecordCounts::ConstPtr& msg);
  void update();
  bool allSettled() const;

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  BagRecorderParams params_;
  std::vector<std::string> resolved_;
  std::vector<ros::Subscriber> subs_;
  std::map<std::string, ros::Subscriber> sub_of_;  // resolved topic -> subscription
  ros::Subscriber counts_sub_;
  ros::Publisher status_pub_;
  std::unique_ptr<SplitBag> bag_;
  std::uint64_t messages_ = 0;
  ReceivedCounts received_;
  std::map<std::string, ProducerCounts> producers_;
  std::map<std::string, int> connected_ticks_;  // node -> consecutive checks with all publishers connected
  RecordStatus status_;
  bool failed_ = false;
};

}  // namespace wallfollow_rl

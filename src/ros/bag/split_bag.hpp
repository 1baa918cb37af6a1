// The bag file(s) bag_recorder writes: parts of at most ~split_size MB (name_0.bag, name_1.bag,
// ...), the newest ~max_splits kept, each written as <part>.active and renamed when closed. Bag
// time is each message's own stamp.
#pragma once

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <topic_tools/shape_shifter.h>

#include <deque>
#include <map>
#include <string>

#include "wallfollow_rl/bag_recorder.hpp"

namespace wallfollow_rl
{

class SplitBag
{
public:
  // `base`: the path without ".bag"; `params` outlive this.
  SplitBag(const std::string& base, const BagRecorderParams& params) : base_(base), params_(params) {}

  // The first part. Throws rosbag::BagException.
  void open();
  // Writes the message (starting the next part when this one is full). Throws rosbag::BagException.
  void write(const ros::MessageEvent<const topic_tools::ShapeShifter>& event, const std::string& topic);
  // Closes and renames the part being written. Throws rosbag::BagException.
  void close();
  // The file being written.
  const std::string& activePath() const
  {
    return active_;
  }
  // Every part kept, oldest first.
  const std::deque<std::string>& parts() const
  {
    return parts_;
  }

private:
  void openPart();
  ros::Time stampOf(const topic_tools::ShapeShifter& msg, const std::string& topic);

  std::string base_;
  const BagRecorderParams& params_;
  rosbag::Bag bag_;
  int part_ = 0;
  std::deque<std::string> parts_;
  std::string active_;
  // Where a topic's messages carry their stamp (see stampOf), found from the first message.
  std::map<std::string, int> stamp_offset_;
  ros::Time newest_stamp_;  // the bag time of messages without a stamp of their own
};

}  // namespace wallfollow_rl

// The bag file(s) bag_recorder writes (split_bag.hpp).
#include "split_bag.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

namespace wallfollow_rl
{
namespace
{
constexpr int kNoStamp = -1;

// Byte offset of the stamp's seconds in a serialized message of this type: 4 for a message that
// starts with a std_msgs/Header (after its seq), 8 for a tf2_msgs/TFMessage (its first
// transform's header, after the array length and seq), kNoStamp otherwise.
int stampOffset(const topic_tools::ShapeShifter& msg)
{
  if (msg.getDataType() == "tf2_msgs/TFMessage")
  {
    return 8;
  }
  std::istringstream definition(msg.getMessageDefinition());
  for (std::string line; std::getline(definition, line);)
  {
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#')
    {
      continue;
    }
    const std::string field =
        line.substr(first, line.find('#') == std::string::npos ? std::string::npos : line.find('#') - first);
    return field.rfind("Header header", 0) == 0 || field.rfind("std_msgs/Header header", 0) == 0 ? 4 : kNoStamp;
  }
  return kNoStamp;
}
}  // namespace

void SplitBag::open()
{
  openPart();
}

void SplitBag::openPart()
{
  const std::string path = base_ + (params_.split_size > 0.0 ? "_" + std::to_string(part_) : "") + ".bag";
  active_ = path + ".active";
  bag_.open(active_, rosbag::bagmode::Write);
  bag_.setCompression(params_.lz4 ? rosbag::compression::LZ4 : rosbag::compression::Uncompressed);
  parts_.push_back(path);
}

void SplitBag::write(const ros::MessageEvent<const topic_tools::ShapeShifter>& event, const std::string& topic)
{
  // Bag time is the message's own stamp (its simulated time), not the time it arrived: in a full-speed
  // lockstep run the recorder's /clock lags, and bag times taken from it jump by up to 100 s,
  // which a played bag then reproduces as silent pauses. Messages without a stamp take the newest.
  const ros::Time t = stampOf(*event.getConstMessage(), topic);
  bag_.write(topic, t, event.getConstMessage(), event.getConnectionHeaderPtr());
  if (params_.split_size > 0.0 && static_cast<double>(bag_.getSize()) > params_.split_size * 1048576.0)
  {
    close();
    ++part_;
    openPart();
  }
}

void SplitBag::close()
{
  bag_.close();
  std::rename(active_.c_str(), parts_.back().c_str());
  if (params_.max_splits > 0)
  {
    while (static_cast<int>(parts_.size()) > params_.max_splits)
    {
      std::remove(parts_.front().c_str());
      parts_.pop_front();
    }
  }
}

ros::Time SplitBag::stampOf(const topic_tools::ShapeShifter& msg, const std::string& topic)
{
  auto it = stamp_offset_.find(topic);
  if (it == stamp_offset_.end())
  {
    it = stamp_offset_.emplace(topic, stampOffset(msg)).first;
  }
  const int offset = it->second;
  if (offset != kNoStamp && msg.size() >= static_cast<std::uint32_t>(offset + 8))
  {
    std::vector<std::uint8_t> bytes(msg.size());
    ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    msg.write(out);
    std::uint32_t sec = 0;
    std::uint32_t nsec = 0;
    std::memcpy(&sec, bytes.data() + offset, 4);
    std::memcpy(&nsec, bytes.data() + offset + 4, 4);
    const ros::Time stamp(sec, std::min<std::uint32_t>(nsec, 999999999U));
    if (!stamp.isZero() || newest_stamp_.isZero())
    {
      newest_stamp_ = std::max(newest_stamp_, stamp);
      return stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp;
    }
  }
  return newest_stamp_ < ros::TIME_MIN ? ros::TIME_MIN : newest_stamp_;
}

}  // namespace wallfollow_rl

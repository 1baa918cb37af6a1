#include "wallfollow_rl/bag_recorder.hpp"

#include <ros/callback_queue.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <sstream>

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "bag_recorder";
// A producer counts as listened to after this many consecutive 10 Hz checks found every one of its
// recorded topics connected (the subscriber side sees a link a moment before the publisher does).
constexpr int kConnectedTicks = 2;

std::string dateSuffix()
{
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "_%Y-%m-%d-%H-%M-%S", std::localtime(&now));
  return buf;
}

std::vector<std::string> splitWords(const std::string& s)
{
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}
}  // namespace

BagRecorder::BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool BagRecorder::init()
{
  BagRecorderParams& p = params_;
  std::string topics;
  pnh_.param("topics", topics, topics);
  p.topics = splitWords(topics);
  pnh_.param("name", p.name, p.name);
  pnh_.param("stamp", p.stamp, p.stamp);
  pnh_.param("split_size", p.split_size, p.split_size);
  pnh_.param("max_splits", p.max_splits, p.max_splits);
  pnh_.param("lz4", p.lz4, p.lz4);
  pnh_.param("finish_timeout", p.finish_timeout, p.finish_timeout);
  const auto bad = [this](const std::string& name, const std::string& why) {
    ROS_FATAL_STREAM_NAMED(kLog, "parameter " << pnh_.resolveName(name) << ": " << why);
    return false;
  };
  if (p.topics.empty())
    return bad("topics", "must name at least one topic (space separated)");
  if (p.name.empty())
    return bad("name", "must name the bag");
  if (!(p.split_size >= 0.0))
    return bad("split_size", "must be >= 0 MB (0: one file)");
  if (p.max_splits < 0)
    return bad("max_splits", "must be >= 0 (0: keep all parts)");
  if (!(p.finish_timeout > 0.0))
    return bad("finish_timeout", "must be > 0 s");

  base_ = p.name;
  if (base_.size() > 4 && base_.compare(base_.size() - 4, 4, ".bag") == 0)
    base_.resize(base_.size() - 4);
  if (p.stamp)
    base_ += dateSuffix();
  try
  {
    openPart();
  }
  catch (const rosbag::BagException& e)
  {
    ROS_FATAL_STREAM_NAMED(kLog, "cannot open the bag " << active_ << ": " << e.what());
    return false;
  }
  for (const std::string& topic : p.topics)
  {
    const std::string resolved = nh_.resolveName(topic);
    if (std::find(resolved_.begin(), resolved_.end(), resolved) != resolved_.end())
      continue;
    resolved_.push_back(resolved);
    ros::SubscribeOptions ops;
    ops.topic = topic;
    ops.queue_size = 0;  // unbounded: a busy recorder delays, never drops
    ops.md5sum = ros::message_traits::md5sum<topic_tools::ShapeShifter>();
    ops.datatype = ros::message_traits::datatype<topic_tools::ShapeShifter>();
    ops.helper =
        boost::make_shared<ros::SubscriptionCallbackHelperT<const ros::MessageEvent<const topic_tools::ShapeShifter>&>>(
            [this, topic](const ros::MessageEvent<const topic_tools::ShapeShifter>& e) { onMessage(e, topic); });
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    sub_of_[resolved] = nh_.subscribe(ops);
  }
  counts_sub_ = nh_.subscribe("record_counts", 0, &BagRecorder::onCounts, this);
  status_pub_ = nh_.advertise<RecordStatus>("record_status", 1, true);
  status_pub_.publish(status_);
  ROS_INFO_STREAM_NAMED(
      kLog, "recording " << resolved_.size() << " topics into " << active_
                         << (p.split_size > 0.0 ? " (split every " + std::to_string(p.split_size) + " MB)" : "")
                         << (p.lz4 ? ", LZ4" : ""));
  return true;
}

void BagRecorder::openPart()
{
  const std::string path = base_ + (params_.split_size > 0.0 ? "_" + std::to_string(part_) : "") + ".bag";
  active_ = path + ".active";
  bag_.open(active_, rosbag::bagmode::Write);
  bag_.setCompression(params_.lz4 ? rosbag::compression::LZ4 : rosbag::compression::Uncompressed);
  parts_.push_back(path);
}

void BagRecorder::closePart()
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

ros::Time BagRecorder::stampOf(const topic_tools::ShapeShifter& msg, const std::string& topic)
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

void BagRecorder::onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& event, const std::string& topic)
{
  if (status_.closed || failed_)
  {
    return;
  }
  // Bag time is the message's own stamp (its simulated time), not the time it arrived: in a full-speed
  // lockstep run the recorder's /clock lags, and bag times taken from it jump by up to 100 s,
  // which a played bag then reproduces as silent pauses. Messages without a stamp take the newest.
  const ros::Time t = stampOf(*event.getConstMessage(), topic);
  try
  {
    bag_.write(topic, t, event.getConstMessage(), event.getConnectionHeaderPtr());
    if (params_.split_size > 0.0 && static_cast<double>(bag_.getSize()) > params_.split_size * 1048576.0)
    {
      closePart();
      ++part_;
      openPart();
    }
  }
  catch (const rosbag::BagException& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "cannot write to " << active_ << ": " << e.what() << "; the recording fails");
    failed_ = true;
    return;
  }
  ++messages_;
  ++received_[nh_.resolveName(topic)][event.getPublisherName()];
}

void BagRecorder::onCounts(const RecordCounts::ConstPtr& msg)
{
  ProducerCounts& p = producers_[msg->node];
  p.node = msg->node;
  p.steps = msg->steps;
  p.final = msg->final;
  p.published.clear();
  for (std::size_t i = 0; i < msg->topics.size() && i < msg->counts.size(); ++i)
  {
    p.published[msg->topics[i]] = msg->counts[i];
  }
}

bool BagRecorder::allSettled() const
{
  return !producers_.empty() && status_.settled.size() == producers_.size();
}

void BagRecorder::update()
{
  RecordStatus next;
  for (const auto& [node, p] : producers_)
  {
    bool connected = true;
    for (const auto& [topic, count] : p.published)
    {
      const auto s = sub_of_.find(topic);
      if (s != sub_of_.end() && s->second.getNumPublishers() == 0)
        connected = false;
    }
    int& ticks = connected_ticks_[node];
    if (connected)
      ++ticks;
    else if (ticks < kConnectedTicks)
      ticks = 0;  // once listened to, a producer stays so
    if (ticks >= kConnectedTicks)
      next.listening.push_back(node);
    if (p.final && producerSettled(p, received_, resolved_))
      next.settled.push_back(node);
  }
  if (next.listening != status_.listening || next.settled != status_.settled)
  {
    status_.listening = next.listening;
    status_.settled = next.settled;
    status_pub_.publish(status_);
  }
}

int BagRecorder::run(const volatile std::sig_atomic_t& stop)
{
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  ros::WallTime next_update = ros::WallTime::now();
  ros::WallTime stopped;
  while (ros::ok())
  {
    queue->callAvailable(ros::WallDuration(0.01));
    const ros::WallTime now = ros::WallTime::now();
    if (now < next_update)
      continue;
    next_update = now + ros::WallDuration(0.1);
    update();
    if (failed_ || allSettled())
      break;
    if (stop && stopped.isZero())
      stopped = now;
    if (!stopped.isZero() && (producers_.empty() || (now - stopped).toSec() > params_.finish_timeout))
      break;
  }
  // Whatever is still queued belongs in the bag.
  queue->callAvailable(ros::WallDuration(0));
  std::vector<ProducerCounts> producers;
  for (const auto& [node, p] : producers_)
    producers.push_back(p);
  const RecordingVerdict v = checkRecording(producers, received_, resolved_);
  const bool complete = v.complete && !failed_;
  try
  {
    closePart();
  }
  catch (const rosbag::BagException& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "cannot close " << active_ << ": " << e.what());
  }
  std::ostringstream files;
  for (const std::string& f : parts_)
    files << (files.tellp() > 0 ? " " : "") << f;
  std::ostringstream line;
  if (producers.empty())
  {
    line << "bag " << files.str() << ": " << messages_
         << " messages, not checked (no node reported its counts): " << v.report;
  }
  else
  {
    line << (complete ? "bag complete: " : "bag INCOMPLETE: ") << files.str() << ": " << messages_ << " messages; "
         << v.report;
  }
  status_.settled.clear();
  for (const ProducerCounts& p : producers)
  {
    if (p.final && producerSettled(p, received_, resolved_))
      status_.settled.push_back(p.node);
  }
  status_.closed = true;
  status_.complete = complete;
  status_.report = line.str();
  status_pub_.publish(status_);
  if (complete)
  {
    ROS_INFO_STREAM_NAMED(kLog, line.str());
  }
  else
  {
    ROS_ERROR_STREAM_NAMED(kLog, line.str() << (failed_ ? " (writing failed)" : ""));
  }
  // Leave the status up a moment for producers still waiting on it.
  const ros::WallTime linger = ros::WallTime::now() + ros::WallDuration(0.5);
  while (ros::ok() && ros::WallTime::now() < linger)
    queue->callAvailable(ros::WallDuration(0.01));
  return complete ? 0 : 1;
}

}  // namespace wallfollow_rl

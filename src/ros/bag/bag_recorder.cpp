// The recorder node: subscriptions, the producers' counts, the verdict on the bag.
#include "wallfollow_rl/bag_recorder.hpp"

#include "split_bag.hpp"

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

BagRecorder::~BagRecorder() = default;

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

  std::string base = p.name;
  if (base.size() > 4 && base.compare(base.size() - 4, 4, ".bag") == 0)
    base.resize(base.size() - 4);
  if (p.stamp)
    base += dateSuffix();
  bag_ = std::make_unique<SplitBag>(base, params_);
  try
  {
    bag_->open();
  }
  catch (const rosbag::BagException& e)
  {
    ROS_FATAL_STREAM_NAMED(kLog, "cannot open the bag " << bag_->activePath() << ": " << e.what());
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
      kLog, "recording " << resolved_.size() << " topics into " << bag_->activePath()
                         << (p.split_size > 0.0 ? " (split every " + std::to_string(p.split_size) + " MB)" : "")
                         << (p.lz4 ? ", LZ4" : ""));
  return true;
}

void BagRecorder::onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& event, const std::string& topic)
{
  if (status_.closed || failed_)
  {
    return;
  }
  try
  {
    bag_->write(event, topic);
  }
  catch (const rosbag::BagException& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog,
                           "cannot write to " << bag_->activePath() << ": " << e.what() << "; the recording fails");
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
    bag_->close();
  }
  catch (const rosbag::BagException& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "cannot close " << bag_->activePath() << ": " << e.what());
  }
  std::ostringstream files;
  for (const std::string& f : bag_->parts())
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

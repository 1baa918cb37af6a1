#include "wallfollow_rl/record_ledger.hpp"

#include <ros/publication.h>
#include <ros/topic_manager.h>

#include <algorithm>

#include "wallfollow_rl/RecordCounts.h"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "record";
}  // namespace

RecordLedger::RecordLedger(ros::NodeHandle nh, const std::vector<std::string>& topics) : nh_(nh)
{
  for (const std::string& t : topics)
  {
    topics_.push_back(nh_.resolveName(t));
  }
  ros::NodeHandle status_nh(nh_);
  status_nh.setCallbackQueue(&queue_);
  counts_pub_ = nh_.advertise<RecordCounts>("record_counts", 1, true);
  status_sub_ = status_nh.subscribe("record_status", 10, &RecordLedger::onStatus, this);
  publishCounts(0, false);  // registers the node with the recorder
}

std::uint64_t RecordLedger::sequence(const std::string& topic) const
{
  const ros::PublicationPtr p = ros::TopicManager::instance()->lookupPublication(topic);
  return p ? p->getSequence() : 0;
}

bool RecordLedger::listed(const std::vector<std::string>& names) const
{
  return std::find(names.begin(), names.end(), ros::this_node::getName()) != names.end();
}

void RecordLedger::onStatus(const RecordStatus::ConstPtr& msg)
{
  status_ = *msg;
}

bool RecordLedger::listening()
{
  queue_.callAvailable(ros::WallDuration(0));
  if (!listening_ && listed(status_.listening))
  {
    listening_ = true;
    for (const std::string& t : topics_)
      baseline_[t] = sequence(t);
    ROS_INFO_STREAM_NAMED(kLog, "the recorder listens; counting " << topics_.size() << " recorded topics");
  }
  return listening_;
}

bool RecordLedger::waitUntilListening(const volatile std::sig_atomic_t& stop)
{
  ros::WallTime last_log = ros::WallTime::now();
  while (!listening())
  {
    if (stop || !ros::ok())
    {
      return false;
    }
    if ((ros::WallTime::now() - last_log).toSec() > 5.0)
    {
      last_log = ros::WallTime::now();
      ROS_INFO_STREAM_NAMED(kLog, "waiting for the recorder (bag_recorder) to listen");
    }
    queue_.callAvailable(ros::WallDuration(0.01));
  }
  return true;
}

void RecordLedger::publishCounts(std::uint64_t steps, bool final)
{
  RecordCounts msg;
  msg.node = ros::this_node::getName();
  msg.steps = steps;
  msg.final = final;
  for (const std::string& t : topics_)
  {
    msg.topics.push_back(t);
    const auto b = baseline_.find(t);
    msg.counts.push_back(final && b != baseline_.end() ? sequence(t) - b->second : 0);
  }
  counts_pub_.publish(msg);
}

bool RecordLedger::finish(std::uint64_t steps, double timeout)
{
  listening();
  if (!listening_ && status_.listening.empty() && counts_pub_.getNumSubscribers() == 0)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "recording: no recorder ever listened; the bag (if any) misses this node's messages");
    return false;
  }
  publishCounts(steps, true);
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::WallTime::now() < until)
  {
    queue_.callAvailable(ros::WallDuration(0.01));
    if (listed(status_.settled))
    {
      return true;
    }
    if (status_.closed)
    {
      break;
    }
  }
  ROS_ERROR_STREAM_NAMED(kLog, "recording: the bag does not hold all messages of this node ("
                                   << (status_.closed ? "the recorder closed it without them"
                                                      : "no confirmation within " + std::to_string(timeout) + " s")
                                   << "); see the recorder's report");
  return false;
}

}  // namespace wallfollow_rl

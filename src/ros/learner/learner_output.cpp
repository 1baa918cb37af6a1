// What the learner publishes (learner_output.hpp).
#include "learner_output.hpp"

#include <visualization_msgs/Marker.h>

#include <boost/make_shared.hpp>

#include <iomanip>
#include <sstream>

#include "wallfollow_rl/EpisodeStats.h"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

LearnerOutput::LearnerOutput(ros::NodeHandle nh, const LearnerSettings& settings, const Agent& agent)
  : nh_(nh), settings_(settings), agent_(agent)
{}

void LearnerOutput::advertise()
{
  // Recording: unbounded queues (0), a recorder that falls behind delays, never loses (docs/rosbag.md).
  const std::uint32_t queue = settings_.wait_for_recorder ? 0 : 10;
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", queue);
  transition_pub_ = nh_.advertise<wallfollow_rl::Transition>("transition", settings_.wait_for_recorder ? 0 : 100);
  step_marker_pub_ = nh_.advertise<visualization_msgs::Marker>("step_marker", 1);
  const bool run = settings_.mode_id == LearnerMode::kRun;
  if (settings_.wait_for_recorder)
  {
    // Recorded: the counts of what this node publishes go to bag_recorder (docs/rosbag.md).
    std::vector<std::string> topics{ "cmd_vel", "transition" };
    if (!run)
    {
      topics.push_back("episode");
    }
    ledger_ = std::make_unique<RecordLedger>(nh_, topics);
  }
  if (!run)
  {
    episode_pub_ = nh_.advertise<wallfollow_rl::EpisodeStats>("episode", settings_.wait_for_recorder ? 0 : 100);
  }
}

void LearnerOutput::publishCommand(int action)
{
  if (settings_.max_step_rate > 0.0)
  {
    const ros::WallTime next = last_cmd_wall_ + ros::WallDuration(1.0 / settings_.max_step_rate);
    const ros::WallTime now = ros::WallTime::now();
    if (now < next)
    {
      (next - now).sleep();
    }
  }
  // A shared pointer: a simulator in the same nodelet manager gets it without serialization.
  const geometry_msgs::TwistPtr cmd = boost::make_shared<geometry_msgs::Twist>();
  cmd->linear.x = agent_.config().action.linear_speed;
  cmd->angular.z = agent_.config().action.angular[static_cast<std::size_t>(action)];
  cmd_pub_.publish(cmd);
  last_cmd_ = *cmd;
  last_cmd_wall_ = ros::WallTime::now();
  cmd_outstanding_ = true;
}

void LearnerOutput::publishStop()
{
  const geometry_msgs::Twist stop;
  cmd_pub_.publish(stop);
  last_cmd_ = stop;
  last_cmd_wall_ = ros::WallTime::now();
  cmd_outstanding_ = true;
}

void LearnerOutput::publishZero()
{
  cmd_pub_.publish(geometry_msgs::Twist());
}

void LearnerOutput::resendCommand()
{
  cmd_pub_.publish(last_cmd_);
  last_cmd_wall_ = ros::WallTime::now();
}

void LearnerOutput::publishTransition(const StepRecord& r, const ros::Time& stamp)
{
  publishStepMarker(r);
  // Its labels are two strings per step; a recorder subscribes before the first step.
  if (transition_pub_.getNumSubscribers() == 0)
  {
    return;
  }
  wallfollow_rl::Transition msg;
  msg.header.stamp = stamp;
  msg.episode = static_cast<std::uint32_t>(r.episode);
  msg.step = static_cast<std::uint32_t>(r.step);
  msg.state = static_cast<std::uint16_t>(r.state);
  msg.state_label = agent_.stateSpace().label(r.state);
  msg.action = static_cast<std::uint8_t>(r.action);
  msg.action_name = actionName(r.action);
  msg.reward = r.reward;
  msg.next_state = static_cast<std::uint16_t>(r.next_state);
  msg.next_state_label = agent_.stateSpace().label(r.next_state);
  msg.done = r.done;
  msg.greedy = r.greedy;
  msg.d_right = r.d_right;
  msg.d_front = r.d_front;
  transition_pub_.publish(msg);
}

void LearnerOutput::publishStepMarker(const StepRecord& r)
{
  if (step_marker_pub_.getNumSubscribers() == 0)
  {
    return;
  }
  const ros::WallTime now = ros::WallTime::now();
  if (now - last_step_marker_ < ros::WallDuration(1.0 / kStepMarkerRate))
  {
    return;
  }
  last_step_marker_ = now;
  visualization_msgs::Marker m;
  m.header.frame_id = settings_.marker_frame;  // stamp 0: the latest transform, also in lockstep
  m.ns = "learner";
  m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.position.z = 0.45;
  m.pose.orientation.w = 1.0;
  m.scale.z = 0.14;  // m: the height of a capital letter
  m.color.r = m.color.g = m.color.b = m.color.a = 1.0f;
  std::ostringstream text;
  text << agent_.stateSpace().label(r.state) << "\n"
       << actionName(r.action) << (r.greedy ? "" : " (explore)") << "  reward " << std::fixed << std::setprecision(2)
       << r.reward << (r.done ? "  done" : "");
  m.text = text.str();
  step_marker_pub_.publish(m);
}

void LearnerOutput::publishEpisode(const EpisodeSummary& s, const ros::Time& stamp)
{
  wallfollow_rl::EpisodeStats msg;
  msg.header.stamp = stamp;
  msg.episode = static_cast<std::uint32_t>(s.episode);
  msg.epsilon = s.epsilon;
  msg.steps = static_cast<std::uint32_t>(s.steps);
  msg.sim_time = s.sim_time;
  msg.total_reward = s.total_reward;
  msg.end_reason = endReasonName(s.end);
  msg.distance = s.distance;
  msg.good_band_share = s.good_band_share;
  msg.mean_abs_error = s.mean_abs_error;
  for (int a = 0; a < kNumActions; ++a)
  {
    msg.watched_actions.push_back(actionName(a));
    msg.watched_ratio.push_back(s.watched.ratio(a));
    msg.watched_visits.push_back(s.watched.visits(a));
  }
  episode_pub_.publish(msg);
}

bool LearnerOutput::finishRecording(std::uint64_t steps, double timeout)
{
  return !ledger_ || ledger_->finish(steps, timeout);
}

bool UnusableScans::usable(const ScanView& view, const ros::Time& stamp)
{
  const std::string problem = scanProblem(view, agent_.stateSpace().sectors(), min_scan_returns_);
  if (problem.empty())
  {
    return true;
  }
  ++count_;
  WF_WARN_WALL_THROTTLE(5.0, kLog,
                        "unusable scan at t=" << stamp << " (" << problem << "): stopping the robot; " << count_
                                              << " unusable scans so far");
  return false;
}

}  // namespace wallfollow_rl

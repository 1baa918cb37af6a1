// The learner's scan-driven loop: episodes, the lockstep protocol with the simulator (docs/design.md, "Lockstep protocol"),
// and what it publishes.
#include <unistd.h>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cstdio>

#include "wallfollow_rl/EpisodeStats.h"
#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";

std::string formatDuration(double seconds)
{
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
  {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  }
  else
  {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
  }
  return buf;
}
}  // namespace

void LearnerRos::collisionCallback(const Collision::ConstPtr& msg)
{
  // A contact stamped before the last reset belongs to the previous episode.
  if (msg->header.stamp < ignore_before_)
  {
    return;
  }
  if (!collision_pending_ || msg->header.stamp < collision_stamp_)
  {
    collision_stamp_ = msg->header.stamp;
  }
  collision_pending_ = true;
}

bool LearnerRos::collidedAt(const ros::Time& stamp, const ScanView& view)
{
  collision_queue_.callAvailable(ros::WallDuration(0));
  const auto touched = [&] { return collision_pending_ && stamp >= collision_stamp_; };
  if (!touched() && settings_.lockstep && settings_.collision_wait > 0.0)
  {
    if (sectorMin(view, Sector{ 0.0, 360.0 }) < settings_.contact_range)
    {
      // Either the contact message is a moment behind its scan or there was no contact; the
      // simulator waits for our command meanwhile, so the wait changes nothing but wall time.
      const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(settings_.collision_wait);
      for (ros::WallTime now = ros::WallTime::now(); !touched() && now < until; now = ros::WallTime::now())
      {
        collision_queue_.callAvailable(until - now);
      }
    }
  }
  if (!touched())
  {
    return false;
  }
  collision_pending_ = false;
  return true;
}

void LearnerRos::timerCallback(const ros::WallTimerEvent& /*event*/)
{
  const ros::WallTime now = ros::WallTime::now();
  master_watch_.poll();
  if (settings_.mode_id == LearnerMode::kRun)
  {
    // No scan: stop rather than drive blind. A lockstep simulator that published its first scan
    // before this node connected is waiting for a command; the stop command makes it step and scan.
    if ((now - scan_wall_).toSec() > settings_.scan_timeout && cmd_pub_.getNumSubscribers() > 0)
    {
      WF_WARN_WALL_THROTTLE(5.0, kLog, "no scan for " << settings_.scan_timeout << " s: stopping the robot");
      cmd_pub_.publish(geometry_msgs::Twist());
    }
    return;
  }
  if (recorded_ && phase_ != Phase::kDone && bagEnded(now))
  {
    writeBagReport();
    phase_ = Phase::kDone;
    return;
  }
  if (!settings_.use_reset || phase_ == Phase::kDone)
  {
    return;
  }
  if (phase_ == Phase::kConnecting)
  {
    // In lockstep a scan or command sent before the other side is connected is lost for good and
    // both sides would wait forever, so nothing starts before both are connected.
    if (!reset_client_.exists() || scan_sub_.getNumPublishers() == 0 || collision_sub_.getNumPublishers() == 0 ||
        cmd_pub_.getNumSubscribers() == 0 || !recorderReady())
    {
      WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for the simulator (reset service, scan, collision, cmd_vel)");
      return;
    }
    if (!episodeSubscriberReady())
    {
      WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for a subscriber of episode (~wait_for_episode_subscriber)");
      return;
    }
    startEpisode();
  }
  else if (phase_ == Phase::kAwaitingScan && (now - reset_wall_).toSec() > settings_.reset_retry)
  {
    ROS_WARN_STREAM_NAMED(kLog, "no scan within " << settings_.reset_retry << " s of the reset; resetting again");
    startEpisode();
  }
  else if (phase_ == Phase::kRunning && settings_.lockstep && cmd_outstanding_ &&
           (now - last_cmd_wall_).toSec() > settings_.reset_retry)
  {
    // A lockstep simulator waits for the command forever; if it was lost (a connection that broke
    // and came back), sending it again is the only way on. Seen once in many runs under load.
    ROS_WARN_STREAM_NAMED(kLog,
                          "no scan within " << settings_.reset_retry << " s of the last command; sending it again");
    cmd_pub_.publish(last_cmd_);
    last_cmd_wall_ = now;
  }
}

bool LearnerRos::requestReset()
{
  wallfollow_rl::Reset srv;
  if (starts_)
  {
    srv.request.start = starts_->startFor(next_episode_);
  }
  else
  {
    srv.request.random = true;
  }
  if (!reset_client_.isValid())
  {
    reset_client_ = nh_.serviceClient<wallfollow_rl::Reset>("reset", true);
  }
  if (!reset_client_.call(srv) || !srv.response.success)
  {
    if (!reset_client_.isValid())
    {
      reset_client_ = nh_.serviceClient<wallfollow_rl::Reset>("reset", true);
    }
    WF_ERROR_WALL_THROTTLE(5.0, kLog,
                           "reset of the simulator failed: " << (srv.response.message.empty() ? std::string("no answer")
                                                                                              : srv.response.message));
    return false;
  }
  ignore_before_ = srv.response.stamp;
  return true;
}

void LearnerRos::startEpisode()
{
  agent_->beginEpisode(next_episode_, settings_.episodes);
  collision_pending_ = false;
  if (!requestReset())
  {
    phase_ = Phase::kConnecting;
    return;
  }
  reset_wall_ = ros::WallTime::now();
  if (first_reset_wall_.isZero())
  {
    first_reset_wall_ = reset_wall_;
  }
  phase_ = Phase::kAwaitingScan;
}

void LearnerRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  try
  {
    handleScan(*msg);
  }
  catch (const std::exception& e)
  {
    // No input may end the node; whatever the checks in handleScan miss stops the robot instead.
    WF_ERROR_WALL_THROTTLE(5.0, kLog,
                           "scan at t=" << msg->header.stamp << " not handled, stopping the robot: " << e.what());
    publishStop();
  }
}

void LearnerRos::handleScan(const sensor_msgs::LaserScan& msg)
{
  if (phase_ == Phase::kDone || phase_ == Phase::kConnecting)
  {
    return;
  }
  const ros::Time stamp = msg.header.stamp;
  if (!resent_.isNew(stamp))
  {
    return;
  }
  cmd_outstanding_ = false;
  if (simulatorRestarted(stamp))
  {
    return;
  }
  const ScanView view = scanViewOf(msg);
  const bool run = settings_.mode_id == LearnerMode::kRun;
  if (run)
  {
    if (!recorderReady())
    {
      // A lockstep simulator waits meanwhile; the stop command of the timer restarts it.
      WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for the recorder to subscribe to transition");
      return;
    }
    scan_wall_ = ros::WallTime::now();
  }
  else if (settings_.use_reset && stamp < ignore_before_)
  {
    return;
  }
  const std::string problem = scanProblem(view, agent_->stateSpace().sectors(), settings_.min_scan_returns);
  if (!problem.empty())
  {
    ++unusable_scans_;
    WF_WARN_WALL_THROTTLE(5.0, kLog,
                          "unusable scan at t=" << stamp << " (" << problem << "): stopping the robot; "
                                                << unusable_scans_ << " unusable scans so far");
    if (run || !agent_->episodeRunning())
    {
      publishStop();
      return;
    }
    // No state can be read: the episode ends without an update (as in the in-process trainer),
    // and the reset that follows stops the robot (without resets, the stop command does).
    agent_->abortEpisode(EndReason::kUnusableScan);
    if (!settings_.use_reset)
    {
      publishStop();
    }
    publishEpisode(agent_->summary(), stamp);
    endEpisode();
    return;
  }
  if (run)
  {
    const int action = greedyAction(agent_->table().row(agent_->stateSpace().stateOf(view)));
    publishCommand(action);
    publishRunTransition(view, stamp, action);
    return;
  }
  if (recorded_)
  {
    compareScan(view, stamp);
  }
  if (phase_ == Phase::kAwaitingScan && !settings_.use_reset)
  {
    agent_->beginEpisode(next_episode_, settings_.episodes);
  }
  phase_ = Phase::kRunning;
  const bool collided = collidedAt(stamp, view);
  const StepResult result = agent_->step(view, stamp.toSec(), collided);
  if (result.has_record)
  {
    ++total_steps_;
    publishTransition(result.record, stamp);
  }
  if (!result.episodeOver())
  {
    publishCommand(result.action);
    return;
  }
  publishEpisode(agent_->summary(), stamp);
  endEpisode();
}

bool LearnerRos::simulatorRestarted(const ros::Time& stamp)
{
  const bool went_back = have_scan_stamp_ && stamp < last_scan_stamp_;
  const ros::Time before = last_scan_stamp_;
  have_scan_stamp_ = true;
  last_scan_stamp_ = stamp;
  if (!went_back || !settings_.use_reset || settings_.mode_id == LearnerMode::kRun)
  {
    return false;
  }
  // A simulator started again under this node begins at t=0 with a fresh world: every scan of it
  // would be older than the last reset and ignored, and both sides would wait for each other.
  ROS_WARN_STREAM_NAMED(kLog, "the simulator's clock went back from t=" << before << " to t=" << stamp
                                                                        << ": it was restarted; episode "
                                                                        << next_episode_ << " starts again");
  ignore_before_ = ros::Time();
  phase_ = Phase::kConnecting;
  return true;
}

void LearnerRos::publishStop()
{
  const geometry_msgs::Twist stop;
  cmd_pub_.publish(stop);
  last_cmd_ = stop;
  last_cmd_wall_ = ros::WallTime::now();
  cmd_outstanding_ = true;
}

void LearnerRos::endEpisode()
{
  const EpisodeSummary& s = agent_->summary();
  episodes_done_ = s.episode;
  next_episode_ = s.episode + 1;
  try
  {
    if (csv_)
    {
      csv_->write(s);
    }
    if (learningMode() && settings_.checkpoint_every > 0 && episodes_done_ % settings_.checkpoint_every == 0)
    {
      save(outPath("checkpoint.yaml"), episodes_done_);
    }
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    exit_code_ = 1;
    phase_ = Phase::kDone;
    return;
  }
  const bool last = next_episode_ > settings_.episodes;
  reportProgress(last);
  if (last)
  {
    finish();
  }
  else if (settings_.use_reset)
  {
    startEpisode();
  }
  else
  {
    phase_ = Phase::kAwaitingScan;
  }
}

void LearnerRos::finish()
{
  phase_ = Phase::kDone;
  if (!learningMode())
  {
    writeBagReport();
    ROS_INFO_STREAM_NAMED(kLog, "evaluation finished after " << episodes_done_ << " episodes");
    return;
  }
  try
  {
    save(outPath("q_table.yaml"), episodes_done_);
    save(outPath("checkpoint.yaml"), episodes_done_);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    exit_code_ = 1;
    return;
  }
  // From the first reset to the last step: the figure bench/lockstep_table.py reads.
  const double wall = std::max(1e-9, (ros::WallTime::now() - first_reset_wall_).toSec());
  char rate[96];
  std::snprintf(rate, sizeof(rate), "%ld steps in %.3f s wall = %.0f steps/s", total_steps_, wall, total_steps_ / wall);
  ROS_INFO_STREAM_NAMED(kLog, "training finished after " << episodes_done_ << " episodes (" << rate
                                                         << "); table saved to " << outPath("q_table.yaml"));
}

void LearnerRos::publishCommand(int action)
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
  cmd->linear.x = agent_->config().action.linear_speed;
  cmd->angular.z = agent_->config().action.angular[static_cast<std::size_t>(action)];
  cmd_pub_.publish(cmd);
  last_cmd_ = *cmd;
  last_cmd_wall_ = ros::WallTime::now();
  cmd_outstanding_ = true;
}

void LearnerRos::publishTransition(const StepRecord& r, const ros::Time& stamp)
{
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
  msg.state_label = agent_->stateSpace().label(r.state);
  msg.action = static_cast<std::uint8_t>(r.action);
  msg.action_name = actionName(r.action);
  msg.reward = r.reward;
  msg.next_state = static_cast<std::uint16_t>(r.next_state);
  msg.next_state_label = agent_->stateSpace().label(r.next_state);
  msg.done = r.done;
  msg.greedy = r.greedy;
  msg.d_right = r.d_right;
  msg.d_front = r.d_front;
  transition_pub_.publish(msg);
}

void LearnerRos::publishEpisode(const EpisodeSummary& s, const ros::Time& stamp)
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

void LearnerRos::reportProgress(bool force)
{
  const ros::WallTime now = ros::WallTime::now();
  if (!force && (now - last_progress_wall_).toSec() < settings_.progress_period)
  {
    return;
  }
  last_progress_wall_ = now;
  const EpisodeSummary& s = agent_->summary();
  const double elapsed = std::max(1e-9, (now - started_wall_).toSec());
  const int done_here = episodes_done_ - first_episode_ + 1;
  const double eta = elapsed / std::max(1, done_here) * (settings_.episodes - episodes_done_);
  char line[256];
  std::snprintf(line, sizeof(line), "[%s] episode %d/%d  eps %.3f  steps %d  return %.1f  end %s  %.0f steps/s  ETA %s",
                settings_.mode.c_str(), s.episode, settings_.episodes, s.epsilon, s.steps, s.total_reward,
                endReasonName(s.end), total_steps_ / elapsed, formatDuration(eta).c_str());
  if (isatty(fileno(stdout)))
  {
    std::printf("\r\033[K%s%s", line, force ? "\n" : "");
    std::fflush(stdout);
  }
  else
  {
    ROS_INFO_STREAM_NAMED("progress", line);
  }
}

}  // namespace wallfollow_rl

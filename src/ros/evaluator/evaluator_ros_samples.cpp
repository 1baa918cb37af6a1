// Sample assembly of EvaluatorRos: buffers the four streams and turns them into time-ordered
// evaluation samples, re-scores on late collisions and shifted commands, and counts what came in
// (see evaluator_ros.hpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "wallfollow_rl/command_alignment.hpp"
#include "wallfollow_rl/evaluator_ros.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
// Below the TurtleBot3's 1.82 rad/s limit, so that the ground truth shows the command unclamped.
constexpr double kUnclampedRate = 1.75;
// A late command connection at 1,000+ lockstep steps per second can miss a few hundred commands.
constexpr int kMaxCommandShift = 400;

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

void EvaluatorRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  last_scan_wall_ = ros::WallTime::now();
  const double t = msg->header.stamp.toSec();
  if (newest_scan_stamp_ >= 0.0 && t < newest_scan_stamp_ - kStampTolerance && clock_went_back_.empty())
  {
    // A simulator started again under the evaluation: its scans (from t=0) would all be taken for
    // scans from before the evaluation, and the run would never end.
    std::ostringstream why;
    why << "the simulator's clock went back from t=" << newest_scan_stamp_ << " to t=" << t
        << " (it was restarted): the evaluated run is over";
    clock_went_back_ = why.str();
  }
  newest_scan_stamp_ = std::max(newest_scan_stamp_, t);
  if (!counting(t))
  {
    return;
  }
  if (last_scan_stamp_ >= 0.0 && std::fabs(t - last_scan_stamp_) <= kStampTolerance)
  {
    // The simulator sends its scan again when a controller connects late.
    ++counts_.duplicate_scans;
    return;
  }
  scan_stamps_.push_back(t);
  if (!lockstep_ && !scans_.empty())
  {
    scans_.back().has_cmd = have_cmd_;
    scans_.back().cmd = last_cmd_;
  }
  if (last_scan_stamp_ < 0.0)
  {
    // Commands queued so far answered scans from before the evaluation.
    cmds_.clear();
  }
  else if (t - last_scan_stamp_ > 1.5 * scan_period_)
  {
    WF_WARN_WALL_THROTTLE(5.0, kName, "scan gap of " << t - last_scan_stamp_ << " s at t = " << t);
  }
  last_scan_stamp_ = t;
  const ScanView view = scanViewOf(*msg);
  ScanRecord record;
  record.t = t;
  try
  {
    record.d_right = sectorMin(view, Sector{kRightSectorFromDeg, kRightSectorToDeg});
  }
  catch (const std::invalid_argument& e)
  {
    WF_WARN_WALL_THROTTLE(5.0, kName, "ignoring a malformed scan: " << e.what());
    return;
  }
  scans_.push_back(record);
  assemble(false);
}

void EvaluatorRos::groundTruthCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  if (!counting(msg->header.stamp.toSec()))
  {
    return;
  }
  ground_truth_stamps_.push_back(msg->header.stamp.toSec());
  PoseRecord p;
  p.t = msg->header.stamp.toSec();
  p.x = msg->pose.pose.position.x;
  p.y = msg->pose.pose.position.y;
  p.yaw = yawOf(msg->pose.pose.orientation);
  poses_.push_back(p);
  assemble(false);
}

void EvaluatorRos::cmdCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  ++cmds_received_;
  last_cmd_ = *msg;
  have_cmd_ = true;
  // Unstamped: after a settled reset every command answers a scan of the evaluation (even one
  // that overtook the reset's scan); otherwise only those after the first scan of the evaluation.
  if (started_ && !evaluation_->done() && (settled_ || last_scan_stamp_ >= 0.0))
  {
    cmds_.push_back(*msg);
    cmd_log_.push_back(*msg);
  }
  assemble(false);
}

void EvaluatorRos::collisionCallback(const wallfollow_rl::Collision::ConstPtr& msg)
{
  const double t = msg->header.stamp.toSec();
  const double last_t = samples_.empty() ? -1.0 : samples_.back().sample.t;
  // Still wanted after the stop when it is older than the last sample: it arrived late.
  if (!started_ || t < start_stamp_ - kStampTolerance || (evaluation_->done() && t > last_t + kStampTolerance))
  {
    return;
  }
  const CollisionRecord record{t, msg->pose.x, msg->pose.y, msg->wall};
  ROS_INFO_STREAM_NAMED(kName, "collision with '" << msg->wall << "' at t = " << t);
  if (t <= last_t + kStampTolerance)
  {
    WF_WARN_WALL_THROTTLE(5.0, kName, "collision stamped " << t << " arrived after the sample at " << last_t
                                                                     << "; scoring the run again");
    collision_log_.push_back(record);
    replay();
  }
  else
  {
    collisions_.push_back(record);
  }
  assemble(false);
}

bool EvaluatorRos::counting(double stamp) const
{
  return started_ && !evaluation_->done() && stamp >= start_stamp_ - kStampTolerance;
}

bool EvaluatorRos::poseAt(double t, PoseRecord* pose) const
{
  // The newest pose stamped at or before t, once a pose at or after t proves none better follows.
  const PoseRecord* best = nullptr;
  bool seen_later = false;
  for (const PoseRecord& p : poses_)
  {
    if (p.t <= t + kStampTolerance)
    {
      best = &p;
    }
    if (p.t >= t - kStampTolerance)
    {
      seen_later = true;
      break;
    }
  }
  if (!seen_later || best == nullptr)
  {
    return false;
  }
  *pose = *best;
  return true;
}

void EvaluatorRos::feedCollisionsUpTo(double t)
{
  while (!collisions_.empty() && collisions_.front().t <= t + kStampTolerance)
  {
    const CollisionRecord& c = collisions_.front();
    evaluation_->addCollision(c.t, c.x, c.y, c.wall);
    collision_log_.push_back(c);
    collisions_.pop_front();
  }
}

void EvaluatorRos::replay()
{
  // A collision came in after samples later than its stamp: score the run again from the start,
  // in time order as assemble() does, so that the collision ends the run (or fails the behaviour)
  // at the first sample stamped at or after it.
  std::stable_sort(collision_log_.begin(), collision_log_.end(),
                   [](const CollisionRecord& a, const CollisionRecord& b) { return a.t < b.t; });
  evaluation_ = makeEvaluation();
  std::size_t next_collision = 0;
  std::size_t kept = 0;
  while (kept < samples_.size() && !evaluation_->done())
  {
    const EvaluationSample& s = samples_[kept].sample;
    for (; next_collision < collision_log_.size() && collision_log_[next_collision].t <= s.t + kStampTolerance;
         ++next_collision)
    {
      const CollisionRecord& c = collision_log_[next_collision];
      evaluation_->addCollision(c.t, c.x, c.y, c.wall);
    }
    evaluation_->addSample(s);
    ++kept;
  }
  samples_.resize(kept);
  if (kept > 0)
  {
    last_sample_w_ = samples_.back().sample.w;
  }
}

void EvaluatorRos::checkCommandAlignment()
{
  const std::size_t n = samples_.size();
  std::vector<double> t(n);
  std::vector<double> yaw(n);
  std::vector<long> index(n);
  std::vector<double> w(cmd_log_.size());
  std::vector<bool> usable(n > 0 ? n - 1 : 0);
  const double first_collision = collision_log_.empty() ? std::numeric_limits<double>::infinity()
                                                        : collision_log_.front().t;
  for (std::size_t i = 0; i < n; ++i)
  {
    const EvaluationSample& s = samples_[i].sample;
    t[i] = s.t;
    yaw[i] = s.yaw;
    index[i] = samples_[i].cmd_index;
    if (i + 1 < n)
    {
      const EvaluationSample& e = samples_[i + 1].sample;
      const double dt = e.t - s.t;
      const double rate = std::atan2(std::sin(e.yaw - s.yaw), std::cos(e.yaw - s.yaw)) / dt;
      // Contact, resets and the simulator's clamp hide the command.
      usable[i] = e.t < first_collision && std::hypot(e.x - s.x, e.y - s.y) <= config_.reset_speed * dt &&
                  std::fabs(rate) < kUnclampedRate;
    }
  }
  for (std::size_t k = 0; k < cmd_log_.size(); ++k)
  {
    w[k] = cmd_log_[k].angular.z;
  }
  const CommandAlignment a = alignCommands(t, yaw, index, w, usable, kMaxCommandShift);
  counts_.command_shift = a.shift;
  counts_.command_error = a.error_after;
  if (a.shift == 0)
  {
    return;
  }
  ROS_WARN_STREAM_NAMED(kName, "commands were paired " << a.shift << " places off (the ground truth turned at "
                                                       << a.error_before << " rad/s from the paired commands, "
                                                       << a.error_after << " after re-pairing); re-scoring");
  for (SampleRecord& r : samples_)
  {
    const long k = r.cmd_index < 0 ? -1 : r.cmd_index + a.shift;
    r.commanded = k >= 0 && k < static_cast<long>(cmd_log_.size());
    r.cmd_index = r.commanded ? k : -1;
    if (r.commanded)
    {
      r.sample.v = cmd_log_[static_cast<std::size_t>(k)].linear.x;
      r.sample.w = cmd_log_[static_cast<std::size_t>(k)].angular.z;
    }
  }
  // Samples left without a command hold the next known one, so they add no switches.
  for (std::size_t i = samples_.size(); i-- > 1;)
  {
    if (!samples_[i - 1].commanded)
    {
      samples_[i - 1].sample.v = samples_[i].sample.v;
      samples_[i - 1].sample.w = samples_[i].sample.w;
    }
  }
  replay();
}

void EvaluatorRos::assemble(bool flush)
{
  // A sample is complete when the next scan is in (by then its collision and ground truth have
  // arrived, and in lockstep its command, unless a reset replaced it).
  while (!evaluation_->done() && (scans_.size() >= 2 || (flush && !scans_.empty())))
  {
    const ScanRecord& scan = scans_.front();
    PoseRecord pose;
    if (!poseAt(scan.t, &pose))
    {
      if (!flush)
      {
        return;
      }
      if (poses_.empty())
      {
        break;
      }
      pose = poses_.back();
    }
    SampleRecord record;
    record.exact_pose = std::fabs(pose.t - scan.t) <= kStampTolerance;
    EvaluationSample& sample = record.sample;
    sample.t = scan.t;
    sample.x = pose.x;
    sample.y = pose.y;
    sample.yaw = pose.yaw;
    sample.d_right = scan.d_right;
    bool commanded = false;
    if (lockstep_)
    {
      PoseRecord next;
      const bool reset_next = scans_.size() >= 2 && poseAt(scans_[1].t, &next) &&
                              std::hypot(next.x - pose.x, next.y - pose.y) >
                                  config_.reset_speed * (scans_[1].t - scan.t);
      if (!reset_next && !cmds_.empty())
      {
        sample.v = cmds_.front().linear.x;
        sample.w = cmds_.front().angular.z;
        record.cmd_index = static_cast<long>(cmd_log_.size() - cmds_.size());
        cmds_.pop_front();
        commanded = true;
      }
      else if (!reset_next && !flush)
      {
        return;  // its command is still on its way
      }
    }
    else if (scan.has_cmd)
    {
      sample.v = scan.cmd.linear.x;
      sample.w = scan.cmd.angular.z;
      commanded = true;
    }
    if (!commanded)
    {
      // No command of its own: holding the previous w does not count as a switch.
      sample.w = last_sample_w_;
    }
    record.commanded = commanded;
    if (!samples_.empty() && !(sample.t > samples_.back().sample.t))
    {
      // Cannot happen with one simulator per namespace; a second clock source would cause it.
      WF_WARN_WALL_THROTTLE(5.0, kName, "dropping a scan stamped " << sample.t << " after the sample at "
                                                                           << samples_.back().sample.t);
      scans_.pop_front();
      continue;
    }
    last_sample_w_ = sample.w;
    feedCollisionsUpTo(sample.t);
    evaluation_->addSample(sample);
    samples_.push_back(record);
    scans_.pop_front();
    while (poses_.size() > 1 && poses_[1].t <= sample.t + kStampTolerance)
    {
      poses_.pop_front();
    }
  }
}

void EvaluatorRos::countMessages(double end_time)
{
  // Streams arrive independently: count what was stamped within the evaluated span.
  std::vector<double> scans;
  std::copy_if(scan_stamps_.begin(), scan_stamps_.end(), std::back_inserter(scans),
               [end_time](double t) { return t <= end_time + kStampTolerance; });
  std::sort(scans.begin(), scans.end());
  counts_.scans = scans.size();
  counts_.scan_gaps = 0;
  for (std::size_t i = 1; i < scans.size(); ++i)
  {
    counts_.scan_gaps += scans[i] - scans[i - 1] > 1.5 * scan_period_ ? 1 : 0;
  }
  counts_.ground_truth = static_cast<std::size_t>(
      std::count_if(ground_truth_stamps_.begin(), ground_truth_stamps_.end(),
                    [end_time](double t) { return t <= end_time + kStampTolerance; }));
  counts_.samples = samples_.size();
  counts_.cmd_vel = static_cast<std::size_t>(
      std::count_if(samples_.begin(), samples_.end(), [](const SampleRecord& r) { return r.commanded; }));
  counts_.uncommanded = counts_.samples - counts_.cmd_vel;
  counts_.pose_mismatch = static_cast<std::size_t>(
      std::count_if(samples_.begin(), samples_.end(), [](const SampleRecord& r) { return !r.exact_pose; }));
  counts_.collisions = static_cast<std::size_t>(
      std::count_if(collision_log_.begin(), collision_log_.end(),
                    [end_time](const CollisionRecord& c) { return c.t <= end_time + kStampTolerance; }));
}

void EvaluatorRos::writeTrajectory()
{
  std::size_t c = 0;
  double previous = -std::numeric_limits<double>::infinity();
  for (const SampleRecord& r : samples_)
  {
    bool collided = false;
    for (; c < collision_log_.size() && collision_log_[c].t <= r.sample.t + kStampTolerance; ++c)
    {
      collided = collided || collision_log_[c].t > previous + kStampTolerance;
    }
    writeTrajectoryRow(trajectory_, r.sample, collided);
    previous = r.sample.t;
  }
  trajectory_.flush();
}

}  // namespace wallfollow_rl

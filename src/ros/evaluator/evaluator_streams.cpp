// The evaluator's inputs (evaluator_streams.hpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "evaluator_streams.hpp"

#include <ros/callback_queue.h>

#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
// A late command connection at 1,000+ lockstep steps per second can miss a few hundred commands.
constexpr int kMaxCommandShift = 400;

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
// Large enough that a lockstep run never drops a message while the evaluator writes its output.
constexpr uint32_t kQueueSize = 100000;
}  // namespace

EvaluatorStreams::EvaluatorStreams(ros::NodeHandle nh, SamplePairing& pairing, double scan_period)
  : nh_(nh), pairing_(pairing), scan_period_(scan_period)
{}

void EvaluatorStreams::subscribe()
{
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  scan_sub_ = nh_.subscribe("scan", kQueueSize, &EvaluatorStreams::scanCallback, this, hints);
  ground_truth_sub_ = nh_.subscribe("ground_truth", kQueueSize, &EvaluatorStreams::groundTruthCallback, this, hints);
  cmd_sub_ = nh_.subscribe("cmd_vel", kQueueSize, &EvaluatorStreams::cmdCallback, this, hints);
  collision_sub_ = nh_.subscribe("collision", kQueueSize, &EvaluatorStreams::collisionCallback, this, hints);
}

bool EvaluatorStreams::waitForPublishers(double timeout, MasterWatch& master_watch)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  // The controller must be up before the reset: its first command answers the reset's scan.
  while (ros::ok() && (scan_sub_.getNumPublishers() == 0 || ground_truth_sub_.getNumPublishers() == 0 ||
                       cmd_sub_.getNumPublishers() == 0))
  {
    master_watch.poll();
    WF_INFO_WALL_THROTTLE(5.0, kName,
                          "waiting for publishers of " << scan_sub_.getTopic() << ", " << ground_truth_sub_.getTopic()
                                                       << " and " << cmd_sub_.getTopic());
    if (ros::WallTime::now() > deadline)
    {
      ROS_ERROR_STREAM_NAMED(kName, "no publisher of " << scan_sub_.getTopic() << ", " << ground_truth_sub_.getTopic()
                                                       << " or " << cmd_sub_.getTopic() << " after " << timeout
                                                       << " s (are the simulator and a controller running?)");
      return false;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  return ros::ok();
}

void EvaluatorStreams::restart()
{
  scan_stamps_.clear();
  ground_truth_stamps_.clear();
  last_scan_stamp_ = -1.0;
}

void EvaluatorStreams::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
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
  if (last_scan_stamp_ >= 0.0 && t - last_scan_stamp_ > 1.5 * scan_period_)
  {
    WF_WARN_WALL_THROTTLE(5.0, kName, "scan gap of " << t - last_scan_stamp_ << " s at t = " << t);
  }
  last_scan_stamp_ = t;
  double d_right = 0.0;
  try
  {
    d_right = sectorMin(scanViewOf(*msg), Sector{ kRightSectorFromDeg, kRightSectorToDeg });
  }
  catch (const std::invalid_argument& e)
  {
    WF_WARN_WALL_THROTTLE(5.0, kName, "ignoring a malformed scan: " << e.what());
    return;
  }
  pairing_.addScan(t, d_right);
  assemble(false);
}

void EvaluatorStreams::groundTruthCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  if (!counting(msg->header.stamp.toSec()))
  {
    return;
  }
  ground_truth_stamps_.push_back(msg->header.stamp.toSec());
  pairing_.addPose(msg->header.stamp.toSec(), msg->pose.pose.position.x, msg->pose.pose.position.y,
                   yawOf(msg->pose.pose.orientation));
  assemble(false);
}

void EvaluatorStreams::cmdCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  ++cmds_received_;
  // Unstamped: after a settled reset every command answers a scan of the evaluation (even one
  // that overtook the reset's scan); otherwise only those after the first scan of the evaluation.
  const bool queued = started_ && !pairing_.done() && (settled_ || last_scan_stamp_ >= 0.0);
  pairing_.addCommand(msg->linear.x, msg->angular.z, queued);
  assemble(false);
}

void EvaluatorStreams::collisionCallback(const wallfollow_rl::Collision::ConstPtr& msg)
{
  const double t = msg->header.stamp.toSec();
  const auto& samples = pairing_.samples();
  const double last_t = samples.empty() ? -1.0 : samples.back().sample.t;
  // Still wanted after the stop when it is older than the last sample: it arrived late.
  if (!started_ || t < start_stamp_ - kStampTolerance || (pairing_.done() && t > last_t + kStampTolerance))
  {
    return;
  }
  ROS_INFO_STREAM_NAMED(kName, "collision with '" << msg->wall << "' at t = " << t);
  if (pairing_.addCollision(TimedCollision{ t, msg->pose.x, msg->pose.y, msg->wall }))
  {
    WF_WARN_WALL_THROTTLE(
        5.0, kName,
        "collision stamped " << t << " arrived after the sample at " << last_t << "; the run was scored again");
  }
  assemble(false);
}

bool EvaluatorStreams::counting(double stamp) const
{
  return started_ && !pairing_.done() && stamp >= start_stamp_ - kStampTolerance;
}

void EvaluatorStreams::assemble(bool flush)
{
  const std::size_t dropped = pairing_.outOfOrderScans();
  pairing_.assemble(flush);
  if (pairing_.outOfOrderScans() != dropped)
  {
    // Cannot happen with one simulator per namespace; a second clock source would cause it.
    WF_WARN_WALL_THROTTLE(5.0, kName,
                          pairing_.outOfOrderScans() << " scans dropped: stamped no later than the sample before them");
  }
}

void EvaluatorStreams::checkCommandAlignment()
{
  const CommandAlignment a = pairing_.realignCommands(kMaxCommandShift);
  counts_.command_shift = a.shift;
  counts_.command_error = a.error_after;
  if (a.shift != 0)
  {
    ROS_WARN_STREAM_NAMED(kName, "commands were paired " << a.shift << " places off (the ground truth turned at "
                                                         << a.error_before << " rad/s from the paired commands, "
                                                         << a.error_after << " after re-pairing); re-scored");
  }
}

void EvaluatorStreams::countMessages(double end_time)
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
  counts_.ground_truth =
      static_cast<std::size_t>(std::count_if(ground_truth_stamps_.begin(), ground_truth_stamps_.end(),
                                             [end_time](double t) { return t <= end_time + kStampTolerance; }));
  const auto& samples = pairing_.samples();
  counts_.samples = samples.size();
  counts_.cmd_vel = static_cast<std::size_t>(
      std::count_if(samples.begin(), samples.end(), [](const PairedSample& r) { return r.commanded; }));
  counts_.uncommanded = counts_.samples - counts_.cmd_vel;
  counts_.pose_mismatch = static_cast<std::size_t>(
      std::count_if(samples.begin(), samples.end(), [](const PairedSample& r) { return !r.exact_pose; }));
  const auto& collisions = pairing_.collisions();
  counts_.collisions =
      static_cast<std::size_t>(std::count_if(collisions.begin(), collisions.end(), [end_time](const TimedCollision& c) {
        return c.t <= end_time + kStampTolerance;
      }));
}

}  // namespace wallfollow_rl

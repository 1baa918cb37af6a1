#include "wallfollow_rl/evaluator_ros.hpp"

#include <ros/callback_queue.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include <std_msgs/String.h>

#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
// Messages are matched by stamp; the simulator stamps ground truth and scan of one step alike.
constexpr double kStampTolerance = 1e-6;
// Large enough that a lockstep run never drops a message while the evaluator writes its output.
constexpr uint32_t kQueueSize = 100000;
// Wall seconds without a command after a reset before the reset is repeated, and how often.
constexpr double kKickAfter = 2.0;
constexpr int kMaxKicks = 5;

std::string paramText(XmlRpc::XmlRpcValue& v)
{
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return std::to_string(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    default:
      return v.toXml();
  }
}

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
}  // namespace

EvaluatorRos::EvaluatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh)
{
}

bool EvaluatorRos::readParameters()
{
  StopConditions& stop = config_.stop;
  pnh_.param("duration", stop.duration, 0.0);
  pnh_.param("laps", stop.laps, 0);
  pnh_.param("stop_on_goal", stop.on_goal, true);
  pnh_.param("stop_on_time_limit", stop.on_time_limit, true);
  pnh_.param("stop_on_collision", stop.on_collision, true);
  pnh_.param("wall_distance", config_.wall_distance, config_.wall_distance);
  pnh_.param("band_low", config_.band_low, config_.band_low);
  pnh_.param("band_high", config_.band_high, config_.band_high);
  pnh_.param("lockstep", lockstep_, true);
  pnh_.param("reset", reset_, true);
  pnh_.param("start", reset_start_, std::string());
  pnh_.param("scan_period", scan_period_, 0.1);
  pnh_.param("wait_timeout", wait_timeout_, 60.0);
  pnh_.param("stall_timeout", stall_timeout_, 30.0);
  pnh_.param("exit_when_done", exit_when_done_, true);
  if (!pnh_.getParam("out", out_dir_) || out_dir_.empty())
  {
    ROS_ERROR_STREAM_NAMED(kName, "parameter ~out (output directory) is required");
    return false;
  }
  if (!(scan_period_ > 0.0) || !(wait_timeout_ > 0.0) || !(stall_timeout_ > 0.0))
  {
    ROS_ERROR_STREAM_NAMED(kName, "~scan_period, ~wait_timeout and ~stall_timeout must be positive");
    return false;
  }
  try
  {
    evaluation_ = std::make_unique<Evaluation>(config_);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, "bad evaluation parameters: " << e.what());
    return false;
  }
  // Labels of what is evaluated, recorded as given (the launch file passes them through).
  for (const char* key : {"controller", "q_table", "seed"})
  {
    XmlRpc::XmlRpcValue value;
    if (pnh_.getParam(key, value) && !paramText(value).empty())
    {
      context_.emplace_back(key, paramText(value));
    }
  }
  context_.emplace_back("lockstep", lockstep_ ? "true" : "false");
  context_.emplace_back("namespace", nh_.getNamespace());
  return true;
}

bool EvaluatorRos::init()
{
  if (!readParameters())
  {
    return false;
  }
  std::string world;
  pnh_.param("world", world, std::string());
  if (!world.empty() && !loadWorld(world))
  {
    return false;
  }
  try
  {
    std::filesystem::create_directories(out_dir_);
  }
  catch (const std::filesystem::filesystem_error& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, "cannot create output directory " << out_dir_ << ": " << e.what());
    return false;
  }
  const std::string csv = out_dir_ + "/trajectory.csv";
  trajectory_.open(csv);
  if (!trajectory_)
  {
    ROS_ERROR_STREAM_NAMED(kName, "cannot write " << csv);
    return false;
  }
  trajectory_ << trajectoryCsvHeader() << '\n';

  result_pub_ = pnh_.advertise<std_msgs::String>("result", 1, true);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  scan_sub_ = nh_.subscribe("scan", kQueueSize, &EvaluatorRos::scanCallback, this, hints);
  ground_truth_sub_ = nh_.subscribe("ground_truth", kQueueSize, &EvaluatorRos::groundTruthCallback, this, hints);
  cmd_sub_ = nh_.subscribe("cmd_vel", kQueueSize, &EvaluatorRos::cmdCallback, this, hints);
  collision_sub_ = nh_.subscribe("collision", kQueueSize, &EvaluatorRos::collisionCallback, this, hints);
  ROS_INFO_STREAM_NAMED(kName, "evaluating into " << out_dir_ << " (lockstep " << (lockstep_ ? "on" : "off")
                                                  << ", duration " << config_.stop.duration << " s, laps "
                                                  << config_.stop.laps << ")");
  return true;
}

bool EvaluatorRos::waitForTopics()
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait_timeout_);
  // The controller must be up before the reset: its first command answers the reset's scan.
  while (ros::ok() && (scan_sub_.getNumPublishers() == 0 || ground_truth_sub_.getNumPublishers() == 0 ||
                       cmd_sub_.getNumPublishers() == 0))
  {
    if (ros::WallTime::now() > deadline)
    {
      ROS_ERROR_STREAM_NAMED(kName, "no publisher of " << scan_sub_.getTopic() << ", "
                                                       << ground_truth_sub_.getTopic() << " or " << cmd_sub_.getTopic()
                                                       << " after " << wait_timeout_
                                                       << " s (are the simulator and a controller running?)");
      return false;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  return ros::ok();
}

bool EvaluatorRos::resetRobot()
{
  ros::ServiceClient client = nh_.serviceClient<wallfollow_rl::Reset>("reset");
  if (!client.waitForExistence(ros::Duration(wait_timeout_)))
  {
    ROS_ERROR_STREAM_NAMED(kName, "service " << client.getService() << " not available");
    return false;
  }
  wallfollow_rl::Reset srv;
  srv.request.start = reset_start_;
  if (!client.call(srv) || !srv.response.success)
  {
    ROS_ERROR_STREAM_NAMED(kName, "reset to start '" << reset_start_ << "' failed: " << srv.response.message);
    return false;
  }
  start_stamp_ = srv.response.stamp.toSec();
  if (std::find_if(context_.begin(), context_.end(), [](const auto& kv) { return kv.first == "start"; }) ==
      context_.end())
  {
    context_.emplace_back("start", reset_start_);
  }
  ROS_INFO_STREAM_NAMED(kName, "robot reset to '" << reset_start_ << "', evaluating from t = " << start_stamp_);
  return true;
}

void EvaluatorRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  last_scan_wall_ = ros::WallTime::now();
  const double t = msg->header.stamp.toSec();
  if (!counting(t))
  {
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
    ++counts_.scan_gaps;
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, kName, "scan gap of " << t - last_scan_stamp_ << " s at t = " << t);
  }
  last_scan_stamp_ = t;
  ScanView view;
  view.angle_min = msg->angle_min;
  view.angle_increment = msg->angle_increment;
  view.range_min = msg->range_min;
  view.range_max = msg->range_max;
  view.ranges = msg->ranges.data();
  view.size = msg->ranges.size();
  ScanRecord record;
  record.t = t;
  try
  {
    record.d_right = sectorMin(view, Sector{kRightSectorFromDeg, kRightSectorToDeg});
  }
  catch (const std::invalid_argument& e)
  {
    ROS_WARN_STREAM_THROTTLE_NAMED(5.0, kName, "ignoring a malformed scan: " << e.what());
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
  last_cmd_ = *msg;
  have_cmd_ = true;
  // Unstamped: it belongs to the evaluation once a scan of the evaluation has come in.
  if (started_ && !evaluation_->done() && last_scan_stamp_ >= 0.0)
  {
    cmds_.push_back(*msg);
  }
  assemble(false);
}

void EvaluatorRos::collisionCallback(const wallfollow_rl::Collision::ConstPtr& msg)
{
  const double t = msg->header.stamp.toSec();
  if (!counting(t))
  {
    return;
  }
  ++counts_.collisions;
  collisions_.push_back(CollisionRecord{t, msg->pose.x, msg->pose.y, msg->wall});
  ROS_INFO_STREAM_NAMED(kName, "collision with '" << msg->wall << "' at t = " << t);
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

void EvaluatorRos::feedCollisionsUpTo(double t, bool* any)
{
  while (!collisions_.empty() && collisions_.front().t <= t + kStampTolerance)
  {
    const CollisionRecord& c = collisions_.front();
    evaluation_->addCollision(c.t, c.x, c.y, c.wall);
    *any = true;
    collisions_.pop_front();
  }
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
    if (std::fabs(pose.t - scan.t) > kStampTolerance)
    {
      ++counts_.pose_mismatch;
    }
    EvaluationSample sample;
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
        cmds_.pop_front();
        ++counts_.cmd_vel;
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
      ++counts_.cmd_vel;
      commanded = true;
    }
    if (!commanded)
    {
      // No command of its own: holding the previous w does not count as a switch.
      sample.w = last_sample_w_;
      ++counts_.uncommanded;
    }
    last_sample_w_ = sample.w;
    bool collided = false;
    feedCollisionsUpTo(sample.t, &collided);
    evaluation_->addSample(sample);
    ++counts_.samples;
    writeTrajectoryRow(trajectory_, sample, collided);
    scans_.pop_front();
    while (poses_.size() > 1 && poses_[1].t <= sample.t + kStampTolerance)
    {
      poses_.pop_front();
    }
  }
}

bool EvaluatorRos::loadWorld(const std::string& name)
{
  std::string worlds_dir;
  std::string launch_dir;
  pnh_.param("worlds_dir", worlds_dir, std::string());
  pnh_.param("launch_dir", launch_dir, std::string());
  const std::string path = resolveWorldPath(name, worlds_dir, launch_dir);
  World world;
  try
  {
    world = wallfollow_rl::loadWorld(path);
  }
  catch (const WorldError& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, "bad world file: " << e.what());
    return false;
  }
  context_.insert(context_.begin(), {"world_name", world.name});
  context_.insert(context_.begin(), {"world", path});
  // The world was validated on load: task.goal and every lap entry name a region.
  const auto regionOf = [&world](const std::string& region_name) {
    const Region* r = world.findRegion(region_name);
    const Region copy = *r;
    return EvaluationRegion{region_name, [copy](double x, double y) { return copy.contains(x, y); }};
  };
  if (world.task)
  {
    evaluation_->setTask(EvaluationTask{world.task->behaviour, regionOf(world.task->goal), world.task->time_limit});
    context_.emplace_back("task", world.task->behaviour + ": reach '" + world.task->goal + "' from '" +
                                      world.task->start + "' within " + std::to_string(world.task->time_limit) +
                                      " s");
  }
  if (!world.lap.empty())
  {
    std::vector<EvaluationRegion> lap;
    for (const std::string& cp : world.lap)
    {
      lap.push_back(regionOf(cp));
    }
    evaluation_->setLap(lap);
  }
  if (reset_ && reset_start_.empty())
  {
    reset_start_ = world.task ? world.task->start : world.starts.front().name;
  }
  if (!reset_start_.empty() && world.findStart(reset_start_) == nullptr)
  {
    ROS_ERROR_STREAM_NAMED(kName, "parameter " << pnh_.resolveName("start") << ": world " << path
                                               << " has no start named '" << reset_start_ << "'");
    return false;
  }
  return true;
}

int EvaluatorRos::finish(const std::string& why)
{
  assemble(true);
  const EvaluationMetrics metrics = evaluation_->metrics();
  // Streams arrive independently: count what was stamped within the evaluated span.
  const auto within = [&metrics](const std::vector<double>& stamps) {
    return static_cast<std::size_t>(std::count_if(stamps.begin(), stamps.end(), [&metrics](double t) {
      return t <= metrics.end_time + kStampTolerance;
    }));
  };
  counts_.scans = within(scan_stamps_);
  counts_.ground_truth = within(ground_truth_stamps_);
  trajectory_.flush();
  int code = 0;
  try
  {
    writeEvaluationYaml(out_dir_ + "/evaluation.yaml", context_, config_.stop, metrics, counts_);
  }
  catch (const std::runtime_error& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, e.what());
    code = 1;
  }
  if (counts_.scan_gaps > 0)
  {
    ROS_WARN_STREAM_NAMED(kName, counts_.scan_gaps << " scan gaps: scans were lost or the clock jumped");
  }
  std_msgs::String done;
  done.data = out_dir_ + "/evaluation.yaml";
  result_pub_.publish(done);
  std::cout << formatSummary(context_, metrics, counts_) << "  results               " << out_dir_
            << "/evaluation.yaml\n"
            << std::flush;
  if (!why.empty())
  {
    ROS_WARN_STREAM_NAMED(kName, "evaluation ended early: " << why);
    code = code == 0 ? 2 : code;
  }
  return code;
}

int EvaluatorRos::run()
{
  if (!waitForTopics())
  {
    return 1;
  }
  if (reset_ && !reset_start_.empty() && !resetRobot())
  {
    return 1;
  }
  started_ = true;
  last_scan_wall_ = ros::WallTime::now();
  ros::WallTime last_reset_wall = last_scan_wall_;
  int kicks = 0;
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok() && !evaluation_->done())
  {
    queue->callAvailable(ros::WallDuration(0.05));
    // A controller that connected to the simulator just after the reset missed its scan, and the
    // lockstep simulator waits for ever: place the robot again, which publishes a new scan.
    if (reset_ && !reset_start_.empty() && counts_.samples == 0 && cmds_.empty() && kicks < kMaxKicks &&
        (ros::WallTime::now() - last_reset_wall).toSec() > kKickAfter)
    {
      ++kicks;
      ROS_WARN_STREAM_NAMED(kName, "no command after the reset; resetting again (" << kicks << ")");
      scans_.clear();
      last_scan_stamp_ = -1.0;
      if (!resetRobot())
      {
        return 1;
      }
      last_reset_wall = ros::WallTime::now();
    }
    if ((ros::WallTime::now() - last_scan_wall_).toSec() > stall_timeout_)
    {
      return finish("no scan for " + std::to_string(stall_timeout_) + " s");
    }
  }
  const int code = finish(ros::ok() ? std::string() : std::string("shut down before a stop condition"));
  if (!exit_when_done_)
  {
    // Keeps the latched ~result for a test that connects late.
    ros::waitForShutdown();
  }
  return code;
}

}  // namespace wallfollow_rl

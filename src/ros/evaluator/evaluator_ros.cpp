// The evaluator node's set-up, its run loop and its result.
#include "wallfollow_rl/evaluator_ros.hpp"
#include "wallfollow_rl/world_evaluation.hpp"

#include "evaluator_result.hpp"
#include "evaluator_simulator.hpp"
#include "evaluator_streams.hpp"

#include <ros/callback_queue.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <std_msgs/String.h>
#include <std_srvs/Empty.h>

#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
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

}  // namespace

EvaluatorRos::EvaluatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

EvaluatorRos::~EvaluatorRos() = default;

bool EvaluatorRos::readParameters()
{
  StopConditions& stop = config_.stop;
  private_params_.get("duration", stop.duration, 0.0);
  private_params_.get("laps", stop.laps, 0);
  private_params_.get("stop_on_goal", stop.on_goal, true);
  private_params_.get("stop_on_time_limit", stop.on_time_limit, true);
  private_params_.get("stop_on_collision", stop.on_collision, true);
  private_params_.get("wall_distance", config_.wall_distance);
  private_params_.get("band_low", config_.band_low);
  private_params_.get("band_high", config_.band_high);
  private_params_.get("lockstep", lockstep_, true);
  private_params_.get("reset", reset_, true);
  private_params_.get("start", reset_start_, std::string());
  private_params_.get("scan_period", scan_period_, 0.1);
  private_params_.get("wait_timeout", wait_timeout_, 60.0);
  private_params_.get("stall_timeout", stall_timeout_, 30.0);
  private_params_.get("exit_when_done", exit_when_done_, true);
  private_params_.get("late_collision_grace", late_collision_grace_, 0.5);
  if (!private_params_.getIfSet("out", out_dir_) || out_dir_.empty())
  {
    ROS_ERROR_STREAM_NAMED(kName, "parameter ~out (output directory) is required");
    return false;
  }
  if (!(scan_period_ > 0.0) || !(wait_timeout_ > 0.0) || !(stall_timeout_ > 0.0) || !(late_collision_grace_ >= 0.0))
  {
    ROS_ERROR_STREAM_NAMED(kName,
                           "~scan_period, ~wait_timeout and ~stall_timeout must be positive, "
                           "~late_collision_grace not negative");
    return false;
  }
  try
  {
    pairing_ = std::make_unique<SamplePairing>(lockstep_, config_.reset_speed, [this] { return makeEvaluation(); });
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, "bad evaluation parameters: " << e.what());
    return false;
  }
  // Labels of what is evaluated, recorded as given (the launch file passes them through).
  for (const char* key : { "controller", "q_table", "seed" })
  {
    XmlRpc::XmlRpcValue value;
    if (private_params_.getIfSet(key, value) && !paramText(value).empty())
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
  streams_ = std::make_unique<EvaluatorStreams>(nh_, *pairing_, scan_period_);
  simulator_ = std::make_unique<EvaluatorSimulator>(nh_, wait_timeout_);
  std::string world;
  std::string worlds_dir;
  std::string launch_dir;
  private_params_.get("world", world, std::string());
  private_params_.get("worlds_dir", worlds_dir, std::string());
  private_params_.get("launch_dir", launch_dir, std::string());
  if (!world.empty() && !loadWorld(resolveWorldPath(world, worlds_dir, launch_dir)))
  {
    return false;
  }
  if (!private_params_.refuseUnknown(kName))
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

  // Without a reset the evaluation starts with the first message: keep those that arrive while
  // waiting for the other topics.
  streams_->setStarted(!(reset_ && !reset_start_.empty()));
  result_pub_ = pnh_.advertise<std_msgs::String>("result", 1, true);
  streams_->subscribe();
  ROS_INFO_STREAM_NAMED(kName, "evaluating into " << out_dir_ << " (lockstep " << (lockstep_ ? "on" : "off")
                                                  << ", duration " << config_.stop.duration << " s, laps "
                                                  << config_.stop.laps << ")");
  return true;
}

bool EvaluatorRos::resetRobot()
{
  double stamp = 0.0;
  if (!simulator_->reset(reset_start_, *streams_, &stamp))
  {
    return false;
  }
  streams_->setStartStamp(stamp);
  if (std::find_if(context_.begin(), context_.end(), [](const auto& kv) { return kv.first == "start"; }) ==
      context_.end())
  {
    context_.emplace_back("start", reset_start_);
  }
  ROS_INFO_STREAM_NAMED(kName, "robot reset to '" << reset_start_ << "', evaluating from t = " << stamp);
  return true;
}

std::unique_ptr<Evaluation> EvaluatorRos::makeEvaluation() const
{
  auto evaluation = std::make_unique<Evaluation>(config_);
  if (task_)
  {
    evaluation->setTask(*task_);
  }
  if (!lap_.empty())
  {
    evaluation->setLap(lap_);
  }
  return evaluation;
}

bool EvaluatorRos::loadWorld(const std::string& path)
{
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
  context_.insert(context_.begin(), { "world_name", world.name });
  context_.insert(context_.begin(), { "world", path });
  // The world was validated on load: task.goal and every lap entry name a region.
  task_ = evaluationTaskOf(world);
  if (task_)
  {
    pairing_->evaluation().setTask(*task_);
    context_.emplace_back("task", world.task->behaviour + ": reach '" + world.task->goal + "' from '" +
                                      world.task->start + "' within " +
                                      std::to_string(static_cast<int>(std::lround(world.task->time_limit))) + " s");
  }
  lap_ = lapCheckpointsOf(world);
  if (!lap_.empty())
  {
    pairing_->evaluation().setLap(lap_);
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
  if (reset_)
  {
    simulator_->pauseAtEnd();
  }
  streams_->assemble(true);
  // Collisions travel on their own connection and may trail the scans: wait a moment for those
  // stamped inside the evaluated span before the result is final.
  const ros::WallTime grace_end = ros::WallTime::now() + ros::WallDuration(late_collision_grace_);
  while (ros::ok() && ros::WallTime::now() < grace_end)
  {
    ros::getGlobalCallbackQueue()->callAvailable(grace_end - ros::WallTime::now());
  }
  if (lockstep_)
  {
    streams_->checkCommandAlignment();
  }
  const EvaluationMetrics metrics = pairing_->evaluation().metrics();
  streams_->countMessages(metrics.end_time);
  const MessageCounts& counts = streams_->counts();
  pairing_->writeTrajectory(trajectory_);
  trajectory_.flush();
  int code = publishEvaluationResult(out_dir_, context_, config_.stop, metrics, counts, result_pub_);
  if (!why.empty())
  {
    ROS_WARN_STREAM_NAMED(kName, "evaluation ended early: " << why);
    code = code == 0 ? 2 : code;
  }
  return code;
}

int EvaluatorRos::run()
{
  if (reset_ && !reset_start_.empty())
  {
    // Hold the simulator before a controller can drive it.
    simulator_->holdUntilReset();
  }
  if (!streams_->waitForPublishers(wait_timeout_, master_watch_))
  {
    return 1;
  }
  if (reset_ && !reset_start_.empty() && !resetRobot())
  {
    return 1;
  }
  streams_->setStarted(true);
  streams_->markScanWall();
  ros::WallTime last_reset_wall = streams_->lastScanWall();
  int kicks = 0;
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
  while (ros::ok() && !pairing_->done())
  {
    try
    {
      queue->callAvailable(ros::WallDuration(0.05));
    }
    catch (const std::exception& e)
    {
      ROS_ERROR_STREAM_NAMED(kName, "evaluation failed: " << e.what());
      return finish(std::string("internal error: ") + e.what());
    }
    // A controller that connected to the simulator just after the reset missed its scan, and the
    // lockstep simulator waits for ever: place the robot again, which publishes a new scan.
    if (reset_ && !reset_start_.empty() && pairing_->samples().empty() && pairing_->pendingCommands() == 0 &&
        kicks < kMaxKicks && (ros::WallTime::now() - last_reset_wall).toSec() > kKickAfter)
    {
      ++kicks;
      ROS_WARN_STREAM_NAMED(kName, "no command after the reset; resetting again (" << kicks << ")");
      streams_->setStarted(false);
      if (!resetRobot())
      {
        return 1;
      }
      pairing_->clearPending();
      streams_->restart();
      streams_->setStarted(true);
      last_reset_wall = ros::WallTime::now();
    }
    master_watch_.poll();
    if (!streams_->clockWentBack().empty())
    {
      ROS_ERROR_STREAM_NAMED(kName, streams_->clockWentBack());
      return finish(streams_->clockWentBack());
    }
    if ((ros::WallTime::now() - streams_->lastScanWall()).toSec() > stall_timeout_)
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

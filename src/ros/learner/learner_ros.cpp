// The learner node's facade: it wires the set-up, the output and the mode's controller together
// and hands them the scans and the timer.
#include "wallfollow_rl/learner_ros.hpp"

#include <ros/callback_queue.h>

#include <algorithm>
#include <cmath>

#include "episode_loop.hpp"
#include "learner_output.hpp"
#include "learner_setup.hpp"
#include "run_controller.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";

// The robot's firmware clamps a faster command: the table would not drive as it learned.
bool withinSpeedLimits(const std::string& model, const ActionConfig& action)
{
  const RobotConfig& robot = findTurtleBot3Model(model)->robot;
  double fastest_turn = 0.0;
  for (const double w : action.angular)
  {
    fastest_turn = std::max(fastest_turn, std::abs(w));
  }
  if (std::abs(action.linear_speed) > robot.max_linear || fastest_turn > robot.max_angular)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "the actions (" << action.linear_speed << " m/s, turns up to " << fastest_turn
                                                 << " rad/s) exceed the TurtleBot3 " << model << "'s limits ("
                                                 << robot.max_linear << " m/s, " << robot.max_angular
                                                 << " rad/s): give the preset slower actions, or ~model");
    return false;
  }
  ROS_INFO_STREAM_NAMED(kLog, "TurtleBot3 " << model << ": the actions (" << action.linear_speed
                                            << " m/s, turns up to " << fastest_turn << " rad/s) are within its limits ("
                                            << robot.max_linear << " m/s, " << robot.max_angular << " rad/s)");
  return true;
}
}  // namespace

LearnerRos::LearnerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh)
{
  // The global queue in a node; the nodelet's own queue in a nodelet manager.
  queue_ = dynamic_cast<ros::CallbackQueue*>(nh_.getCallbackQueue());
  if (!queue_)
  {
    queue_ = ros::getGlobalCallbackQueue();
  }
}

LearnerRos::~LearnerRos() = default;

bool LearnerRos::init()
{
  setup_ = std::make_unique<LearnerSetup>(pnh_);
  if (!setup_->init())
  {
    return false;
  }
  const LearnerSettings& settings = setup_->settings();
  if (!withinSpeedLimits(settings.model, setup_->agent().config().action))
  {
    return false;
  }
  const bool run = settings.mode_id == LearnerMode::kRun;
  output_ = std::make_unique<LearnerOutput>(nh_, settings, setup_->agent());
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (!run)
  {
    episodes_ = std::make_unique<EpisodeLoop>(nh_, *setup_, *output_);
    episodes_->subscribe(hints);
  }
  // A played bag does not wait for a busy evaluator: room for a few seconds of scans.
  scan_sub_ = nh_.subscribe("scan", settings.compare_recorded ? 1000 : 10, &LearnerRos::scanCallback, this, hints);
  output_->advertise();
  if (run)
  {
    run_ = std::make_unique<RunController>(*setup_, *output_);
    timer_ = nh_.createWallTimer(ros::WallDuration(0.25), &LearnerRos::timerCallback, this);
    return true;
  }
  episodes_->connect();
  timer_ = nh_.createWallTimer(ros::WallDuration(0.1), &LearnerRos::timerCallback, this);
  return true;
}

bool LearnerRos::done() const
{
  // Run mode drives until it is stopped.
  return episodes_ && episodes_->done();
}

int LearnerRos::spin(const volatile std::sig_atomic_t& stop)
{
  const ros::WallDuration wait(0.05);
  while (pass(stop, wait) != LoopPass::kDone)
  {
  }
  return finish();
}

LoopPass LearnerRos::pass(const volatile std::sig_atomic_t& stop, ros::WallDuration wait)
{
  if (!ros::ok() || stop || done())
  {
    return LoopPass::kDone;
  }
  const bool queued = !queue_->isEmpty();
  queue_->callAvailable(queued ? ros::WallDuration(0) : wait);
  return queued ? LoopPass::kBusy : LoopPass::kIdle;
}

const LearnerSettings& LearnerRos::settings() const
{
  return setup_->settings();
}

int LearnerRos::finish()
{
  if (!done())
  {
    if (run_)
    {
      run_->stop();
    }
    else
    {
      episodes_->stopOnSignal();
    }
  }
  int exit_code = episodes_ ? episodes_->exitCode() : 0;
  // Recording: leave only once the bag holds everything this node published.
  constexpr double kRecordFinishTimeout = 8.0;  // wall s, below roslaunch's 15 s before SIGTERM
  const long steps = run_ ? run_->steps() : episodes_->totalSteps();
  if (!output_->finishRecording(static_cast<std::uint64_t>(steps), kRecordFinishTimeout))
  {
    exit_code = 1;
  }
  return exit_code;
}

void LearnerRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  try
  {
    if (run_)
    {
      run_->handleScan(*msg);
    }
    else
    {
      episodes_->handleScan(*msg);
    }
  }
  catch (const std::exception& e)
  {
    // No input may end the node; whatever the checks of the scan miss stops the robot instead.
    WF_ERROR_WALL_THROTTLE(5.0, kLog,
                           "scan at t=" << msg->header.stamp << " not handled, stopping the robot: " << e.what());
    output_->publishStop();
  }
}

void LearnerRos::timerCallback(const ros::WallTimerEvent& /*event*/)
{
  const ros::WallTime now = ros::WallTime::now();
  master_watch_.poll();
  if (run_)
  {
    run_->onTimer(now, scan_sub_);
  }
  else
  {
    episodes_->onTimer(now, scan_sub_);
  }
}

}  // namespace wallfollow_rl

// The evaluator's hold on the simulator (evaluator_simulator.hpp).
#include "evaluator_simulator.hpp"

#include <ros/callback_queue.h>
#include <std_srvs/Empty.h>

#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/simulator_services.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
// Before a reset: the controller counts as settled after this long without a command (wall s),
// waiting at most kSettleMax.
constexpr double kSettleQuiet = 0.3;
constexpr double kSettleMax = 3.0;
}  // namespace

void EvaluatorSimulator::holdUntilReset()
{
  // The scan noise generator is not reset with the robot, so steps taken before our reset would
  // change the evaluated run.
  ros::ServiceClient pause = nh_.serviceClient<std_srvs::Empty>(simulatorService("pause"));
  std_srvs::Empty empty;
  if (pause.waitForExistence(ros::Duration(wait_timeout_)) && pause.call(empty))
  {
    ROS_DEBUG_STREAM_NAMED(kName, "simulator paused until the reset");
  }
}

bool EvaluatorSimulator::pauseAndSettle(const EvaluatorStreams& streams, ros::ServiceClient* resume)
{
  ros::ServiceClient pause = nh_.serviceClient<std_srvs::Empty>(simulatorService("pause"));
  *resume = nh_.serviceClient<std_srvs::Empty>(simulatorService("resume"));
  std_srvs::Empty empty;
  if (!pause.exists() || !resume->exists() || !pause.call(empty))
  {
    ROS_WARN_STREAM_NAMED(kName, "no pause/resume services: resetting a running simulator");
    *resume = ros::ServiceClient();
    return false;
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(kSettleMax);
  std::size_t seen = streams.commandsReceived();
  ros::WallTime quiet_since = ros::WallTime::now();
  while (ros::ok() && ros::WallTime::now() < deadline && (ros::WallTime::now() - quiet_since).toSec() < kSettleQuiet)
  {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    if (streams.commandsReceived() != seen)
    {
      seen = streams.commandsReceived();
      quiet_since = ros::WallTime::now();
    }
  }
  return true;
}

bool EvaluatorSimulator::reset(const std::string& start, EvaluatorStreams& streams, double* stamp)
{
  ros::ServiceClient client = nh_.serviceClient<wallfollow_rl::Reset>(simulatorService("reset"));
  if (!client.waitForExistence(ros::Duration(wait_timeout_)))
  {
    ROS_ERROR_STREAM_NAMED(kName, "service " << client.getService() << " not available");
    return false;
  }
  ros::ServiceClient resume;
  const bool paused = pauseAndSettle(streams, &resume);
  streams.setSettled(paused);
  wallfollow_rl::Reset srv;
  srv.request.start = start;
  const bool reset_ok = client.call(srv) && srv.response.success;
  std_srvs::Empty empty;
  if (paused && !resume.call(empty))
  {
    ROS_ERROR_STREAM_NAMED(kName, "service " << resume.getService() << " failed");
    return false;
  }
  if (!reset_ok)
  {
    ROS_ERROR_STREAM_NAMED(kName, "reset to start '" << start << "' failed: " << srv.response.message);
    return false;
  }
  *stamp = srv.response.stamp.toSec();
  return true;
}

void EvaluatorSimulator::pauseAtEnd()
{
  // The evaluated run is over: hold the simulator, which would otherwise step on under the
  // controller until the launch has shut both down (about 100 s of simulated time in lockstep).
  std_srvs::Empty empty;
  ros::ServiceClient pause = nh_.serviceClient<std_srvs::Empty>(simulatorService("pause"));
  if (!pause.exists() || !pause.call(empty))
  {
    ROS_WARN_STREAM_NAMED(kName, "could not pause the simulator at the end of the run");
  }
}

}  // namespace wallfollow_rl

// The evaluator's hold on the simulator: pause, resume and reset (docs/design.md, "Lockstep
// protocol", rule 5), so that the evaluated run starts from a known state.
#pragma once

#include <ros/ros.h>

#include <string>

#include "evaluator_streams.hpp"

namespace wallfollow_rl
{

class EvaluatorSimulator
{
public:
  // `wait_timeout`: wall s for the services to appear.
  EvaluatorSimulator(ros::NodeHandle nh, double wait_timeout) : nh_(nh), wait_timeout_(wait_timeout) {}

  // Holds the simulator before a controller can drive it (waits for the service).
  void holdUntilReset();
  // Places the robot at `start` with the simulator paused and the controller quiet; the reset's
  // stamp in `stamp`. False after one error.
  bool reset(const std::string& start, EvaluatorStreams& streams, double* stamp);
  // Holds the simulator at the end of the evaluated run.
  void pauseAtEnd();

private:
  // Pauses the simulator and waits until the controller has answered its last scan, so that no
  // command is in flight when the reset comes (it would be applied to the reset's scan).
  bool pauseAndSettle(const EvaluatorStreams& streams, ros::ServiceClient* resume);

  ros::NodeHandle nh_;
  double wait_timeout_;
};

}  // namespace wallfollow_rl

// Evaluates whatever drives the robot on cmd_vel and exits when done (see evaluator_ros.hpp).
#include <ros/ros.h>

#include "wallfollow_rl/evaluator_ros.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "evaluator");
  wallfollow_rl::EvaluatorRos evaluator(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!evaluator.init())
  {
    return 1;
  }
  return evaluator.run();
}

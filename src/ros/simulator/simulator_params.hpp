// The simulator node's parameters, read once and checked.
#pragma once

#include <ros/ros.h>

#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/simulator_ros.hpp"

namespace wallfollow_rl
{

// Reads the private parameters into `out`. False after one ROS_FATAL naming the parameter.
bool readSimulatorParams(PrivateParams& params, const ros::NodeHandle& pnh, SimulatorParams* out);

}  // namespace wallfollow_rl

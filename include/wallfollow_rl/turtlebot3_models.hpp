// The TurtleBot3 models the simulator can be and the learner can drive: body, scanner mount and
// speed limits from ROBOTIS's published specifications (docs/real_robot.md cites them).
#pragma once

#include <string>
#include <vector>

#include "wallfollow_rl/sim_world.hpp"

namespace wallfollow_rl
{

struct TurtleBot3Model
{
  std::string name;     // the value of model:= and of TURTLEBOT3_MODEL
  RobotConfig robot;    // footprint, mass, wheels, speed limits, scanner offset in the plane
  double scan_height;   // m: base_scan above base_footprint
};

// "waffle_pi" is the default and today's RobotConfig, bit for bit.
const std::string kDefaultTurtleBot3Model = "waffle_pi";

// The model of that name, or nullptr.
const TurtleBot3Model* findTurtleBot3Model(const std::string& name);
// "burger, waffle_pi", for an error message.
std::string turtleBot3ModelNames();

}  // namespace wallfollow_rl

#include <ros/ros.h>

#include "wallfollow_rl/simulator_ros.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  wallfollow_rl::SimulatorRos simulator(nh, pnh);
  if (!simulator.init())
  {
    return 1;
  }
  simulator.run();
  return 0;
}

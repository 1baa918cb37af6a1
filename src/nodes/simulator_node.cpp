#include <ros/ros.h>

#include "wallfollow_rl/simulator_ros.hpp"
#include "wallfollow_rl/stop_signal.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "simulator", ros::init_options::NoSigintHandler);
  const volatile std::sig_atomic_t& stop = wallfollow_rl::installStopSignals();
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  wallfollow_rl::SimulatorRos simulator(nh, pnh);
  if (!simulator.init())
  {
    return 1;
  }
  const int code = simulator.run(stop);
  ros::shutdown();
  return code;
}

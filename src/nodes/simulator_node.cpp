#include <ros/ros.h>

#include <csignal>

#include "wallfollow_rl/simulator_ros.hpp"

namespace
{
// Set by SIGINT/SIGTERM: a recorded simulator still waits for the bag to hold its last messages.
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int /*sig*/)
{
  g_stop = 1;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "simulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  wallfollow_rl::SimulatorRos simulator(nh, pnh);
  if (!simulator.init())
  {
    return 1;
  }
  const int code = simulator.run(g_stop);
  ros::shutdown();
  return code;
}

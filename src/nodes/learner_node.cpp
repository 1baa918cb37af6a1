// The learner node: train, run or evaluate a Q-table policy (docs/nodes.md).
#include <csignal>

#include "wallfollow_rl/learner_ros.hpp"

namespace
{
// Set by SIGINT/SIGTERM; the node then saves its table before leaving (roscpp's own handler would
// shut the node down before it could still publish a stop command).
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int /*sig*/)
{
  g_stop = 1;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "learner", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  wallfollow_rl::LearnerRos learner{ ros::NodeHandle(), ros::NodeHandle("~") };
  if (!learner.init())
  {
    return 1;
  }
  const int code = learner.spin(g_stop);
  ros::shutdown();
  return code;
}

// The learner node: train, run or evaluate a Q-table policy (docs/nodes.md).
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/stop_signal.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "learner", ros::init_options::NoSigintHandler);
  const volatile std::sig_atomic_t& stop = wallfollow_rl::installStopSignals();
  wallfollow_rl::LearnerRos learner{ ros::NodeHandle(), ros::NodeHandle("~") };
  if (!learner.init())
  {
    return 1;
  }
  const int code = learner.spin(stop);
  ros::shutdown();
  return code;
}

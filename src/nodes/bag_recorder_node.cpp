// bag_recorder: lossless recording with a completeness check (docs/rosbag.md).
#include <csignal>

#include "wallfollow_rl/bag_recorder.hpp"

namespace
{
// The recorder keeps running after SIGINT until the producers' last messages are in the bag.
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int /*sig*/)
{
  g_stop = 1;
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "bag_recorder", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  wallfollow_rl::BagRecorder recorder{ ros::NodeHandle(), ros::NodeHandle("~") };
  if (!recorder.init())
  {
    return 1;
  }
  const int code = recorder.run(g_stop);
  ros::shutdown();
  return code;
}

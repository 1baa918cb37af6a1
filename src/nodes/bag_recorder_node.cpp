// bag_recorder: lossless recording with a completeness check (docs/rosbag.md).
#include "wallfollow_rl/bag_recorder.hpp"
#include "wallfollow_rl/stop_signal.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "bag_recorder", ros::init_options::NoSigintHandler);
  const volatile std::sig_atomic_t& stop = wallfollow_rl::installStopSignals();
  wallfollow_rl::BagRecorder recorder{ ros::NodeHandle(), ros::NodeHandle("~") };
  if (!recorder.init())
  {
    return 1;
  }
  const int code = recorder.run(stop);
  ros::shutdown();
  return code;
}

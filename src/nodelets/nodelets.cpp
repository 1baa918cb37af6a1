// The simulator, the learner and the PD follower as nodelets (nodelet_plugins.xml): the nodes'
// classes and loops unchanged, run by LoopNodelet on a thread each. In one manager, scan, cmd_vel
// and collision go between them as shared pointers, without serialization.
#include <pluginlib/class_list_macros.hpp>

#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/loop_nodelet.hpp"
#include "wallfollow_rl/pd_follower_ros.hpp"
#include "wallfollow_rl/simulator_ros.hpp"

namespace wallfollow_rl
{

class SimulatorNodelet : public LoopNodelet
{
  int runLoop(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue& /*queue*/,
              const volatile std::sig_atomic_t& stop) override
  {
    // SimulatorRos polls a queue of its own.
    SimulatorRos simulator(nh, pnh);
    return simulator.init() ? simulator.run(stop) : 1;
  }
};

class LearnerNodelet : public LoopNodelet
{
  int runLoop(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue& /*queue*/,
              const volatile std::sig_atomic_t& stop) override
  {
    // LearnerRos::spin polls the queue of `nh`.
    LearnerRos learner(nh, pnh);
    return learner.init() ? learner.spin(stop) : 1;
  }
};

class PdFollowerNodelet : public LoopNodelet
{
  int runLoop(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue& queue,
              const volatile std::sig_atomic_t& stop) override
  {
    PdFollowerRos follower(nh, pnh);
    if (!follower.init())
    {
      return 1;
    }
    while (ros::ok() && !stop)
    {
      queue.callAvailable(ros::WallDuration(0.05));
    }
    return 0;
  }
};

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::SimulatorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(wallfollow_rl::LearnerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(wallfollow_rl::PdFollowerNodelet, nodelet::Nodelet)

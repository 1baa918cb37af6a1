// The simulator, the learner and the PD follower as nodelets (nodelet_plugins.xml): the nodes'
// classes and loops unchanged, run by LoopNodelet on a thread each. In one manager, scan, cmd_vel
// and collision go between them as shared pointers, without serialization. With ~loop_group the
// lockstep simulator's and the learner's loops run on the group's thread instead (loop_group.hpp),
// after init() on their own.
#include <pluginlib/class_list_macros.hpp>

#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/loop_group.hpp"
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
    if (!simulator.init())
    {
      return 1;
    }
    const SimulatorParams& p = simulator.params();
    if (p.loop_group.empty() || !p.lockstep)
    {
      if (!p.loop_group.empty())
      {
        NODELET_WARN_STREAM("~loop_group '" << p.loop_group << "' is for lockstep only: real time on a thread of its own");
      }
      return simulator.run(stop);
    }
    if (!simulator.begin(stop))
    {
      return 0;
    }
    NODELET_INFO_STREAM("simulator: lockstep loop on the thread of loop group '" << p.loop_group << "'");
    runInLoopGroup(p.loop_group, [&simulator](ros::WallDuration wait) { return simulator.lockstepPass(wait); });
    return simulator.finish();
  }
};

class LearnerNodelet : public LoopNodelet
{
  int runLoop(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue& /*queue*/,
              const volatile std::sig_atomic_t& stop) override
  {
    // LearnerRos::spin polls the queue of `nh`.
    LearnerRos learner(nh, pnh);
    if (!learner.init())
    {
      return 1;
    }
    const std::string group = learner.settings().loop_group;
    if (group.empty())
    {
      return learner.spin(stop);
    }
    NODELET_INFO_STREAM("learner: loop on the thread of loop group '" << group << "'");
    runInLoopGroup(group, [&learner, &stop](ros::WallDuration wait) { return learner.pass(stop, wait); });
    return learner.finish();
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

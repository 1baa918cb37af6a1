// A node's own loop as a nodelet (docs/nodes.md, "Nodelets"): onInit returns at once and the
// node's init() and loop run on a thread of this nodelet, with its node handles on a callback
// queue of its own, so the loop keeps the one-thread order it has as a process. The loop ends when
// its work is done, at ROS shutdown or when the nodelet is unloaded.
//
// Exit status: a nodelet has no process exit code, so the loop's code is set as the private
// parameter ~exit_status when it ends (deleted when the nodelet starts, so a stale one never
// counts). A loop that ended by itself asks its `nodelet load` process to shut down (or, without
// one, the manager to unload it); the loader unloads the nodelet and exits, which ends the launch
// as a required node's end does, and scripts/launch_checked.py reads ~exit_status for the verdict.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <csignal>
#include <thread>

namespace wallfollow_rl
{

class LoopNodelet : public nodelet::Nodelet
{
public:
  ~LoopNodelet() override;

protected:
  // Runs on the nodelet's thread: builds the node on `nh` and `pnh` (both on `queue`), runs it
  // until it is done or `stop` is set, and returns what the node's process would exit with.
  virtual int runLoop(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, ros::CallbackQueue& queue,
                      const volatile std::sig_atomic_t& stop) = 0;

private:
  void onInit() final;
  void threadMain();
  void unloadSelf() const;

  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  volatile std::sig_atomic_t stop_ = 0;
  std::thread thread_;
  ros::WallTime started_;  // onInit
};

}  // namespace wallfollow_rl

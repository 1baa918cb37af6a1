#include "wallfollow_rl/loop_nodelet.hpp"

#include <nodelet/NodeletUnload.h>

#include <exception>
#include <string>

namespace wallfollow_rl
{

LoopNodelet::~LoopNodelet()
{
  stop_ = 1;
  if (thread_.joinable())
  {
    thread_.join();
  }
}

void LoopNodelet::onInit()
{
  // Copies keep the nodelet's namespace and remappings; the queue is this nodelet's alone (the
  // manager's worker threads never run its callbacks).
  nh_ = getNodeHandle();
  pnh_ = getPrivateNodeHandle();
  nh_.setCallbackQueue(&queue_);
  pnh_.setCallbackQueue(&queue_);
  pnh_.deleteParam("exit_status");
  thread_ = std::thread(&LoopNodelet::threadMain, this);
}

void LoopNodelet::threadMain()
{
  int code = 1;
  try
  {
    code = runLoop(nh_, pnh_, queue_, stop_);
  }
  catch (const std::exception& e)
  {
    // An exception must not take the manager (and every other nodelet in it) down.
    NODELET_FATAL_STREAM("ended by an exception: " << e.what());
  }
  if (!ros::ok())
  {
    return;  // the manager shuts down: nobody is left to read the status
  }
  pnh_.setParam("exit_status", code);
  if (code != 0)
  {
    NODELET_ERROR_STREAM("ended with exit status " << code << " (" << pnh_.resolveName("exit_status") << ")");
  }
  if (!stop_)
  {
    unloadSelf();
  }
}

void LoopNodelet::unloadSelf() const
{
  // The manager's unload destroys this nodelet, and its destructor joins this thread: the call
  // runs on a thread of its own that touches nothing of this object.
  const std::string service = ros::this_node::getName() + "/unload_nodelet";
  const std::string name = getName();
  std::thread([service, name] {
    nodelet::NodeletUnload srv;
    srv.request.name = name;
    if (!ros::service::call(service, srv) || !srv.response.success)
    {
      ROS_WARN_STREAM_NAMED(name, "could not unload itself through " << service);
    }
  }).detach();
}

}  // namespace wallfollow_rl

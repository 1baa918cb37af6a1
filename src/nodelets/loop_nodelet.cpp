#include "wallfollow_rl/loop_nodelet.hpp"

#include <nodelet/NodeletUnload.h>
#include <ros/master.h>
#include <ros/network.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <cstdint>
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
  started_ = ros::WallTime::now();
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
  // A loop that ended at once (a failed set-up) would ask its `nodelet load` process to shut down
  // while that process is still setting up, and roscpp's default handler then left it waiting for
  // ever: the request waits until the loader has been up for a few seconds.
  const ros::WallTime ready = started_ + ros::WallDuration(3.0);
  while (!stop_ && ros::ok() && ros::WallTime::now() < ready)
  {
    ros::WallDuration(0.05).sleep();
  }
  if (!stop_)
  {
    unloadSelf();
  }
}

void LoopNodelet::unloadSelf() const
{
  // The unload destroys this nodelet, and its destructor joins this thread: the requests run on a
  // thread of their own that touches nothing of this object.
  const std::string manager = ros::this_node::getName();
  const std::string name = getName();
  std::thread([manager, name] {
    // A nodelet loaded by `nodelet load` has the loader's node name. Its XML-RPC `shutdown` (what
    // roslaunch stops nodes with) makes it unload the nodelet and exit at once; an unload by the
    // manager alone made a loader whose bond had not formed yet (a run shorter than a second)
    // wait 10 s for it before exiting.
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = manager;
    args[1] = name;
    std::string host;
    std::uint32_t port = 0;
    if (ros::master::execute("lookupNode", args, result, payload, false) &&
        ros::network::splitURI(static_cast<std::string>(payload), host, port))
    {
      XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
      XmlRpc::XmlRpcValue request, response;
      request[0] = manager;
      request[1] = name + " is done";
      if (client.execute("shutdown", request, response))
      {
        return;
      }
    }
    // No loader (loaded through the manager's service directly): unload it there.
    nodelet::NodeletUnload srv;
    srv.request.name = name;
    if (!ros::service::call(manager + "/unload_nodelet", srv) || !srv.response.success)
    {
      ROS_WARN_STREAM_NAMED(name, "could not unload itself through " << manager << "/unload_nodelet");
    }
  }).detach();
}

}  // namespace wallfollow_rl

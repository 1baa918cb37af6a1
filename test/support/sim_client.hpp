// Test helper: one simulator's topics and services, seen from a test node, with waits that spin
// the callback queue until a condition holds or a wall-clock timeout passes (never a fixed sleep).
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>

#include <functional>
#include <string>
#include <vector>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/simulator_services.hpp"

namespace wallfollow_rl
{

constexpr double kWait = 10.0;  // s of wall time: generous, a loaded CI machine is slow

inline bool waitUntil(const std::function<bool()>& done, double timeout = kWait)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (!done())
  {
    if (!ros::ok() || ros::WallTime::now() > deadline)
      return false;
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  return true;
}

class SimClient
{
public:
  explicit SimClient(const std::string& ns) : nh_(ns)
  {
    const auto hints = ros::TransportHints().tcpNoDelay();
    scan_sub_ = nh_.subscribe<sensor_msgs::LaserScan>(
        "scan", 100, [this](const sensor_msgs::LaserScan::ConstPtr& m) { scans_.push_back(m); }, ros::VoidConstPtr(),
        hints);
    truth_sub_ = nh_.subscribe<nav_msgs::Odometry>(
        "ground_truth", 100, [this](const nav_msgs::Odometry::ConstPtr& m) { truths_.push_back(m); },
        ros::VoidConstPtr(), hints);
    odom_sub_ = nh_.subscribe<nav_msgs::Odometry>(
        "odom", 100, [this](const nav_msgs::Odometry::ConstPtr& m) { odom_ = m; }, ros::VoidConstPtr(), hints);
    collision_sub_ = nh_.subscribe<wallfollow_rl::Collision>(
        "collision", 100, [this](const wallfollow_rl::Collision::ConstPtr& m) { collisions_.push_back(m); },
        ros::VoidConstPtr(), hints);
    clock_sub_ = nh_.subscribe<rosgraph_msgs::Clock>(
        "clock", 100, [this](const rosgraph_msgs::Clock::ConstPtr& m) { clock_ = m; }, ros::VoidConstPtr(), hints);
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    reset_ = nh_.serviceClient<wallfollow_rl::Reset>(simulatorService("reset"));
    pause_ = nh_.serviceClient<std_srvs::Empty>(simulatorService("pause"));
    resume_ = nh_.serviceClient<std_srvs::Empty>(simulatorService("resume"));
  }

  // Ready = services up, cmd_vel connected, a first (latched) scan received.
  bool ready()
  {
    return reset_.waitForExistence(ros::Duration(kWait)) &&
           waitUntil([this] { return cmd_pub_.getNumSubscribers() > 0 && !scans_.empty(); });
  }

  sensor_msgs::LaserScan::ConstPtr lastScan() const
  {
    return scans_.empty() ? nullptr : scans_.back();
  }

  sensor_msgs::LaserScan::ConstPtr scanAt(const ros::Time& stamp, double timeout = kWait)
  {
    sensor_msgs::LaserScan::ConstPtr found;
    waitUntil(
        [&] {
          for (auto it = scans_.rbegin(); it != scans_.rend(); ++it)
            if ((*it)->header.stamp == stamp)
              return static_cast<bool>(found = *it);
          return false;
        },
        timeout);
    return found;
  }

  nav_msgs::Odometry::ConstPtr truthAt(const ros::Time& stamp)
  {
    nav_msgs::Odometry::ConstPtr found;
    waitUntil([&] {
      for (auto it = truths_.rbegin(); it != truths_.rend(); ++it)
        if ((*it)->header.stamp == stamp)
          return static_cast<bool>(found = *it);
      return false;
    });
    return found;
  }

  // Lockstep: answer the latest scan with one command and return the next scan.
  sensor_msgs::LaserScan::ConstPtr step(double v, double w, double timeout = kWait)
  {
    const ros::Time last = lastScan()->header.stamp;
    geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    cmd.angular.z = w;
    cmd_pub_.publish(cmd);
    sensor_msgs::LaserScan::ConstPtr next;
    waitUntil(
        [&] {
          if (scans_.back()->header.stamp > last)
            next = scans_.back();
          return static_cast<bool>(next);
        },
        timeout);
    return next;
  }

  void publish(double v, double w)
  {
    geometry_msgs::Twist cmd;
    cmd.linear.x = v;
    cmd.angular.z = w;
    cmd_pub_.publish(cmd);
  }

  wallfollow_rl::Reset::Response reset(const std::string& start, bool random, double x = 0, double y = 0,
                                       double yaw = 0)
  {
    wallfollow_rl::Reset srv;
    srv.request.start = start;
    srv.request.random = random;
    srv.request.x = x;
    srv.request.y = y;
    srv.request.yaw = yaw;
    if (!reset_.call(srv))
      srv.response.message = "call failed";
    return srv.response;
  }

  bool pause()
  {
    std_srvs::Empty e;
    return pause_.call(e);
  }
  bool resume()
  {
    std_srvs::Empty e;
    return resume_.call(e);
  }

  std::vector<sensor_msgs::LaserScan::ConstPtr> scans_;
  std::vector<nav_msgs::Odometry::ConstPtr> truths_;
  std::vector<wallfollow_rl::Collision::ConstPtr> collisions_;
  nav_msgs::Odometry::ConstPtr odom_;
  rosgraph_msgs::Clock::ConstPtr clock_;

private:
  ros::NodeHandle nh_;
  ros::Subscriber scan_sub_, truth_sub_, odom_sub_, collision_sub_, clock_sub_;
  ros::Publisher cmd_pub_;
  ros::ServiceClient reset_, pause_, resume_;
};

}  // namespace wallfollow_rl

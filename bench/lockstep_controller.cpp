// Minimal lockstep controller for the steps-per-second benchmark: answers every scan with one
// cmd_vel (a proportional right-wall follower, so the robot really moves and sometimes collides),
// resets to a random start after a collision as the lockstep protocol says, and after ~steps
// scans prints the wall-clock rate.
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <cmath>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/simulator_services.hpp"

namespace
{
class BenchController
{
public:
  BenchController(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh)
  {
    pnh.param("steps", steps_, steps_);
    pnh.param("warmup", warmup_, warmup_);
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    // Persistent, so made only once the service exists: a persistent client made before stays
    // without a connection, and its first call fails (seen in bench/lockstep_table.py's rounds).
    ros::service::waitForService(nh.resolveName(wallfollow_rl::simulatorService("reset")));
    reset_ = nh.serviceClient<wallfollow_rl::Reset>(wallfollow_rl::simulatorService("reset"), true);
    // A cmd_vel published before the simulator has connected would be lost, and lockstep would stall.
    while (ros::ok() && cmd_pub_.getNumSubscribers() == 0)
    {
      ros::WallDuration(0.01).sleep();
    }
    collision_sub_ =
        nh.subscribe("collision", 10, &BenchController::onCollision, this, ros::TransportHints().tcpNoDelay());
    scan_sub_ = nh.subscribe("scan", 1, &BenchController::onScan, this, ros::TransportHints().tcpNoDelay());
  }

private:
  static double minRange(const sensor_msgs::LaserScan& s, int from_deg, int to_deg)
  {
    double best = s.range_max;
    for (int d = from_deg; d <= to_deg; ++d)
    {
      const float r = s.ranges[static_cast<std::size_t>((d + 360) % 360)];
      if (r > s.range_min && std::isfinite(r))
        best = std::min(best, static_cast<double>(r));
    }
    return best;
  }

  void onCollision(const wallfollow_rl::Collision::ConstPtr& msg)
  {
    ROS_DEBUG("collision at %.9f with wall %s", msg->header.stamp.toSec(), msg->wall.c_str());
    collision_stamp_ = msg->header.stamp;
    collided_ = true;
    ++collisions_;
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan)
  {
    // Scans before a reset's fresh scan are stale; a repeated stamp is a copy already answered.
    if (scan->header.stamp < ignore_before_ || scan->header.stamp == last_answered_)
      return;
    last_answered_ = scan->header.stamp;
    ++received_;
    if (received_ == warmup_)
      start_ = ros::WallTime::now();
    if (received_ >= warmup_ + steps_)
    {
      const double secs = (ros::WallTime::now() - start_).toSec();
      ROS_INFO(
          "lockstep: %d steps in %.3f s wall = %.0f steps/s (%.0fx real time at 0.1 s per step); "
          "%d collisions, %d resets",
          steps_, secs, steps_ / secs, steps_ * 0.1 / secs, collisions_, resets_);
      std::printf("lockstep_steps_per_second %.0f\n", steps_ / secs);
      std::fflush(stdout);
      ros::shutdown();
      return;
    }
    if (collided_ && scan->header.stamp >= collision_stamp_)
    {
      collided_ = false;
      wallfollow_rl::Reset srv;
      srv.request.random = true;
      if (!reset_.isValid())
      {
        reset_ = nh_.serviceClient<wallfollow_rl::Reset>(wallfollow_rl::simulatorService("reset"), true);  // the connection broke
      }
      if (reset_.call(srv) && srv.response.success)
      {
        ignore_before_ = srv.response.stamp;
        ROS_DEBUG("reset at scan %.9f, fresh scan %.9f", scan->header.stamp.toSec(), ignore_before_.toSec());
        ++resets_;
        return;
      }
      // Without a reset there is no fresh scan to answer: lockstep would stall, so stop loudly.
      ROS_ERROR("reset failed at scan %.9f (%s); stopping", scan->header.stamp.toSec(), srv.response.message.c_str());
      ros::shutdown();
      return;
    }
    const double right = minRange(*scan, 245, 335);
    const double front = minRange(*scan, -30, 30);
    geometry_msgs::Twist cmd;
    cmd.linear.x = 0.2;
    cmd.angular.z = front < 0.5 ? 1.57 : std::max(-1.57, std::min(1.57, 3.0 * (0.5 - right)));
    cmd_pub_.publish(cmd);
  }

  int steps_ = 20000;
  int warmup_ = 200;
  int received_ = 0;
  int collisions_ = 0;
  int resets_ = 0;
  bool collided_ = false;
  ros::Time collision_stamp_;
  ros::Time ignore_before_;
  ros::Time last_answered_{ 0, 1 };
  ros::WallTime start_;
  ros::NodeHandle nh_;
  ros::Publisher cmd_pub_;
  ros::ServiceClient reset_;
  ros::Subscriber scan_sub_;
  ros::Subscriber collision_sub_;
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "lockstep_controller");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  BenchController controller(nh, pnh);
  ros::spin();
  return 0;
}

#include "wallfollow_rl/pd_follower_ros.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/wall_log.hpp"

#include <geometry_msgs/Twist.h>

#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "pd_follower";
// In lockstep every scan must be answered, so none may be dropped from the queue.
constexpr uint32_t kScanQueue = 100;
}  // namespace

PdFollowerRos::PdFollowerRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool PdFollowerRos::init()
{
  PdWallFollowerConfig c;
  private_params_.get("linear_speed", c.linear_speed);
  private_params_.get("wall_distance", c.wall_distance);
  private_params_.get("kp", c.kp);
  private_params_.get("kd", c.kd);
  private_params_.get("max_angular", c.max_angular);
  private_params_.get("front_turn_distance", c.front_turn_distance);
  private_params_.get("lost_distance", c.lost_distance);
  private_params_.get("search_radius", c.search_radius);
  private_params_.get("fit_radius", c.fit_radius);
  private_params_.get("corridor_left", c.corridor_left);
  private_params_.get("corridor_wall_distance", c.corridor_wall_distance);
  private_params_.get("min_scan_returns", min_scan_returns_);
  if (min_scan_returns_ < 1)
  {
    ROS_ERROR_STREAM_NAMED(kName, "bad parameters: min_scan_returns must be >= 1, got " << min_scan_returns_);
    return false;
  }
  try
  {
    follower_ = std::make_unique<PdWallFollower>(c);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, "bad parameters: " << e.what());
    return false;
  }
  ROS_INFO_STREAM_NAMED(kName, "PD wall follower: v " << c.linear_speed << " m/s, d_w " << c.wall_distance << " m, kp "
                                                      << c.kp << ", kd " << c.kd << ", front turn "
                                                      << c.front_turn_distance << " m, lost " << c.lost_distance
                                                      << " m, corridor target " << c.corridor_wall_distance << " m");
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  scan_sub_ = nh_.subscribe("scan", kScanQueue, &PdFollowerRos::scanCallback, this, ros::TransportHints().tcpNoDelay());
  master_timer_ =
      nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { master_watch_.poll(); });
  if (!private_params_.refuseUnknown(kName))
  {
    return false;
  }
  return true;
}

void PdFollowerRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  if (!resent_.isNew(msg->header.stamp))
  {
    return;
  }
  const ScanView view = scanViewOf(*msg);
  geometry_msgs::Twist cmd;
  const std::string problem = scanProblem(view, paperStateSpace().sectors(), min_scan_returns_);
  if (!problem.empty())
  {
    // Still answer the scan (lockstep waits for it), but stand still on data we cannot read.
    WF_WARN_WALL_THROTTLE(5.0, kName,
                          "unusable scan at t=" << msg->header.stamp << " (" << problem << "): stopping the robot");
    cmd_pub_.publish(cmd);
    return;
  }
  try
  {
    const PdCommand pd = follower_->compute(view);
    cmd.linear.x = pd.v;
    cmd.angular.z = pd.w;
    ROS_DEBUG_STREAM_NAMED(kName, "t " << msg->header.stamp << " " << toString(pd.mode) << " d " << pd.distance
                                       << " bearing " << pd.bearing << " w " << pd.w);
  }
  catch (const std::invalid_argument& e)
  {
    // Still answer the scan (lockstep waits for it), but stand still on data we cannot read.
    WF_WARN_WALL_THROTTLE(5.0, kName, "malformed scan, stopping: " << e.what());
  }
  cmd_pub_.publish(cmd);
}

}  // namespace wallfollow_rl

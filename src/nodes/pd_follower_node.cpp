// The classical baseline: PD right-wall following on scan -> cmd_vel (see pd_wall_follower.hpp).
#include <ros/ros.h>

#include "wallfollow_rl/pd_follower_ros.hpp"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "pd_follower");
  wallfollow_rl::PdFollowerRos follower(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!follower.init())
  {
    return 1;
  }
  ros::spin();
  return 0;
}

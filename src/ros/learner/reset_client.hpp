// The simulator's reset service as the training or evaluating learner calls it (docs/design.md,
// "Lockstep protocol", rule 5): one persistent connection for every episode's reset, made again
// when the simulator went away.
#pragma once

#include <ros/ros.h>

#include "wallfollow_rl/start_selector.hpp"

namespace wallfollow_rl
{

class ResetClient
{
public:
  explicit ResetClient(ros::NodeHandle nh) : nh_(nh) {}

  void connect();
  bool exists()
  {
    return client_.exists();
  }
  // Places the robot at the start `starts` gives for `episode` (a random one without `starts`);
  // the stamp of the reset's scan in `stamp`. False after a throttled error.
  bool reset(StartSelector* starts, int episode, ros::Time* stamp);

private:
  ros::NodeHandle nh_;
  ros::ServiceClient client_;
};

}  // namespace wallfollow_rl

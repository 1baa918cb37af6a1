// Recorded steps from rosbags, for offline learning (learn_from_bag). Uses the rosbag API, so it
// lives outside the ROS-free core (library wallfollow_rl_bag).
#pragma once

#include <string>
#include <vector>

#include "wallfollow_rl/offline_learner.hpp"
#include "wallfollow_rl/reward.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

struct BagStepsOptions
{
  std::string ns;                // topic namespace ("" or e.g. "/robot1")
  std::string source = "auto";   // auto | transition | scan
  StateConfig state;             // scan source: discretiser
  RewardConfig reward;           // scan source: reward
  bool end_on_collision = true;  // scan source: a contact ends the chain (terminal)
};

struct BagSteps
{
  std::vector<RecordedStep> steps;
  int episodes = 0;
  std::string source;  // "transition" or "scan"
};

// Reads the bags in order. `transition`: the messages as published. `scan`: step k goes from
// scan k to scan k+1 with the action nearest to the cmd_vel recorded at or after scan k's stamp
// (and before scan k+1's); a scan without a command
// before the next scan (a reset), or a gap of more than 1.5 periods, ends the chain; a collision
// stamped in (t_k, t_k+1] makes the step terminal. Throws std::runtime_error naming the bag.
BagSteps readBagSteps(const std::vector<std::string>& bags, const BagStepsOptions& options);

}  // namespace wallfollow_rl

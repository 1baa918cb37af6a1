// A table driven greedily, scan by scan, as the learner's run mode, train_fast --eval and the
// checkpoint selection drive it: the state of each scan and the best action of that state. With
// the previous_action state feature the state holds the action being driven, so the policy
// remembers its last choice; reset() before each start (the robot stands still: "straight").
#pragma once

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

class GreedyPolicy
{
public:
  // `space` and `table` must outlive the policy (an Agent's stateSpace() and table() do).
  GreedyPolicy(const StateSpace& space, const QTable& table) : space_(&space), table_(&table)
  {
  }

  // The state of a scan with these sector distances, given the action being driven.
  int stateOf(const SectorDistances& d) const
  {
    return space_->index(space_->bin(d, driving_));
  }
  // The best action of `state`, remembered as the action being driven from now on.
  int choose(int state);
  // stateOf, then choose.
  int act(const ScanView& scan)
  {
    return choose(stateOf(space_->distances(scan)));
  }
  // The action being driven: the last choice, kStraight before the first.
  int driving() const
  {
    return driving_;
  }
  // The robot stands still (a new start, a stop): the next state counts "straight" as driven.
  void reset()
  {
    driving_ = kStraight;
  }

private:
  const StateSpace* space_;
  const QTable* table_;
  int driving_ = kStraight;
};

}  // namespace wallfollow_rl

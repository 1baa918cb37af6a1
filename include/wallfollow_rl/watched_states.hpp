// Watched states (the paper's sections IV-V; docs/design.md, "Watched states"): a few states per action whose correct action is known.
// Per episode, per action, the share of visits to its watched states in which the table's greedy
// choice was that action: the curves of the paper's Figures 3 and 4.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

class WatchedStates
{
public:
  WatchedStates()
  {
    correct_.fill(-1);
  }

  // YAML: a map from action name to a list of state labels. Throws std::runtime_error naming
  // `source` and the field for an unknown action, a bad label, or a state listed twice.
  static WatchedStates fromYaml(const std::string& text, const std::string& source);
  static WatchedStates load(const std::string& path);

  // The correct action in `state`, or -1 when the state is not watched.
  int correctAction(int state) const
  {
    return state >= 0 && state < kNumStates ? correct_[static_cast<std::size_t>(state)] : -1;
  }
  std::vector<int> statesOf(int action) const;

private:
  std::array<int, kNumStates> correct_;
};

// Counts of one episode.
class WatchedTally
{
public:
  void reset();
  // One decision in `state` with action values `q`. It counts as correct only when the correct
  // action is the unique maximum: a tie (e.g. an untouched all-zero row) has not learned anything.
  void observe(const WatchedStates& watched, int state, const ActionValues& q);
  unsigned visits(int action) const
  {
    return visits_[static_cast<std::size_t>(action)];
  }
  // NaN when the action's watched states were not visited.
  double ratio(int action) const;

private:
  std::array<unsigned, kNumActions> visits_{};
  std::array<unsigned, kNumActions> correct_{};
};

}  // namespace wallfollow_rl

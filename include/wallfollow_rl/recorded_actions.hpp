// Compares a table's greedy actions with the actions recorded in a bag (docs/rosbag.md, evaluate mode on
// a played bag). ROS-free: the learner feeds it the scans it evaluates and the recorded
// `transition` messages (or, for bags without them, the recorded commands).
#pragma once

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

struct ActionComparison
{
  double stamp = 0.0;         // of the scan the action was taken on (s)
  int state = 0;              // as the evaluated table's discretiser sees the scan
  int greedy = 0;             // the table's greedy action
  int recorded = 0;           // the action in the recording
  bool state_matches = true;  // the recorded state equals `state` (transition source only)
};

// Index of the action whose angular speed (rad/s) is nearest to `angular_z`: a recorded command
// of another controller (e.g. the PD baseline) as one of the five actions.
int nearestAction(double angular_z);

class RecordedActions
{
public:
  // A scan the table was evaluated on; the comparisons of transitions that waited for it.
  std::vector<ActionComparison> addScan(double stamp, int state, int greedy);

  // A recorded transition whose s' came from the scan stamped `next_stamp`: its action was taken
  // on the latest scan stamped before it. A bag plays topics in the order of its record times,
  // which in lockstep runs need not follow the stamps, so a transition may come before that
  // scan: it waits until a scan stamped >= next_stamp arrives. Empty when it waits or its scan
  // is missing or already compared.
  std::vector<ActionComparison> addTransition(double next_stamp, int recorded_state, int recorded_action);

  // A recorded command, unstamped: it answers the latest scan if that one is not compared yet.
  // Ignored once transitions have been seen (they are stamped, commands are not).
  std::optional<ActionComparison> addCommand(int recorded_action);

  int scans() const
  {
    return scans_;
  }
  int compared() const
  {
    return compared_;
  }
  int agreed() const
  {
    return agreed_;
  }
  int stateMismatches() const
  {
    return state_mismatches_;
  }
  // agreed / compared over the steps whose states match; NaN before any comparison.
  double agreement() const;
  int visits(int state) const
  {
    return visits_[static_cast<std::size_t>(state)];
  }
  const char* source() const
  {
    return seen_transitions_ ? "transition" : (compared_ > 0 ? "cmd_vel" : "none");
  }
  // The summary as YAML: counts, agreement, per-action agreement and the state-visit histogram.
  std::string reportYaml(const std::string& q_table) const;

private:
  struct Pending
  {
    double stamp;
    int state;
    int greedy;
    bool compared;
  };
  struct Waiting
  {
    double next_stamp;
    int state;
    int action;
  };
  ActionComparison count(Pending& p, int recorded_state, int recorded_action, bool check_state);
  void match(const Waiting& w, std::vector<ActionComparison>* out);

  std::deque<Waiting> waiting_;
  std::deque<Pending> pending_;
  std::array<int, kNumStates> visits_{};
  std::array<int, kNumActions> recorded_per_action_{};
  std::array<int, kNumActions> agreed_per_action_{};
  int scans_ = 0;
  int compared_ = 0;
  int agreed_ = 0;
  int state_mismatches_ = 0;
  bool seen_transitions_ = false;
};

}  // namespace wallfollow_rl

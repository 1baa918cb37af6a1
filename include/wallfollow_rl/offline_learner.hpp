// Offline RL (docs/rosbag.md): a Q-table learned from recorded steps instead of a live simulator.
// ROS-free; the tool learn_from_bag turns a bag's `transition` messages (or its scans and
// commands) into RecordedSteps and hands them here.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/update_strategy.hpp"

namespace wallfollow_rl
{

// One recorded scan-to-scan step, as in the `transition` message.
struct RecordedStep
{
  int episode = 0;
  int step = 0;  // 0-based within the episode; a gap in the numbering breaks the chain
  int state = 0;
  int action = 0;
  double reward = 0.0;
  int next_state = 0;
  bool done = false;
};

struct OfflineConfig
{
  int sweeps = 10;
  std::uint64_t seed = 0;
  // How the steps are grouped into updates, as the online learner did: every step, or one
  // semi-Markov update per hold of an action in one state.
  DecisionMode decision = DecisionMode::kEveryStep;
  DiscountMode discount = DiscountMode::kPerScan;  // as the online learner's (agent.hpp)
  // Expected SARSA's pi(.|s'): the behaviour probabilities are not in a recording, so the target
  // policy is the epsilon-greedy/softmax policy of the table being learned.
  double epsilon = 0.1;
  double temperature = 10.0;
  int num_states = kNumStates;  // rows of the table: the state space the steps were discretised with
};

struct SweepStats
{
  long updates = 0;
  long skipped = 0;  // on-policy updates without a recorded a' (the next step is missing)
};

class OfflineLearner
{
public:
  // `strategy` must be initialised. Throws std::invalid_argument for sweeps < 1, a null strategy
  // or an epsilon outside [0, 1].
  OfflineLearner(std::shared_ptr<UpdateStrategy> strategy, const OfflineConfig& config);

  // Starts from a saved table instead of zeros.
  void setTable(const QTableFile& file);

  // One pass over `steps` in order. Throws std::invalid_argument for a state or action out of range.
  SweepStats sweep(const std::vector<RecordedStep>& steps);
  // config.sweeps passes; the statistics of the last one.
  SweepStats learn(const std::vector<RecordedStep>& steps);

  const QTable& table() const
  {
    return table_;
  }
  int sweepsDone() const
  {
    return sweeps_done_;
  }
  QTableFile tableFile(const QTableMetadata& metadata) const;

private:
  void update(const Experience& t, int next_action, SweepStats* stats);

  std::shared_ptr<UpdateStrategy> strategy_;
  OfflineConfig config_;
  QTable table_;
  Rng rng_;
  int sweeps_done_ = 0;
};

// True when `b` is the step recorded right after `a` in the same episode.
bool continues(const RecordedStep& a, const RecordedStep& b);

}  // namespace wallfollow_rl

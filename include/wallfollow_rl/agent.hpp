// The learning agent: discretiser, reward, exploration, update strategy and episode logic behind
// one call per scan. ROS-free and self-contained: all randomness is seeded and owned here and time
// arrives only as scan stamps, so an in-process trainer feeding it the simulator core's scans makes
// the same table as the ROS pipeline for the same seeds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/episode_tracker.hpp"
#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/reward.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/update_strategy.hpp"
#include "wallfollow_rl/watched_states.hpp"

namespace wallfollow_rl
{

struct QTableFile;      // q_table_file.hpp
struct QTableMetadata;  // q_table_file.hpp

enum class DecisionMode
{
  // A decision and an update on every scan (the paper's section III.I).
  kEveryStep,
  // Keep the action while the discrete state does not change; one semi-Markov update when it
  // changes or the episode ends, with the reward of the hold discounted per step (docs/design.md, "Updates and decisions").
  kOnStateChange,
};

// How a held action's transition is discounted (with DecisionMode::kOnStateChange; with a
// decision every scan both are the same).
enum class DiscountMode
{
  // The hold of k scans is a semi-Markov step: reward r_1 + gamma r_2 + ... + gamma^(k-1) r_k,
  // bootstrap discounted by gamma^k. gamma is per 0.1 s scan.
  kPerScan,
  // The hold is one step of a process over decisions: reward the plain sum r_1 + ... + r_k,
  // bootstrap discounted by gamma once. gamma is per decision, so the horizon follows the state
  // changes, not the clock.
  kPerDecision,
};

// The transition of an action held over scans, accumulated scan by scan; the online agent and the
// offline learner build their updates with it, so both discount a hold the same way.
class HeldReturn
{
public:
  HeldReturn(DiscountMode mode, double gamma) : mode_(mode), gamma_(gamma) {}
  void reset()
  {
    steps_ = 0;
    reward_ = 0.0;
    discount_ = 1.0;
  }
  void add(double r)
  {
    reward_ += discount_ * r;
    if (mode_ == DiscountMode::kPerScan)
    {
      discount_ *= gamma_;
    }
    ++steps_;
  }
  // The hold so far as one transition from `state` with `action` to `next_state`.
  Experience experience(int state, int action, int next_state, bool terminal) const
  {
    return Experience{ state, action, reward_, next_state, terminal, mode_ == DiscountMode::kPerScan ? steps_ : 1 };
  }

private:
  DiscountMode mode_;
  double gamma_;
  int steps_ = 0;
  double reward_ = 0.0;
  double discount_ = 1.0;
};

struct AgentConfig
{
  StateConfig state;
  RewardConfig reward;
  ExplorationConfig exploration;
  EpisodeConfig episode;
  ActionConfig action;
  StrategyParams strategy;
  DecisionMode decision = DecisionMode::kEveryStep;
  DiscountMode discount = DiscountMode::kPerScan;
  std::uint64_t seed = 0;
};

// One scan-to-scan step, for the `transition` message.
struct StepRecord
{
  int episode = 0;
  int step = 0;  // 0-based within the episode
  int state = 0;
  int action = 0;
  double reward = 0.0;
  int next_state = 0;
  bool done = false;
  bool greedy = false;
  double d_right = 0.0;
  double d_front = 0.0;
};

struct StepResult
{
  int action = -1;          // the action to command; -1 when the episode is over
  bool has_record = false;  // false on the first scan of an episode
  StepRecord record;
  EndReason end = EndReason::kNone;
  bool episodeOver() const
  {
    return end != EndReason::kNone;
  }
};

struct EpisodeSummary
{
  int episode = 0;
  double epsilon = 0.0;
  int steps = 0;
  double sim_time = 0.0;
  double total_reward = 0.0;
  EndReason end = EndReason::kNone;
  double distance = 0.0;
  double good_band_share = 0.0;
  double mean_abs_error = 0.0;
  WatchedTally watched;
};

class Agent
{
public:
  // `strategy` must be initialised; nullptr makes a greedy agent that never learns (run and
  // evaluate modes). Throws std::invalid_argument for a bad configuration.
  Agent(const AgentConfig& config, std::shared_ptr<UpdateStrategy> strategy, WatchedStates watched = WatchedStates());

  // Starts from a saved table (run, evaluate, resume); the strategy restores its extra tables.
  void setTable(const QTableFile& file);

  // Starts 1-based `episode` of `total` (the epsilon schedule). The next step() is its first scan.
  void beginEpisode(int episode, int total);

  // One scan with its stamp (s); `collision` when a contact ended the step that led to it.
  StepResult step(const ScanView& scan, double stamp, bool collision);

  // Ends the running episode early (Ctrl-C, an unusable scan): the summary gets `reason`, no update
  // is made.
  void abortEpisode(EndReason reason);
  // True between beginEpisode and the episode's end.
  bool episodeRunning() const
  {
    return running_;
  }

  // Statistics of the episode that ended last.
  const EpisodeSummary& summary() const
  {
    return summary_;
  }

  bool learning() const
  {
    return strategy_ != nullptr;
  }
  double epsilon() const
  {
    return epsilon_;
  }
  int episode() const
  {
    return episode_;
  }
  const QTable& table() const
  {
    return table_;
  }
  // The acting table plus the strategy's extra tables, for saving.
  QTableFile tableFile(const QTableMetadata& metadata) const;
  const StateSpace& stateSpace() const
  {
    return states_;
  }
  const AgentConfig& config() const
  {
    return config_;
  }

private:
  int chooseAndRecord(int state, bool* greedy);
  int decide(int next_state, const Experience& t, bool* greedy);
  void finish(EndReason reason);

  AgentConfig config_;
  StateSpace states_;
  Reward reward_;
  EpisodeTracker tracker_;
  std::shared_ptr<UpdateStrategy> strategy_;
  WatchedStates watched_;
  QTable table_;
  Rng rng_;

  int episode_ = 0;
  double epsilon_ = 0.0;
  bool started_ = false;  // the episode's first scan was seen
  bool running_ = false;
  int state_ = 0;   // state of the last scan
  int action_ = 0;  // action commanded since the last scan
  bool action_greedy_ = false;
  // The hold of on_state_change: where it began and its reward so far.
  int hold_state_ = 0;
  HeldReturn hold_;
  EpisodeSummary summary_;
};

}  // namespace wallfollow_rl

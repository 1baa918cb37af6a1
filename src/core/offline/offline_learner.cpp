#include "wallfollow_rl/offline_learner.hpp"
#include "wallfollow_rl/q_table_file.hpp"

#include <stdexcept>
#include <string>

namespace wallfollow_rl
{

bool continues(const RecordedStep& a, const RecordedStep& b)
{
  return !a.done && b.episode == a.episode && b.step == a.step + 1 && b.state == a.next_state;
}

OfflineLearner::OfflineLearner(std::shared_ptr<UpdateStrategy> strategy, const OfflineConfig& config)
  : strategy_(std::move(strategy)), config_(config)
{
  if (!strategy_)
  {
    throw std::invalid_argument("offline learning needs an update strategy");
  }
  if (config_.sweeps < 1)
  {
    throw std::invalid_argument("sweeps must be >= 1, got " + std::to_string(config_.sweeps));
  }
  if (!(config_.epsilon >= 0.0 && config_.epsilon <= 1.0) || !(config_.temperature > 0.0))
  {
    throw std::invalid_argument("epsilon must be in [0, 1] and temperature > 0");
  }
  if (config_.num_states < 1)
  {
    throw std::invalid_argument("num_states must be >= 1");
  }
  table_ = QTable(config_.num_states);
  strategy_->restoreTables(table_, {});
}

void OfflineLearner::setTable(const QTableFile& file)
{
  if (!file.table.allFinite())
  {
    throw std::invalid_argument("the starting Q-table holds non-finite values");
  }
  if (file.table.numStates() != config_.num_states)
  {
    throw std::invalid_argument("the starting Q-table has " + std::to_string(file.table.numStates()) +
                                " states, the steps' state space " + std::to_string(config_.num_states));
  }
  table_ = file.table;
  strategy_->restoreTables(table_, file.extra_tables);
}

void OfflineLearner::update(const Experience& t, int next_action, SweepStats* stats)
{
  NextStep next;
  if (!t.terminal)
  {
    if (strategy_->needsNextAction())
    {
      if (next_action < 0)
      {
        ++stats->skipped;
        return;
      }
      next.action = next_action;
    }
    next.policy = behaviourPolicy(table_.row(t.next_state), config_.epsilon, config_.temperature);
  }
  strategy_->update(table_, t, next, rng_);
  ++stats->updates;
}

SweepStats OfflineLearner::sweep(const std::vector<RecordedStep>& steps)
{
  for (const RecordedStep& r : steps)
  {
    if (r.state < 0 || r.state >= table_.numStates() || r.next_state < 0 || r.next_state >= table_.numStates() ||
        r.action < 0 || r.action >= kNumActions)
    {
      throw std::invalid_argument("recorded step " + std::to_string(r.step) + " of episode " +
                                  std::to_string(r.episode) + " has a state or action out of range");
    }
  }
  // A stream per sweep (Double Q's coin), so sweep k draws the same whatever came before.
  ++sweeps_done_;
  std::seed_seq seq{ static_cast<std::uint32_t>(config_.seed & 0xffffffffU),
                     static_cast<std::uint32_t>(config_.seed >> 32), static_cast<std::uint32_t>(sweeps_done_) };
  rng_.seed(seq);

  SweepStats stats;
  const bool per_step = config_.decision == DecisionMode::kEveryStep;
  bool chain_open = false;  // the previous step continues into this one
  int hold_state = 0;
  int hold_action = 0;
  HeldReturn hold(config_.discount, strategy_->gamma());
  for (std::size_t i = 0; i < steps.size(); ++i)
  {
    const RecordedStep& r = steps[i];
    if (!chain_open)
    {
      strategy_->beginEpisode();
    }
    if (!chain_open || per_step)
    {
      hold_state = r.state;
      hold_action = r.action;
      hold.reset();
    }
    hold.add(r.reward);

    const bool has_next = i + 1 < steps.size() && continues(r, steps[i + 1]);
    const int next_action = has_next ? steps[i + 1].action : -1;
    // The online learner decides again when the state changes (or every step); a recorded
    // change of action within a state (another controller) also ends the hold.
    const bool decided = per_step || r.done || !has_next || r.next_state != hold_state || next_action != hold_action;
    if (decided)
    {
      update(hold.experience(hold_state, hold_action, r.next_state, r.done), next_action, &stats);
      hold_state = r.next_state;
      hold_action = next_action;
      hold.reset();
    }
    chain_open = has_next;
  }
  return stats;
}

SweepStats OfflineLearner::learn(const std::vector<RecordedStep>& steps)
{
  SweepStats stats;
  for (int k = 0; k < config_.sweeps; ++k)
  {
    stats = sweep(steps);
  }
  return stats;
}

QTableFile OfflineLearner::tableFile(const QTableMetadata& metadata) const
{
  QTableFile file;
  file.table = table_;
  file.metadata = metadata;
  file.extra_tables = strategy_->extraTables();
  return file;
}

}  // namespace wallfollow_rl

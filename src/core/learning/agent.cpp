#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/q_table_file.hpp"

#include <cmath>
#include <stdexcept>

namespace wallfollow_rl
{

Agent::Agent(const AgentConfig& config, std::shared_ptr<UpdateStrategy> strategy, WatchedStates watched)
  : config_(config),
    states_(config.state),
    reward_(config.reward),
    tracker_(config.episode, config.reward.desired_distance),
    strategy_(std::move(strategy)),
    watched_(std::move(watched)),
    table_(states_.numStates()),
    hold_(config.discount, strategy_ ? strategy_->gamma() : config.strategy.gamma)
{
  const ExplorationConfig& e = config.exploration;
  if (!(e.epsilon_start >= 0.0 && e.epsilon_start <= 1.0 && e.epsilon_end >= 0.0 && e.epsilon_end <= 1.0))
  {
    throw std::invalid_argument("exploration: epsilon_start and epsilon_end must be in [0, 1]");
  }
  if (!(e.temperature > 0.0) || !std::isfinite(e.temperature))
  {
    throw std::invalid_argument("exploration: temperature must be positive and finite");
  }
  if (!std::isfinite(config.action.linear_speed))
  {
    throw std::invalid_argument("linear_speed must be finite");
  }
  if (!states_.isPaperLayout())
  {
    // The watched states are labels of the paper's 60 states: with other bins they do not exist.
    watched_ = WatchedStates();
  }
  if (strategy_)
  {
    strategy_->restoreTables(table_, {});
  }
}

void Agent::setTable(const QTableFile& file)
{
  if (!file.table.allFinite())
  {
    throw std::invalid_argument("the Q-table holds non-finite values");
  }
  if (file.table.numStates() != states_.numStates())
  {
    throw std::invalid_argument("the Q-table has " + std::to_string(file.table.numStates()) +
                                " states but the configured state space has " + std::to_string(states_.numStates()));
  }
  table_ = file.table;
  if (strategy_)
  {
    strategy_->restoreTables(table_, file.extra_tables);
  }
}

void Agent::beginEpisode(int episode, int total)
{
  episode_ = episode;
  epsilon_ = learning() ? epsilonAt(config_.exploration, episode, total) : 0.0;
  // Each episode's random stream depends only on (seed, episode), so a resumed run draws what an
  // uninterrupted one would have.
  std::seed_seq seq{ static_cast<std::uint32_t>(config_.seed & 0xffffffffU),
                     static_cast<std::uint32_t>(config_.seed >> 32), static_cast<std::uint32_t>(episode) };
  rng_.seed(seq);
  started_ = false;
  running_ = true;
  summary_ = EpisodeSummary();
  summary_.episode = episode;
  summary_.epsilon = epsilon_;
  if (strategy_)
  {
    strategy_->beginEpisode();
  }
}

int Agent::chooseAndRecord(int state, bool* greedy)
{
  const ActionValues& q = table_.row(state);
  summary_.watched.observe(watched_, state, q);
  if (!learning())
  {
    *greedy = true;
    return greedyAction(q);
  }
  const Choice c = chooseAction(q, epsilon_, config_.exploration.temperature, rng_);
  *greedy = c.greedy;
  return c.action;
}

int Agent::decide(int next_state, const Experience& t, bool* greedy)
{
  if (!learning())
  {
    return chooseAndRecord(next_state, greedy);
  }
  NextStep next;
  next.policy = behaviourPolicy(table_.row(next_state), epsilon_, config_.exploration.temperature);
  if (strategy_->needsNextAction())
  {
    // On-policy: a' is drawn from the table before the update and is the action then taken.
    const Choice c = chooseAction(table_.row(next_state), epsilon_, config_.exploration.temperature, rng_);
    next.action = c.action;
    strategy_->update(table_, t, next, rng_);
    summary_.watched.observe(watched_, next_state, table_.row(next_state));
    *greedy = c.greedy;
    return c.action;
  }
  // Paper Algorithm 1: update, then pick the next action from the updated table.
  strategy_->update(table_, t, next, rng_);
  return chooseAndRecord(next_state, greedy);
}

StepResult Agent::step(const ScanView& scan, double stamp, bool collision)
{
  if (!running_)
  {
    throw std::logic_error("Agent::step() called outside an episode");
  }
  const SectorDistances d = states_.distances(scan);
  // Before the episode's first decision the robot stands still: "straight".
  const int s = states_.index(states_.bin(d, started_ ? action_ : kStraight));
  StepResult result;
  if (!started_)
  {
    started_ = true;
    tracker_.begin(stamp, s);
    state_ = s;
    if (collision && config_.episode.end_on_collision)
    {
      finish(EndReason::kCollision);
      result.end = EndReason::kCollision;
      return result;
    }
    hold_state_ = s;
    hold_.reset();
    action_ = chooseAndRecord(s, &action_greedy_);
    result.action = action_;
    return result;
  }

  const double r = reward_(action_, d.right, d.front, collision);
  const EndReason end = tracker_.step(stamp, s, collision, r, config_.action.linear_speed, d.right);
  const bool terminal = end != EndReason::kNone;
  result.has_record = true;
  result.record =
      StepRecord{ episode_, tracker_.steps() - 1, state_, action_, r, s, terminal, action_greedy_, d.right, d.front };
  state_ = s;

  Experience t;
  bool decide_now = true;
  if (config_.decision == DecisionMode::kEveryStep)
  {
    t = Experience{ result.record.state, action_, r, s, terminal, 1 };
  }
  else
  {
    hold_.add(r);
    t = hold_.experience(hold_state_, action_, s, terminal);
    decide_now = s != hold_state_;
  }

  if (terminal)
  {
    if (learning())
    {
      strategy_->update(table_, t, NextStep(), rng_);
    }
    finish(end);
    result.end = end;
    return result;
  }
  if (decide_now)
  {
    action_ = decide(s, t, &action_greedy_);
    hold_state_ = s;
    hold_.reset();
  }
  else
  {
    summary_.watched.observe(watched_, s, table_.row(s));
  }
  result.action = action_;
  return result;
}

void Agent::abortEpisode(EndReason reason)
{
  if (!running_)
  {
    return;
  }
  if (started_)
  {
    finish(reason);
  }
  else
  {
    summary_.end = reason;
    running_ = false;
  }
}

void Agent::finish(EndReason reason)
{
  summary_.steps = tracker_.steps();
  summary_.sim_time = tracker_.simTime();
  summary_.total_reward = tracker_.totalReward();
  summary_.end = reason;
  summary_.distance = tracker_.distance();
  summary_.good_band_share = tracker_.goodBandShare();
  summary_.mean_abs_error = tracker_.meanAbsError();
  running_ = false;
}

QTableFile Agent::tableFile(const QTableMetadata& metadata) const
{
  QTableFile file;
  file.table = table_;
  file.metadata = metadata;
  if (strategy_)
  {
    file.extra_tables = strategy_->extraTables();
  }
  return file;
}

}  // namespace wallfollow_rl

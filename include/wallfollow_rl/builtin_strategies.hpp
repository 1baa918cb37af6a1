// The five update strategies shipped with the package. Programs load them by name through
// pluginlib (strategies_plugins.xml, makeStrategyLoader()); without ROS, and in unit tests, they are
// created directly (createBuiltinStrategy(), BuiltinStrategyLoader), linking wallfollow_rl_strategies.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wallfollow_rl/strategy_loader.hpp"
#include "wallfollow_rl/update_strategy.hpp"

namespace wallfollow_rl
{

// Paper eq. 13: target r + gamma^k max_a' Q(s', a').
class QLearning : public UpdateStrategy
{
public:
  void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) override;
};

// Paper eq. 15: target r + gamma^k Q(s', a') with a' the action actually taken next.
class Sarsa : public UpdateStrategy
{
public:
  bool needsNextAction() const override
  {
    return true;
  }
  void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) override;
};

// SARSA(lambda) with eligibility traces. Parameters: lambda (default 0.9), replacing_traces
// (1 = replacing, e(s,a) <- 1; 0 = accumulating, e(s,a) <- e(s,a) + 1; default 1).
class SarsaLambda : public UpdateStrategy
{
public:
  bool needsNextAction() const override
  {
    return true;
  }
  void beginEpisode() override;
  void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) override;

  const QTable& traces() const
  {
    return traces_;
  }

protected:
  void onInitialize() override;

private:
  double lambda_ = 0.9;
  bool replacing_ = true;
  QTable traces_;
};

// Expected SARSA: target r + gamma^k sum_a' pi(a'|s') Q(s', a'), pi the behaviour policy.
class ExpectedSarsa : public UpdateStrategy
{
public:
  void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) override;
};

// Double Q-learning (van Hasselt 2010): a fair coin picks the table to update; it selects
// argmax_a' in s' and the other table evaluates it. The agent acts on (Q_A + Q_B) / 2, which this
// strategy keeps in the acting table; Q_A and Q_B are saved as extra tables "q_a" and "q_b".
class DoubleQLearning : public UpdateStrategy
{
public:
  void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) override;
  std::map<std::string, QTable> extraTables() const override;
  void restoreTables(const QTable& q, const std::map<std::string, QTable>& extra) override;

private:
  QTable q_a_;
  QTable q_b_;
};

// Names accepted by createBuiltinStrategy(), in the order of strategies_plugins.xml: the build
// generates the list from that file, so the two cannot disagree.
const std::vector<std::string>& builtinStrategyNames();

// A new, uninitialised strategy, or nullptr for an unknown name.
std::unique_ptr<UpdateStrategy> createBuiltinStrategy(const std::string& name);

// The built-in strategies as a loader: the fallback of makeStrategyLoader() when pluginlib finds
// no plugin description. `why` says why they are used (for origin()).
class BuiltinStrategyLoader : public StrategyLoader
{
public:
  explicit BuiltinStrategyLoader(std::string why = "");
  std::vector<std::string> names() const override;
  std::shared_ptr<UpdateStrategy> create(const std::string& name) override;
  std::string origin() const override;

private:
  std::string why_;
};

}  // namespace wallfollow_rl

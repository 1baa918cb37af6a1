// The five update strategies shipped with the package. The learner node loads them by name
// through pluginlib (strategies_plugins.xml); a ROS-free program can create them directly with
// createBuiltinStrategy(), linking wallfollow_rl_strategies.
#pragma once

#include <memory>
#include <string>
#include <vector>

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

// Names accepted by createBuiltinStrategy(), as in strategies_plugins.xml.
const std::vector<std::string>& builtinStrategyNames();

// A new, uninitialised strategy, or nullptr for an unknown name.
std::unique_ptr<UpdateStrategy> createBuiltinStrategy(const std::string& name);

}  // namespace wallfollow_rl

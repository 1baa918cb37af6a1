// Base class of the update-strategy plugins (docs/custom_strategy.md). ROS-free: the learner node reads the
// plugin's parameters from ~<algorithm>/ and passes them in StrategyParams, and an in-process
// trainer can construct strategies without ROS (see builtin_strategies.hpp).
#pragma once

#include <map>
#include <string>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{

struct StrategyParams
{
  double alpha = 0.1;  // learning rate (paper eq. 14)
  double gamma = 0.8;  // discount (paper eq. 14)
  // Strategy-specific numbers, e.g. sarsa_lambda: "lambda", "replacing_traces" (1 or 0).
  std::map<std::string, double> extra;
};

// One (semi-)Markov transition (named Experience: wallfollow_rl::Transition is the message). The
// bootstrap is discounted by gamma^steps. With a decision every scan `steps` is 1; an action held
// over k scans is built by HeldReturn (agent.hpp): per scan, reward r_1 + gamma r_2 + ... +
// gamma^(k-1) r_k and steps k; per decision, reward r_1 + ... + r_k and steps 1.
struct Experience
{
  int state = 0;
  int action = 0;
  double reward = 0.0;
  int next_state = 0;
  bool terminal = false;  // no bootstrap from next_state
  int steps = 1;
};

// What the agent knows about the step after the transition.
struct NextStep
{
  int action = -1;        // a' already chosen in s' (on-policy strategies), -1 when terminal
  ActionValues policy{};  // behaviour policy pi(.|s') before the update (Expected SARSA)
};

class UpdateStrategy
{
public:
  virtual ~UpdateStrategy() = default;

  // Stores alpha, gamma and the extra parameters, lets the strategy read them, then rejects any
  // extra parameter it did not read (a typo must not pass silently). Throws std::invalid_argument
  // naming the strategy and the parameter.
  void initialize(const std::string& name, const StrategyParams& params);

  const std::string& name() const
  {
    return name_;
  }
  double alpha() const
  {
    return params_.alpha;
  }
  double gamma() const
  {
    return params_.gamma;
  }

  // On-policy strategies bootstrap from the action actually taken next, so the agent must choose
  // a' before calling update(); the others are updated first and act on the updated table.
  virtual bool needsNextAction() const
  {
    return false;
  }

  // Called at the start of every episode (clears eligibility traces).
  virtual void beginEpisode() {}

  // Updates `q`, the table the agent acts on.
  virtual void update(QTable& q, const Experience& t, const NextStep& next, Rng& rng) = 0;

  // Strategy state that must be saved to resume (e.g. Double Q's two tables), and its restore.
  // restoreTables() receives the acting table and whatever was saved (possibly nothing, e.g. when
  // starting from another algorithm's table); it throws std::invalid_argument when it cannot go on.
  virtual std::map<std::string, QTable> extraTables() const
  {
    return {};
  }
  virtual void restoreTables(const QTable& q, const std::map<std::string, QTable>& extra)
  {
    (void)q;
    (void)extra;
  }

  // Parameters as strings, for the Q-table metadata ("alpha", "gamma", and the extra ones).
  std::map<std::string, std::string> describe() const;

protected:
  UpdateStrategy() = default;

  virtual void onInitialize() {}

  // Reads an extra parameter (marking it used); `fallback` when absent. Call from onInitialize().
  double param(const std::string& key, double fallback);

  // gamma^k for a transition held over k steps.
  double discount(const Experience& t) const;

  // Q(s,a) += alpha * (target - Q(s,a)), i.e. paper eq. 13/15's (1 - alpha) Q + alpha sample.
  void moveTowards(QTable& q, const Experience& t, double target) const;

private:
  std::string name_;
  StrategyParams params_;
  std::map<std::string, double> used_;  // effective value of every parameter read
};

}  // namespace wallfollow_rl

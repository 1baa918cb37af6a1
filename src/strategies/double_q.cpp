#include <pluginlib/class_list_macros.hpp>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

void DoubleQLearning::update(QTable& q, const Experience& t, const NextStep& /*next*/, Rng& rng)
{
  const bool update_a = uniform01(rng) < 0.5;
  QTable& learner = update_a ? q_a_ : q_b_;
  const QTable& evaluator = update_a ? q_b_ : q_a_;
  double bootstrap = 0.0;
  if (!t.terminal)
  {
    bootstrap = discount(t) * evaluator.at(t.next_state, greedyAction(learner.row(t.next_state)));
  }
  moveTowards(learner, t, t.reward + bootstrap);
  q.at(t.state, t.action) = 0.5 * (q_a_.at(t.state, t.action) + q_b_.at(t.state, t.action));
}

std::map<std::string, QTable> DoubleQLearning::extraTables() const
{
  return { { "q_a", q_a_ }, { "q_b", q_b_ } };
}

void DoubleQLearning::restoreTables(const QTable& q, const std::map<std::string, QTable>& extra)
{
  const auto a = extra.find("q_a");
  const auto b = extra.find("q_b");
  if ((a == extra.end()) != (b == extra.end()))
  {
    throw std::invalid_argument("double_q: the table has only one of the extra tables q_a and q_b");
  }
  if (a == extra.end())
  {
    // Starting from a single table (a fresh run, or another algorithm's table): both halves
    // begin equal to it, so the acting table is unchanged.
    q_a_ = q;
    q_b_ = q;
    return;
  }
  q_a_ = a->second;
  q_b_ = b->second;
}

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::DoubleQLearning, wallfollow_rl::UpdateStrategy)

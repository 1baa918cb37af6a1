#include <pluginlib/class_list_macros.hpp>

#include <algorithm>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

void QLearning::update(QTable& q, const Experience& t, const NextStep& /*next*/, Rng& /*rng*/)
{
  const ActionValues& next_row = q.row(t.next_state);
  const double bootstrap = t.terminal ? 0.0 : discount(t) * *std::max_element(next_row.begin(), next_row.end());
  moveTowards(q, t, t.reward + bootstrap);
}

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::QLearning, wallfollow_rl::UpdateStrategy)

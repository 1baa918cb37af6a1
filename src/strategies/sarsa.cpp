#include <pluginlib/class_list_macros.hpp>

#include <stdexcept>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

void Sarsa::update(QTable& q, const Experience& t, const NextStep& next, Rng& /*rng*/)
{
  if (!t.terminal && next.action < 0)
  {
    throw std::logic_error("sarsa: a non-terminal update needs the next action");
  }
  const double bootstrap = t.terminal ? 0.0 : discount(t) * q.at(t.next_state, next.action);
  moveTowards(q, t, t.reward + bootstrap);
}

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::Sarsa, wallfollow_rl::UpdateStrategy)

#include <pluginlib/class_list_macros.hpp>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

void ExpectedSarsa::update(QTable& q, const Experience& t, const NextStep& next, Rng& /*rng*/)
{
  double expected = 0.0;
  for (int a = 0; a < kNumActions; ++a)
  {
    expected += next.policy[static_cast<std::size_t>(a)] * q.at(t.next_state, a);
  }
  const double bootstrap = t.terminal ? 0.0 : discount(t) * expected;
  moveTowards(q, t, t.reward + bootstrap);
}

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::ExpectedSarsa, wallfollow_rl::UpdateStrategy)

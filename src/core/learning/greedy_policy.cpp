#include "wallfollow_rl/greedy_policy.hpp"

#include "wallfollow_rl/exploration.hpp"

namespace wallfollow_rl
{

int GreedyPolicy::choose(int state)
{
  driving_ = greedyAction(table_->row(state));
  return driving_;
}

}  // namespace wallfollow_rl

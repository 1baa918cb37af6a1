#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

const std::vector<std::string>& builtinStrategyNames()
{
  static const std::vector<std::string> names = { "q_learning", "sarsa", "sarsa_lambda", "expected_sarsa",
                                                  "double_q" };
  return names;
}

std::unique_ptr<UpdateStrategy> createBuiltinStrategy(const std::string& name)
{
  if (name == "q_learning")
  {
    return std::make_unique<QLearning>();
  }
  if (name == "sarsa")
  {
    return std::make_unique<Sarsa>();
  }
  if (name == "sarsa_lambda")
  {
    return std::make_unique<SarsaLambda>();
  }
  if (name == "expected_sarsa")
  {
    return std::make_unique<ExpectedSarsa>();
  }
  if (name == "double_q")
  {
    return std::make_unique<DoubleQLearning>();
  }
  return nullptr;
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/strategy_loader.hpp"

namespace wallfollow_rl
{

std::invalid_argument StrategyLoader::unknownName(const std::string& name) const
{
  std::string known;
  for (const std::string& n : names())
  {
    known += (known.empty() ? "" : ", ") + n;
  }
  return std::invalid_argument("unknown algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace wallfollow_rl

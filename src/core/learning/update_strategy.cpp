#include "wallfollow_rl/update_strategy.hpp"

#include <cmath>
#include <stdexcept>

namespace wallfollow_rl
{

void UpdateStrategy::initialize(const std::string& name, const StrategyParams& params)
{
  if (!(params.alpha > 0.0 && params.alpha <= 1.0))
  {
    throw std::invalid_argument("strategy '" + name + "': alpha must be in (0, 1]");
  }
  if (!(params.gamma >= 0.0 && params.gamma <= 1.0))
  {
    throw std::invalid_argument("strategy '" + name + "': gamma must be in [0, 1]");
  }
  for (const auto& kv : params.extra)
  {
    if (!std::isfinite(kv.second))
    {
      throw std::invalid_argument("strategy '" + name + "': parameter '" + kv.first + "' must be finite");
    }
  }
  name_ = name;
  params_ = params;
  used_.clear();
  onInitialize();
  for (const auto& kv : params_.extra)
  {
    if (used_.count(kv.first) == 0)
    {
      throw std::invalid_argument("strategy '" + name + "' has no parameter '" + kv.first + "'");
    }
  }
}

double UpdateStrategy::param(const std::string& key, double fallback)
{
  const auto it = params_.extra.find(key);
  const double value = it == params_.extra.end() ? fallback : it->second;
  used_[key] = value;
  return value;
}

double UpdateStrategy::discount(const Experience& t) const
{
  return std::pow(params_.gamma, t.steps);
}

void UpdateStrategy::moveTowards(QTable& q, const Experience& t, double target) const
{
  double& v = q.at(t.state, t.action);
  v += params_.alpha * (target - v);
}

std::map<std::string, std::string> UpdateStrategy::describe() const
{
  std::map<std::string, std::string> out;
  out["alpha"] = formatDouble(params_.alpha);
  out["gamma"] = formatDouble(params_.gamma);
  for (const auto& kv : used_)
  {
    out[name_ + "." + kv.first] = formatDouble(kv.second);
  }
  return out;
}

}  // namespace wallfollow_rl

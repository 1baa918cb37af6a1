// Where update strategies come from when they are chosen by name. ROS-free: the experiment set-up
// (experiment_setup.hpp) is given one; makeStrategyLoader() (plugin_strategy_loader.hpp) picks the
// one every program uses.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/update_strategy.hpp"

namespace wallfollow_rl
{

class StrategyLoader
{
public:
  virtual ~StrategyLoader() = default;

  // Every name create() accepts, sorted.
  virtual std::vector<std::string> names() const = 0;

  // A new, uninitialised strategy. Throws std::invalid_argument "unknown algorithm 'x' (known: ...)"
  // for a name it does not know, std::runtime_error when a known one cannot be created (e.g. its
  // library is missing). The strategy may keep what made it alive: drop it before the loader or not.
  virtual std::shared_ptr<UpdateStrategy> create(const std::string& name) = 0;

  // Where the strategies come from, for a log line: "pluginlib", or the built-ins and why.
  virtual std::string origin() const = 0;

protected:
  // The error create() throws for `name`.
  std::invalid_argument unknownName(const std::string& name) const;
};

}  // namespace wallfollow_rl

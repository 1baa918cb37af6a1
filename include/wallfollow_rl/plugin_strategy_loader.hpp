// The one strategy loader of the package's programs (the learner node, train_fast,
// learn_from_bag): pluginlib, which finds the plugins of this package (strategies_plugins.xml) and
// of every package exporting plugins to wallfollow_rl (docs/custom_strategy.md). Not ROS-free: it
// asks rospack where the plugin descriptions are.
#pragma once

#include <pluginlib/class_loader.hpp>

#include <memory>
#include <string>
#include <vector>

#include "wallfollow_rl/strategy_loader.hpp"

namespace wallfollow_rl
{

class PluginStrategyLoader : public StrategyLoader
{
public:
  // Throws pluginlib::PluginlibException when rospack does not find the package wallfollow_rl.
  PluginStrategyLoader();

  // The classes declared for wallfollow_rl::UpdateStrategy by the plugin descriptions found.
  std::vector<std::string> names() const override;
  // The strategy keeps the pluginlib loader that made it alive, so it may outlive this object.
  std::shared_ptr<UpdateStrategy> create(const std::string& name) override;
  std::string origin() const override;

private:
  std::shared_ptr<pluginlib::ClassLoader<UpdateStrategy>> loader_;
};

// pluginlib's loader; the built-in strategies (builtin_strategies.hpp) only when pluginlib cannot
// find the package or no plugin description of it, e.g. without a ROS package path. A name
// pluginlib does not declare is an error then, never a quiet switch to the built-ins.
std::unique_ptr<StrategyLoader> makeStrategyLoader();

}  // namespace wallfollow_rl

#include "wallfollow_rl/plugin_strategy_loader.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{
namespace
{
using Loader = pluginlib::ClassLoader<UpdateStrategy>;

// A strategy together with the pluginlib loader that made it: the loader must outlive the object
// (destroying it first unloads the library under it), and members are destroyed last to first.
struct LoadedStrategy
{
  std::shared_ptr<Loader> loader;
  std::shared_ptr<UpdateStrategy> strategy;
};
}  // namespace

PluginStrategyLoader::PluginStrategyLoader()
  : loader_(std::make_shared<Loader>("wallfollow_rl", "wallfollow_rl::UpdateStrategy"))
{}

std::vector<std::string> PluginStrategyLoader::names() const
{
  std::vector<std::string> n = loader_->getDeclaredClasses();
  std::sort(n.begin(), n.end());
  return n;
}

std::shared_ptr<UpdateStrategy> PluginStrategyLoader::create(const std::string& name)
{
  if (!loader_->isClassAvailable(name))
  {
    throw unknownName(name);
  }
  auto held = std::make_shared<LoadedStrategy>();
  held->loader = loader_;
  try
  {
    held->strategy = loader_->createSharedInstance(name);
  }
  catch (const pluginlib::PluginlibException& e)
  {
    // In a process that class_loader loaded this code into (the learner nodelet), the strategies'
    // library came along as a dependency and its factories were registered to that loader, so
    // pluginlib finds none of its own; a built-in strategy is the same class.
    std::unique_ptr<UpdateStrategy> builtin = createBuiltinStrategy(name);
    if (builtin)
    {
      return std::shared_ptr<UpdateStrategy>(std::move(builtin));
    }
    throw std::runtime_error("cannot load update strategy '" + name + "': " + e.what());
  }
  return std::shared_ptr<UpdateStrategy>(held, held->strategy.get());
}

std::string PluginStrategyLoader::origin() const
{
  return "pluginlib";
}

std::unique_ptr<StrategyLoader> makeStrategyLoader()
{
  std::string why;
  try
  {
    auto plugins = std::make_unique<PluginStrategyLoader>();
    if (!plugins->names().empty())
    {
      return plugins;
    }
    why = "pluginlib finds no plugin description of wallfollow_rl";
  }
  catch (const pluginlib::PluginlibException& e)
  {
    why = std::string("pluginlib: ") + e.what();
  }
  return std::make_unique<BuiltinStrategyLoader>(why);
}

}  // namespace wallfollow_rl

// Loads every update strategy through pluginlib by its name, as the learner node does. Run as a
// rostest so that the package's plugin export is found.
#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>

#include <algorithm>
#include <memory>

#include "wallfollow_rl/builtin_strategies.hpp"
#include "wallfollow_rl/plugin_strategy_loader.hpp"
#include "wallfollow_rl/update_strategy.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-12;

TEST(PluginLoading, EveryStrategyLoadsByName)
{
  pluginlib::ClassLoader<UpdateStrategy> loader("wallfollow_rl", "wallfollow_rl::UpdateStrategy");
  const std::vector<std::string> declared = loader.getDeclaredClasses();
  EXPECT_EQ(declared.size(), builtinStrategyNames().size());
  for (const std::string& name : builtinStrategyNames())
  {
    SCOPED_TRACE(name);
    std::shared_ptr<UpdateStrategy> s;
    ASSERT_NO_THROW(s = loader.createSharedInstance(name));
    ASSERT_TRUE(s);
    s->initialize(name, StrategyParams());
    // One terminal update moves Q(s,a) from 1 to 1 + 0.1 * (3 - 1) for every strategy (Double Q:
    // one half moves, the acting value is their mean).
    QTable q;
    q.at(0, kStraight) = 1.0;
    s->restoreTables(q, {});
    Rng rng(1);
    s->update(q, Experience{ 0, kStraight, 3.0, 1, true, 1 }, NextStep(), rng);
    EXPECT_NEAR(q.at(0, kStraight), name == "double_q" ? 1.1 : 1.2, kTol);
  }
}

TEST(PluginLoading, UnknownNameThrows)
{
  pluginlib::ClassLoader<UpdateStrategy> loader("wallfollow_rl", "wallfollow_rl::UpdateStrategy");
  EXPECT_THROW(loader.createSharedInstance("td_zero"), pluginlib::PluginlibException);
}

TEST(PluginLoading, ThePackagesLoaderIsPluginlibsAndKnowsTheNamesOfThePluginDescription)
{
  const std::unique_ptr<StrategyLoader> loader = makeStrategyLoader();
  EXPECT_EQ(loader->origin(), "pluginlib");
  // The built-ins are generated from the same strategies_plugins.xml.
  std::vector<std::string> builtins = builtinStrategyNames();
  std::sort(builtins.begin(), builtins.end());
  EXPECT_EQ(loader->names(), builtins);
  for (const std::string& name : loader->names())
  {
    SCOPED_TRACE(name);
    std::shared_ptr<UpdateStrategy> s = loader->create(name);
    ASSERT_TRUE(s);
    s->initialize(name, StrategyParams());
    EXPECT_EQ(s->name(), name);
  }
  EXPECT_THROW(loader->create("td_zero"), std::invalid_argument);
}

TEST(PluginLoading, AStrategyOutlivesTheLoaderThatMadeIt)
{
  std::shared_ptr<UpdateStrategy> s = makeStrategyLoader()->create("q_learning");
  s->initialize("q_learning", StrategyParams());
  QTable q;
  Rng rng(1);
  s->update(q, Experience{ 0, kStraight, 3.0, 1, true, 1 }, NextStep(), rng);
  EXPECT_NEAR(q.at(0, kStraight), 0.3, kTol);
}

}  // namespace
}  // namespace wallfollow_rl

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_plugin_loading");
  return RUN_ALL_TESTS();
}

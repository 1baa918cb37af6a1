// A user's own update strategy (test/fixtures/user_strategy: a package exporting a plugin to
// wallfollow_rl, as docs/custom_strategy.md describes) is found by pluginlib and trains with
// train_fast and learn_from_bag, with its own parameters; and without a ROS package path both tools
// fall back to the built-in strategies, which give the same tables as the plugins.
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <cmath>
#include <string>

#include "scratch_dir.hpp"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kFixtures = WALLFOLLOW_FIXTURES_DIR;
const std::string kSourceDir = WALLFOLLOW_RL_SOURCE_DIR;
// The user's package on the package path, before this package's.
const std::string kWithUserPackage = "ROS_PACKAGE_PATH=" + kFixtures + ":$ROS_PACKAGE_PATH ";
const std::string kWithoutRos = "env -u ROS_PACKAGE_PATH ";

class UserStrategy : public test::ScratchDirTest
{
protected:
  // Runs `command`, its output in out.txt; the exit status.
  int run(const std::string& command)
  {
    return shell(command + " > " + out() + " 2>&1");
  }
  std::string out() const
  {
    return (dir_ / "out.txt").string();
  }
  std::string output() const
  {
    return readFile(out());
  }

  // A bag of two recorded episodes of `transition` messages, each step from its own state.
  std::string writeBag()
  {
    const std::string path = (dir_ / "recorded.bag").string();
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    int n = 0;
    for (int episode = 1; episode <= 2; ++episode)
    {
      for (int step = 0; step < 5; ++step, ++n)
      {
        Transition t;
        t.header.stamp = ros::Time(1.0 + 0.1 * n);
        t.episode = static_cast<std::uint32_t>(episode);
        t.step = static_cast<std::uint32_t>(step);
        t.state = static_cast<std::uint16_t>(n);
        t.action = static_cast<std::uint8_t>(n % kNumActions);
        t.reward = 1.0;
        t.next_state = static_cast<std::uint16_t>(n + 1);
        t.done = step == 4;
        bag.write("transition", t.header.stamp, t);
      }
    }
    bag.close();
    return path;
  }

  static double sumOf(const QTable& q)
  {
    double sum = 0.0;
    for (int s = 0; s < q.numStates(); ++s)
    {
      for (int a = 0; a < kNumActions; ++a)
      {
        sum += q.at(s, a);
      }
    }
    return sum;
  }

  // The text from "states:" on (labels and Q-values) of a table file.
  std::string statesOf(const std::string& path) const
  {
    const std::string text = readFile(path);
    const auto at = text.find("\nstates:");
    return at == std::string::npos ? std::string() : text.substr(at);
  }
};

TEST_F(UserStrategy, IsListedBesideTheShippedOnesWhenItsPackageIsOnThePackagePath)
{
  ASSERT_EQ(run(kWithUserPackage + TRAIN_FAST_PATH + " --list-algorithms"), 0) << output();
  EXPECT_EQ(output(), "counting_q\ndouble_q\nexpected_sarsa\nq_learning\nsarsa\nsarsa_lambda\n");
  ASSERT_EQ(run(kWithUserPackage + LEARN_FROM_BAG_PATH + " --list-algorithms"), 0) << output();
  EXPECT_EQ(output(), "counting_q\ndouble_q\nexpected_sarsa\nq_learning\nsarsa\nsarsa_lambda\n");
}

TEST_F(UserStrategy, TrainsWithTrainFastAndItsOwnParameter)
{
  const std::string table = (dir_ / "fast" / "q_table.yaml").string();
  ASSERT_EQ(run(kWithUserPackage + TRAIN_FAST_PATH + " --quiet --episodes 3 --seed 2 --algorithm counting_q" +
                " --set counting_q.increment=0.5 --out " + (dir_ / "fast").string()),
            0)
      << output();
  const QTableFile file = loadQTable(table);
  EXPECT_EQ(file.metadata.algorithm, "counting_q");
  EXPECT_EQ(file.metadata.config.agent.strategy.extra.at("increment"), 0.5);
  // Only the plugin's rule fills a table with positive multiples of 0.5 (the rewards are not).
  const double sum = sumOf(file.table);
  EXPECT_GT(sum, 0.0);
  for (int s = 0; s < file.table.numStates(); ++s)
  {
    for (int a = 0; a < kNumActions; ++a)
    {
      const double v = file.table.at(s, a);
      EXPECT_GE(v, 0.0);
      EXPECT_EQ(v * 2.0, std::round(v * 2.0)) << "state " << s << " action " << a;
    }
  }
}

TEST_F(UserStrategy, LearnsFromABagWithLearnFromBagAndItsOwnParameter)
{
  const std::string bag = writeBag();
  const std::string table = (dir_ / "offline.yaml").string();
  ASSERT_EQ(run(kWithUserPackage + LEARN_FROM_BAG_PATH + " --preset paper --algorithm counting_q --sweeps 3" +
                " --set counting_q.increment=0.25 --out " + table + " " + bag),
            0)
      << output();
  EXPECT_NE(output().find("10 steps in 2 episodes"), std::string::npos) << output();
  EXPECT_NE(output().find("counting_q, 3 sweeps: 10 updates/sweep"), std::string::npos) << output();
  const QTableFile file = loadQTable(table);
  EXPECT_EQ(file.metadata.algorithm, "counting_q");
  EXPECT_EQ(file.metadata.config.agent.strategy.extra.at("increment"), 0.25);
  // 3 sweeps x 10 updates x 0.25, each step's pair once per sweep (sums of quarters are exact).
  EXPECT_EQ(sumOf(file.table), 7.5);
  EXPECT_EQ(file.table.at(0, 0), 0.75);
  EXPECT_EQ(file.table.at(9, 4), 0.75);
}

TEST_F(UserStrategy, IsUnknownWithoutItsPackageOnThePackagePath)
{
  EXPECT_NE(run(std::string(TRAIN_FAST_PATH) + " --episodes 1 --algorithm counting_q"), 0);
  EXPECT_NE(output().find("unknown algorithm 'counting_q' (known: double_q, expected_sarsa, q_learning, sarsa, "
                          "sarsa_lambda)"),
            std::string::npos)
      << output();
}

TEST_F(UserStrategy, WithoutARosPackagePathTheToolsUseTheBuiltinStrategiesAndGiveTheSameTables)
{
  ASSERT_EQ(run(kWithoutRos + TRAIN_FAST_PATH + " --list-algorithms"), 0) << output();
  EXPECT_NE(output().find("train_fast: update strategies: the built-in strategies (pluginlib:"), std::string::npos)
      << output();
  EXPECT_NE(output().find("double_q\nexpected_sarsa\nq_learning\nsarsa\nsarsa_lambda\n"), std::string::npos)
      << output();

  const std::string args = " --quiet --episodes 4 --seed 3 --algorithm double_q --out ";
  ASSERT_EQ(run(std::string(TRAIN_FAST_PATH) + args + (dir_ / "plugins").string()), 0) << output();
  ASSERT_EQ(run(kWithoutRos + TRAIN_FAST_PATH + args + (dir_ / "builtin").string()), 0) << output();
  EXPECT_NE(output().find("the built-in strategies"), std::string::npos) << output();
  const std::string a = statesOf((dir_ / "plugins" / "q_table.yaml").string());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, statesOf((dir_ / "builtin" / "q_table.yaml").string()));

  const std::string bag = writeBag();
  const std::string offline =
      " --preset " + kSourceDir + "/config/paper.yaml --algorithm sarsa_lambda --sweeps 2 " + bag + " --out ";
  ASSERT_EQ(run(std::string(LEARN_FROM_BAG_PATH) + offline + (dir_ / "plugins.yaml").string()), 0) << output();
  ASSERT_EQ(run(kWithoutRos + LEARN_FROM_BAG_PATH + offline + (dir_ / "builtin.yaml").string()), 0) << output();
  EXPECT_NE(output().find("learn_from_bag: update strategies: the built-in strategies"), std::string::npos) << output();
  const std::string b = statesOf((dir_ / "plugins.yaml").string());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b, statesOf((dir_ / "builtin.yaml").string()));
}

}  // namespace
}  // namespace wallfollow_rl

// Integration: train.launch in lockstep against the simulator. Waits (with timeouts) for every
// EpisodeStats message and for the final table, then checks the table and the statistics.
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "wallfollow_rl/EpisodeStats.h"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/episode_log.hpp"
#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTimeoutSeconds = 120.0;

// Spins until `done()` or the wall-clock deadline; true when done.
template <typename F>
bool spinUntil(F done, double timeout)
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (!done() && ros::ok() && ros::WallTime::now() < deadline)
  {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
  }
  return done();
}

TEST(TrainEndToEnd, TableAndStatistics)
{
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string out;
  int episodes = 0;
  ASSERT_TRUE(pnh.getParam("out", out));
  ASSERT_TRUE(pnh.getParam("episodes", episodes));
  std::vector<EpisodeStats> stats;
  ros::Subscriber sub =
      nh.subscribe<EpisodeStats>("episode", 100, [&](const EpisodeStats::ConstPtr& m) { stats.push_back(*m); });
  const std::string table_path = out + "/q_table.yaml";
  ASSERT_TRUE(spinUntil([&] { return static_cast<int>(stats.size()) >= episodes; }, kTimeoutSeconds))
      << "received " << stats.size() << " of " << episodes << " EpisodeStats";
  // The table is written right after the last episode.
  ASSERT_TRUE(spinUntil([&] { return std::filesystem::exists(table_path); }, kTimeoutSeconds)) << table_path;

  for (int i = 0; i < episodes; ++i)
  {
    const EpisodeStats& s = stats[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.episode, static_cast<unsigned>(i + 1));
    EXPECT_GT(s.steps, 0U);
    EXPECT_NEAR(s.sim_time, 0.1 * s.steps, 1e-6);
    EXPECT_TRUE(s.end_reason == "collision" || s.end_reason == "stuck" || s.end_reason == "time_limit") << s.end_reason;
    EXPECT_EQ(s.watched_actions.size(), 5U);
    EXPECT_EQ(s.watched_ratio.size(), 5U);
    EXPECT_TRUE(std::isfinite(s.total_reward));
  }
  EXPECT_NEAR(stats.front().epsilon, 0.9, 1e-12);
  EXPECT_NEAR(stats.back().epsilon, 0.1, 1e-12);

  // loadQTable validates shape (60 x 5), labels and finiteness.
  const QTableFile table = loadQTable(table_path);
  EXPECT_EQ(table.metadata.algorithm, "sarsa_lambda");
  EXPECT_EQ(table.metadata.episodes_done, episodes);
  EXPECT_EQ(table.metadata.world, "paper");
  EXPECT_EQ(table.metadata.seed, 3U);
  EXPECT_EQ(table.metadata.config.agent.strategy.extra.at("lambda"), 0.9);
  EXPECT_FALSE(table.table == QTable()) << "training changed nothing";

  std::ifstream csv(out + "/episodes.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, episodeCsvHeader());
  int rows = 0;
  while (std::getline(csv, line))
  {
    ++rows;
    EXPECT_EQ(line.substr(0, line.find(',')), std::to_string(rows));
  }
  EXPECT_EQ(rows, episodes);
  EXPECT_TRUE(std::filesystem::exists(out + "/checkpoint.yaml"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace wallfollow_rl

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_train_end_to_end");
  return RUN_ALL_TESTS();
}

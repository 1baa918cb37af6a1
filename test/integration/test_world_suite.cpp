// experiments/suite.py trains variants (preset files) and judges them beside the PD on a suite's
// world sets under its conditions, printing one markdown table per condition (tiny settings: the
// figures are not checked).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_dir.hpp"

namespace
{
class Suite : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell("/usr/bin/python3 " + std::string(WALLFOLLOW_EXPERIMENTS_DIR) + "/suite.py --bin-dir " + BIN_DIR +
                 " " + args + " > " + (dir_ / "out.txt").string() + " 2> " + (dir_ / "err.txt").string());
  }
  std::string writeSuite(const std::string& text)
  {
    const std::string path = (dir_ / "suite.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(Suite, PrintsThePdAndEachVariantPerWorldSetAndCondition)
{
  const std::string suite = writeSuite(
      "seconds: 5\nworld_sets:\n  u_turn: u_turn\n  rooms: gen:2000\nconditions:\n  10hz: []\n  5hz: [--scan-rate, '5']\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "out").string() + " --variants default --seeds 1 --episodes 2"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string table = readFile(dir_ / "out.txt");
  for (const char* text : { "### 10hz", "### 5hz", "| u_turn |", "| rooms |", "default (1 seeds): crash-free" })
  {
    EXPECT_NE(table.find(text), std::string::npos) << text << "\n" << table;
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "results.json"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "default" / "seed_1" / "q_table.yaml"));
  EXPECT_EQ(table.find("PD on the actions"), std::string::npos) << table;
}

TEST_F(Suite, PdActionsAddsThePdOnTheTablesActionsBesideThePd)
{
  const std::string suite = writeSuite("seconds: 5\nworld_sets:\n  u_turn: u_turn\nconditions:\n  10hz: []\n");
  ASSERT_EQ(run("--suite " + suite + " --out " + (dir_ / "out").string() +
                " --variants default --seeds 1 --episodes 2 --pd-actions"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string table = readFile(dir_ / "out.txt");
  EXPECT_NE(table.find("PD on the actions: crash-free"), std::string::npos) << table;
  EXPECT_NE(readFile(dir_ / "out" / "results.json").find("\"pd_actions\": {"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "eval" / "pd_actions"));
}

TEST_F(Suite, BadUsageIsRejected)
{
  const std::string suite = writeSuite("world_sets:\n  u_turn: u_turn\n");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --variants nonsense"), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("no preset file"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --seeds a-b"), 2);
  const std::string typo = writeSuite("world_set:\n  u_turn: u_turn\n");
  EXPECT_EQ(run("--suite " + typo + " --out " + dir_.string()), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("unknown key(s) world_set"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(run("--suite " + suite + " --out " + dir_.string() + " --conditions 7hz"), 2);
}

}  // namespace

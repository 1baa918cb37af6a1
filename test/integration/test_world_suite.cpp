// world_suite.py trains and judges variants beside the PD and the hand table on paper.yaml and on
// generated worlds, and prints one markdown table (tiny settings: the figures are not checked).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scratch_dir.hpp"

namespace
{
class WorldSuite : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell("/usr/bin/python3 " + std::string(WALLFOLLOW_SCRIPTS_DIR) + "/world_suite.py --bin-dir " + BIN_DIR +
                 " " + args + " > " + (dir_ / "out.txt").string() + " 2> " + (dir_ / "err.txt").string());
  }
};

TEST_F(WorldSuite, PrintsOneRowPerControllerOnPaperAndTheValidationWorlds)
{
  ASSERT_EQ(run("--out " + dir_.string() +
                " --seeds 1 --variants default,sixty_states --episodes 2 --seconds 5 "
                "--train-worlds 2 --eval-worlds 2"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string table = readFile(dir_ / "out.txt");
  for (const char* row : { "| pd | 1 |", "| hand | 1 |", "| default | 1 |", "| sixty_states | 1 |" })
  {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  EXPECT_NE(table.find("validation (2 worlds)"), std::string::npos) << table;
  // The validation worlds are generated seeds 2000-2001, never the held-out range.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "worlds" / "seeds_2000_2001" / "gen_2000.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "worlds" / "seeds_9000_9001"));
}

TEST_F(WorldSuite, BadUsageIsRejected)
{
  EXPECT_EQ(run("--out " + dir_.string() + " --variants nonsense"), 2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("unknown variant"), std::string::npos);
  EXPECT_EQ(run("--out " + dir_.string() + " --seeds a-b"), 2);
}

}  // namespace

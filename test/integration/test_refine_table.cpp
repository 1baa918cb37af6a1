// experiments/refine_table.py makes other actions a learned table's greedy ones, state by state, and
// keeps a change only when no condition loses a crash-free start and the band rises (tiny settings: the
// figures are not checked, the rule and the files are).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.hpp"

namespace
{
class RefineTable : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell("/usr/bin/python3 " + std::string(WALLFOLLOW_EXPERIMENTS_DIR) + "/refine_table.py --bin-dir " +
                 BIN_DIR + " " + args + " > " + (dir_ / "out.txt").string() + " 2> " + (dir_ / "err.txt").string());
  }
  // The rule, from the module itself: ACCEPT is a Python expression over `acceptable`.
  std::string rule(const std::string& expression)
  {
    const std::string out = (dir_ / "rule.txt").string();
    shell("cd " + std::string(WALLFOLLOW_EXPERIMENTS_DIR) +
          " && /usr/bin/python3 -c \"from refine_table import acceptable; r = lambda c, b: {'crash_free': c, "
          "'band': b}; print(" +
          expression + ")\" > " + out + " 2>&1");
    return readFile(out);
  }
  static std::vector<std::string> lines(const std::string& text)
  {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      out.push_back(line);
    return out;
  }
};

TEST_F(RefineTable, KeepsAChangeOnlyWhenNoConditionLosesACrashFreeStartAndTheBandRises)
{
  // current: 10 Hz 100 % / 80 %, 5 Hz 90 % / 70 %: mean band 75
  const std::string current = "[r(100, 80), r(90, 70)]";
  EXPECT_EQ(rule("acceptable([r(100, 81), r(90, 70)], " + current + ")"), "True\n");
  EXPECT_EQ(rule("acceptable([r(100, 95), r(89, 70)], " + current + ")"), "False\n") << "a crash-free start lost";
  EXPECT_EQ(rule("acceptable([r(100, 80.1), r(90, 70.0)], " + current + ")"), "False\n") << "0.05 points of band";
  EXPECT_EQ(rule("acceptable([r(100, 80), r(95, 70)], " + current + ")"), "False\n") << "more crash-free, same band";
}

TEST_F(RefineTable, WritesTheRefinedTableAndItsChanges)
{
  const std::string table = (dir_ / "learned").string();
  ASSERT_EQ(shell(std::string(BIN_DIR) + "/train_fast --quiet --episodes 30 --seed 1 --world u_turn --select-every 0 "
                                         "--out " +
                  table + " > " + (dir_ / "train.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "train.txt");
  const std::string out = (dir_ / "refined").string();
  ASSERT_EQ(run(table + "/q_table.yaml --out " + out +
                " --worlds u_turn,inside_corner --seconds 10 --min-visits 5 --passes 1 --conditions 10hz --jobs 2 -- --dropout 0"),
            0)
      << readFile(dir_ / "err.txt");
  const std::string printed = readFile(dir_ / "out.txt");
  EXPECT_NE(printed.find("refine_table: "), std::string::npos) << printed;
  EXPECT_NE(printed.find("pass 1: "), std::string::npos) << printed;
  EXPECT_NE(printed.find("refined table: "), std::string::npos) << printed;

  // Only `q:` lines differ from the learned table, and each kept change is the state's greedy action.
  const std::vector<std::string> before = lines(readFile(table + "/q_table.yaml"));
  const std::vector<std::string> after = lines(readFile(out + "/q_table.yaml"));
  ASSERT_EQ(before.size(), after.size());
  const std::vector<std::string> changes = lines(readFile(out + "/refine.csv"));
  ASSERT_GE(changes.size(), 1U);
  EXPECT_EQ(changes[0], "pass,state,label,scans,from,to,crash_free_10hz,band_10hz,error_10hz");
  std::size_t differing = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    if (before[i] != after[i])
    {
      ++differing;
      EXPECT_EQ(after[i].rfind("    q: [", 0), 0U) << after[i];
    }
  }
  EXPECT_LE(differing, changes.size() - 1);
  EXPECT_EQ(differing == 0, changes.size() == 1) << "a change in refine.csv is a changed value line";

  // The refined table drives.
  EXPECT_EQ(shell(std::string(BIN_DIR) + "/train_fast --quiet --episodes 0 --table " + out +
                  "/q_table.yaml --eval 5 --eval-world u_turn > " + (dir_ / "eval.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "eval.txt");
}

TEST_F(RefineTable, BadInputIsOneLineAndExitOne)
{
  writeFile(dir_ / "not_a_table.yaml", "hello: world\n");
  EXPECT_EQ(run((dir_ / "not_a_table.yaml").string() + " --out " + (dir_ / "o").string() + " --worlds u_turn"), 1);
  EXPECT_NE(readFile(dir_ / "err.txt").find("is it a Q-table file?"), std::string::npos) << readFile(dir_ / "err.txt");
  EXPECT_EQ(readFile(dir_ / "err.txt").find("Traceback"), std::string::npos);

  EXPECT_EQ(run((dir_ / "missing.yaml").string() + " --out " + (dir_ / "o").string() + " --worlds u_turn"), 1);
  EXPECT_NE(readFile(dir_ / "err.txt").find("missing.yaml"), std::string::npos) << readFile(dir_ / "err.txt");

  // The hand-written table names no selection worlds.
  EXPECT_EQ(run(std::string(WALLFOLLOW_CONFIG_DIR) + "/hand_table.yaml --out " + (dir_ / "o").string()), 1);
  EXPECT_NE(readFile(dir_ / "err.txt").find("give --worlds"), std::string::npos) << readFile(dir_ / "err.txt");

  EXPECT_EQ(run(std::string(WALLFOLLOW_CONFIG_DIR) + "/hand_table.yaml --out " + (dir_ / "o").string() +
                " --worlds u_turn --conditions ten"),
            2);
  EXPECT_NE(readFile(dir_ / "err.txt").find("unknown ten (known: 10hz, 5hz, 10hz_real, 5hz_real)"), std::string::npos)
      << readFile(dir_ / "err.txt");
  // Flags after -- go to train_fast: one it does not know is its own one-line error.
  EXPECT_EQ(run(std::string(WALLFOLLOW_CONFIG_DIR) + "/hand_table.yaml --out " + (dir_ / "o").string() +
                " --worlds u_turn --seconds 5 --conditions 10hz -- --bogus"),
            1);
  EXPECT_NE(readFile(dir_ / "err.txt").find("unknown option '--bogus'"), std::string::npos) << readFile(dir_ / "err.txt");
}
}  // namespace

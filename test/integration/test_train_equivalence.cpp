// train.launch (the simulator and learner nodes over ROS, lockstep) and train_fast (the same core in
// one process) give the same table for the same seed and preset, bit for bit: the default preset
// (heading feature, 180 states, hard left at 1.82 rad/s) and the paper preset. The states section
// (labels and values) must be identical; the metadata differs only in what each tool adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include "scratch_dir.hpp"

namespace
{
const std::string kLaunch = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/scripts/launch_checked.py";

class TrainEquivalence : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // The text from "states:" on (labels and Q-values) of a table file.
  std::string statesOf(const std::string& path) const
  {
    const std::string text = readFile(path);
    const auto at = text.find("\nstates:");
    return at == std::string::npos ? std::string() : text.substr(at);
  }

  void expectSameTable(const std::string& preset, int port)
  {
    const std::string ros = (dir_ / ("ros_" + preset)).string();
    const std::string fast = (dir_ / ("fast_" + preset)).string();
    ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:" + std::to_string(port) + " /usr/bin/python3 " + kLaunch +
                    " --expect " + ros + "/q_table.yaml train.launch episodes:=12 seed:=3 preset:=" + preset +
                    " out:=" + ros + " > " + (dir_ / "ros.txt").string() + " 2>&1"),
              0)
        << readFile(dir_ / "ros.txt");
    ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --episodes 12 --seed 3 --preset " + preset + " --out " +
                    fast + " > " + (dir_ / "fast.txt").string() + " 2>&1"),
              0)
        << readFile(dir_ / "fast.txt");
    const std::string a = statesOf(ros + "/q_table.yaml");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, statesOf(fast + "/q_table.yaml")) << preset;
  }
};

TEST_F(TrainEquivalence, TheDefaultPresetGivesTheSameTableOverRosAndInProcess)
{
  expectSameTable("default", 11751);
  // The default's table has the heading feature.
  EXPECT_NE(statesOf((dir_ / "ros_default" / "q_table.yaml").string()).find("heading=toward"), std::string::npos);
}

TEST_F(TrainEquivalence, CheckpointSelectionChoosesTheSameTableOverRosAndInProcess)
{
  // Checkpoints after episodes 10 and 12 (from half of the 12 on, every 5 and the last), each driven
  // 20 s from the starts of one generated world: the same scores, the same chosen and last tables.
  // With a margin (half the starts), so that ~select_margin reaches the choice too.
  const std::string ros = (dir_ / "ros_selected").string();
  const std::string fast = (dir_ / "fast_selected").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11753 /usr/bin/python3 " + kLaunch + " --expect " + ros +
                  "/q_table.yaml train.launch episodes:=12 seed:=3 select_every:=5 select_worlds:=gen:3000 "
                  "select_seconds:=20 select_margin:=0.5 out:=" +
                  ros + " > " + (dir_ / "ros.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "ros.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --episodes 12 --seed 3 --select-every 5 " +
                  "--select-worlds gen:3000 --select-seconds 20 --select-margin 0.5 --out " + fast + " > " + (dir_ / "fast.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  const std::string scores = readFile(ros + "/selection.csv");
  EXPECT_EQ(std::count(scores.begin(), scores.end(), '\n'), 5) << scores;  // header, episodes 10, 12, mean, vote
  EXPECT_EQ(scores, readFile(fast + "/selection.csv"));
  ASSERT_FALSE(statesOf(ros + "/q_table.yaml").empty());
  EXPECT_EQ(statesOf(ros + "/q_table.yaml"), statesOf(fast + "/q_table.yaml"));
  EXPECT_EQ(statesOf(ros + "/q_table_last.yaml"), statesOf(fast + "/q_table_last.yaml"));
  const std::string chosen = readFile(ros + "/q_table.yaml");
  const auto note = chosen.find("selection: ");
  ASSERT_NE(note, std::string::npos) << chosen;
  const std::string line = chosen.substr(note, chosen.find('\n', note) - note);
  EXPECT_NE(readFile(fast + "/q_table.yaml").find(line), std::string::npos) << line;
  EXPECT_NE(line.find("within 50 % of the starts"), std::string::npos) << line;
  EXPECT_TRUE(std::filesystem::exists(ros + "/checkpoints/q_table_000010.yaml"));
}

TEST_F(TrainEquivalence, RandomisedConditionsGiveTheSameTableOverRosAndInProcess)
{
  // Every sim-to-real condition drawn per episode (the scan rate too), over a fixed latency and the
  // acceleration limits that the selection's simulators share: the same draws, scores and tables.
  const std::string ros = (dir_ / "ros_randomised").string();
  const std::string fast = (dir_ / "fast_randomised").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11759 /usr/bin/python3 " + kLaunch + " --expect " + ros +
                  "/q_table.yaml train.launch episodes:=12 seed:=3 latency:=0.05 accel_limits:=true "
                  "randomise_latency:=0,0.15 randomise_dropout:=0,0.05 randomise_scan_rate:=5,10 "
                  "randomise_accel_limits:=0.5 select_every:=5 select_worlds:=gen:3000 select_seconds:=20 out:=" +
                  ros + " > " + (dir_ / "ros.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "ros.txt");
  const std::string common = std::string(TRAIN_FAST_PATH) +
                             " --quiet --episodes 12 --seed 3 --latency 0.05 --accel-limits --select-every 5 "
                             "--select-worlds gen:3000 --select-seconds 20";
  ASSERT_EQ(shell(common +
                  " --randomise-latency 0,0.15 --randomise-dropout 0,0.05 --randomise-scan-rate 5,10 "
                  "--randomise-accel-limits 0.5 --out " +
                  fast + " > " + (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  const std::string fixed = (dir_ / "fast_fixed").string();
  ASSERT_EQ(shell(common + " --out " + fixed + " > " + (dir_ / "fixed.txt").string() + " 2>&1"), 0)
      << readFile(dir_ / "fixed.txt");
  EXPECT_EQ(readFile(ros + "/selection.csv"), readFile(fast + "/selection.csv"));
  ASSERT_FALSE(statesOf(ros + "/q_table_last.yaml").empty());
  EXPECT_EQ(statesOf(ros + "/q_table_last.yaml"), statesOf(fast + "/q_table_last.yaml"));
  EXPECT_EQ(statesOf(ros + "/q_table.yaml"), statesOf(fast + "/q_table.yaml"));
  // The draws changed the training: the same run under the fixed conditions learns another table.
  EXPECT_NE(statesOf(fast + "/q_table_last.yaml"), statesOf(fixed + "/q_table_last.yaml"));
}

TEST_F(TrainEquivalence, ThePaperPresetGivesTheSameTableOverRosAndInProcess)
{
  expectSameTable("paper", 11752);
}

TEST_F(TrainEquivalence, BothTrainByThePresetsRecipeWhenNotTold)
{
  // The default preset with a recipe of 12 episodes, a checkpoint every 5 and a margin of half the
  // starts: neither the launch nor train_fast is given episodes, select_every or select_margin, and
  // both train 12 episodes, score the checkpoints after episodes 10 and 12 and choose the same table
  // by the recipe's margin.
  std::string preset = readFile(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/default.yaml");
  // Each line of the recipe, its comment kept: episodes 3000, select_every 100, select_margin 0.01
  // (the recipe's second judge, 100 ms latency and the acceleration limits, stays).
  for (const auto& line : { std::make_pair("\n  episodes: 3000", "\n  episodes: 12"),
                            std::make_pair("\n  select_every: 100 ", "\n  select_every: 5 "),
                            std::make_pair("\n  select_margin: 0.01 ", "\n  select_margin: 0.5 ") })
  {
    const auto at = preset.find(line.first);
    ASSERT_NE(at, std::string::npos) << "config/default.yaml's training map has no '" << line.first + 1 << "'";
    preset.replace(at, std::string(line.first).size(), line.second);
  }
  const std::string path = (dir_ / "recipe.yaml").string();
  writeFile(path, preset);
  const std::string ros = (dir_ / "ros_recipe").string();
  const std::string fast = (dir_ / "fast_recipe").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11754 /usr/bin/python3 " + kLaunch + " --expect " + ros +
                  "/q_table.yaml train.launch seed:=3 preset:=" + path +
                  " select_worlds:=gen:3000 select_seconds:=20 out:=" + ros + " > " + (dir_ / "ros.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "ros.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --preset " + path +
                  " --select-worlds gen:3000 --select-seconds 20 --out " + fast + " > " + (dir_ / "fast.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  const std::string episodes = readFile(ros + "/episodes.csv");
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 13) << episodes;  // header + 12
  const std::string scores = readFile(ros + "/selection.csv");
  EXPECT_EQ(std::count(scores.begin(), scores.end(), '\n'), 5) << scores;  // header, episodes 10, 12, mean, vote
  // The second judge drove the candidates within the margin again, alike.
  const std::string robust = readFile(ros + "/selection_robust.csv");
  EXPECT_GE(std::count(robust.begin(), robust.end(), '\n'), 2) << robust;
  EXPECT_EQ(robust, readFile(fast + "/selection_robust.csv"));
  EXPECT_EQ(scores, readFile(fast + "/selection.csv"));
  ASSERT_FALSE(statesOf(ros + "/q_table.yaml").empty());
  EXPECT_EQ(statesOf(ros + "/q_table.yaml"), statesOf(fast + "/q_table.yaml"));
  for (const std::string& out : { ros, fast })
  {
    EXPECT_NE(readFile(out + "/q_table.yaml").find("within 50 % of the starts of the safest"), std::string::npos)
        << out;
  }
}

TEST_F(TrainEquivalence, APresetsConditionsHoldOverRosAndInProcessForTrainingAndSelection)
{
  // The default preset with 12 episodes, a checkpoint every 5 and the conditions latency 0.05 s and
  // the acceleration limits held (training.conditions): neither is given a condition, both train and
  // judge the checkpoints under them, and train the table that the flags give the plain recipe.
  std::string preset = readFile(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/default.yaml");
  for (const auto& line :
       { std::make_pair("\n  episodes: 3000", "\n  episodes: 12"),
         std::make_pair("\n  select_every: 100 ", "\n  select_every: 5 "),
         std::make_pair("\n  randomise:\n", "\n  conditions: {latency: 0.05, accel_limits: true}\n  randomise:\n") })
  {
    const auto at = preset.find(line.first);
    ASSERT_NE(at, std::string::npos) << "config/default.yaml's training map has no '" << line.first + 1 << "'";
    preset.replace(at, std::string(line.first).size(), line.second);
  }
  const std::string held = (dir_ / "held.yaml").string();
  writeFile(held, preset);
  const std::string plain = (dir_ / "plain.yaml").string();  // the same without the conditions
  const std::string conditions_line = "\n  conditions: {latency: 0.05, accel_limits: true}";
  writeFile(plain, preset.replace(preset.find(conditions_line), conditions_line.size(), ""));
  const std::string select = " --select-worlds gen:3000 --select-seconds 20";
  const std::string ros = (dir_ / "ros_held").string();
  const std::string fast = (dir_ / "fast_held").string();
  const std::string flags = (dir_ / "fast_flags").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11767 /usr/bin/python3 " + kLaunch + " --expect " + ros +
                  "/q_table.yaml train.launch seed:=3 preset:=" + held +
                  " select_worlds:=gen:3000 select_seconds:=20 out:=" + ros + " > " + (dir_ / "ros.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "ros.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --preset " + held + select + " --out " + fast +
                  " > " + (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --preset " + plain + select +
                  " --latency 0.05 --accel-limits --out " + flags + " > " + (dir_ / "flags.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "flags.txt");
  const std::string scores = readFile(ros + "/selection.csv");
  EXPECT_EQ(std::count(scores.begin(), scores.end(), '\n'), 5) << scores;  // header, episodes 10, 12, mean, vote
  EXPECT_EQ(scores, readFile(fast + "/selection.csv"));
  EXPECT_EQ(scores, readFile(flags + "/selection.csv"));
  const std::string table = statesOf(ros + "/q_table_last.yaml");
  ASSERT_FALSE(table.empty());
  // (EXPECT_TRUE: a table's text is too long for a failure message.)
  EXPECT_TRUE(table == statesOf(fast + "/q_table_last.yaml")) << "over ROS and in-process";
  EXPECT_TRUE(table == statesOf(flags + "/q_table_last.yaml")) << "by the preset and by the flags";
  EXPECT_TRUE(statesOf(ros + "/q_table.yaml") == statesOf(fast + "/q_table.yaml")) << "the chosen tables";
  // Every table says what it was trained under.
  for (const std::string& out : { ros, fast, flags })
  {
    EXPECT_NE(readFile(out + "/q_table.yaml").find("\n    conditions:\n      latency: 0.05\n      accel_limits: true\n"),
              std::string::npos)
        << out;
  }

  // A launch argument wins over the preset's value, and the learner says so; the simulator holds
  // it too (the table train_fast learns with the flag).
  const std::string ros_told = (dir_ / "ros_told").string();
  const std::string fast_told = (dir_ / "fast_told").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11769 /usr/bin/python3 " + kLaunch + " --expect " + ros_told +
                  "/q_table.yaml train.launch seed:=3 preset:=" + held +
                  " latency:=0.1 select_every:=0 out:=" + ros_told + " > " + (dir_ / "ros_told.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "ros_told.txt");
  EXPECT_NE(readFile(dir_ / "ros_told.txt").find("latency 0.1 as told, not the preset's training.conditions.latency 0.05"),
            std::string::npos)
      << readFile(dir_ / "ros_told.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --preset " + held +
                  " --latency 0.1 --select-every 0 --out " + fast_told + " > " + (dir_ / "fast_told.txt").string() +
                  " 2>&1"),
            0)
      << readFile(dir_ / "fast_told.txt");
  ASSERT_FALSE(statesOf(ros_told + "/q_table.yaml").empty());
  EXPECT_TRUE(statesOf(ros_told + "/q_table.yaml") == statesOf(fast_told + "/q_table.yaml")) << "latency 0.1";
  EXPECT_FALSE(statesOf(ros_told + "/q_table.yaml") == statesOf(ros + "/q_table_last.yaml")) << "0.1 is not 0.05";
}

TEST_F(TrainEquivalence, AGivenScanRateIsHeldOverRosAsByTrainFast)
{
  // The default preset draws the scan rate from 5 to 10 Hz; scan_rate:=5, as --scan-rate 5, holds
  // it instead (the simulator no longer draws it), and both tables say so.
  const std::string ros = (dir_ / "ros_5hz").string();
  const std::string fast = (dir_ / "fast_5hz").string();
  ASSERT_EQ(shell("ROS_MASTER_URI=http://localhost:11750 /usr/bin/python3 " + kLaunch + " --expect " + ros +
                  "/q_table.yaml train.launch seed:=3 episodes:=6 scan_rate:=5 select_every:=0 out:=" + ros + " > " +
                  (dir_ / "ros.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "ros.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --episodes 6 --scan-rate 5 --select-every 0 --out " +
                  fast + " > " + (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  ASSERT_FALSE(statesOf(ros + "/q_table.yaml").empty());
  EXPECT_TRUE(statesOf(ros + "/q_table.yaml") == statesOf(fast + "/q_table.yaml"));
  for (const std::string& out : { ros, fast })
  {
    EXPECT_NE(readFile(out + "/q_table.yaml").find("\n    randomise:\n      {}\n    conditions:\n      scan_rate: 5\n"),
              std::string::npos)
        << out;
  }
}

}  // namespace

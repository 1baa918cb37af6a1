// train.launch nodelet:=true (simulator and learner as nodelets in one manager, their loops on one
// thread, and with one_thread:=false on a thread each) against the same training as separate
// nodes (lockstep) and in one process (train_fast): the same table bit for bit and the same
// episodes; the launch ends by itself when training ends; a recorded run is a success and a learner
// nodelet that fails a failure through launch_checked.py (its ~exit_status). Each run has its own master.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scratch_dir.hpp"

namespace
{
const std::string kLaunch = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/scripts/launch_checked.py";

class TrainNodelet : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int launchChecked(const std::string& args, int port, const std::string& log)
  {
    return shell("ROS_MASTER_URI=http://localhost:" + std::to_string(port) + " /usr/bin/python3 " + kLaunch + " " +
                 args + " > " + (dir_ / log).string() + " 2>&1");
  }

  // The text from "states:" on (labels and Q-values) of a table file.
  std::string statesOf(const std::string& path) const
  {
    const std::string text = readFile(path);
    const auto at = text.find("\nstates:");
    return at == std::string::npos ? std::string() : text.substr(at);
  }

  // episodes.csv without its wall-time columns: the first `columns` of every line.
  std::string leadingColumns(const std::string& path, int columns) const
  {
    std::istringstream in(readFile(path));
    std::string line;
    std::string out;
    while (std::getline(in, line))
    {
      std::size_t end = 0;
      for (int c = 0; c < columns && end != std::string::npos; ++c)
      {
        end = line.find(',', end == 0 ? 0 : end + 1);
      }
      out += line.substr(0, end) + "\n";
    }
    return out;
  }
};

TEST_F(TrainNodelet, NodeletsGiveTheSameTableAsNodesAndTrainFast)
{
  const std::string nodelet = (dir_ / "nodelet").string();
  const std::string threads = (dir_ / "threads").string();
  const std::string nodes = (dir_ / "nodes").string();
  const std::string fast = (dir_ / "fast").string();
  const std::string common = " train.launch episodes:=12 seed:=3 lockstep:=true";
  ASSERT_EQ(launchChecked("--expect " + nodelet + "/q_table.yaml" + common + " nodelet:=true out:=" + nodelet, 11761,
                          "nodelet.txt"),
            0)
      << readFile(dir_ / "nodelet.txt");
  EXPECT_NE(readFile(dir_ / "nodelet.txt").find("done: learner finished successfully"), std::string::npos);
  EXPECT_NE(readFile(dir_ / "nodelet.txt").find("simulator: lockstep loop on the thread of loop group 'train'"), std::string::npos);
  EXPECT_NE(readFile(dir_ / "nodelet.txt").find("learner: loop on the thread of loop group 'train'"), std::string::npos);
  ASSERT_EQ(launchChecked("--expect " + threads + "/q_table.yaml" + common +
                              " nodelet:=true one_thread:=false out:=" + threads,
                          11761, "threads.txt"),
            0)
      << readFile(dir_ / "threads.txt");
  EXPECT_EQ(readFile(dir_ / "threads.txt").find("loop group"), std::string::npos);
  ASSERT_EQ(launchChecked("--expect " + nodes + "/q_table.yaml" + common + " out:=" + nodes, 11762, "nodes.txt"), 0)
      << readFile(dir_ / "nodes.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --episodes 12 --seed 3 --out " + fast + " > " +
                  (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");

  const std::string table = statesOf(nodelet + "/q_table.yaml");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table, statesOf(nodes + "/q_table.yaml"));
  EXPECT_EQ(table, statesOf(fast + "/q_table.yaml"));
  EXPECT_EQ(table, statesOf(threads + "/q_table.yaml"));
  EXPECT_EQ(statesOf(nodelet + "/checkpoint.yaml"), statesOf(nodes + "/checkpoint.yaml"));
  EXPECT_EQ(statesOf(threads + "/checkpoint.yaml"), statesOf(nodes + "/checkpoint.yaml"));
  // episode, epsilon, steps, sim time, return, end reason, distance, good-band share: no wall time.
  const std::string episodes = leadingColumns(nodelet + "/episodes.csv", 8);
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 13) << episodes;  // header + 12
  EXPECT_EQ(episodes, leadingColumns(nodes + "/episodes.csv", 8));
  EXPECT_EQ(episodes, leadingColumns(threads + "/episodes.csv", 8));
}

TEST_F(TrainNodelet, RandomisedConditionsGiveTheSameTableAsTrainFast)
{
  // The simulator nodelet draws each episode's conditions at its reset as train_fast does.
  const std::string nodelet = (dir_ / "randomised").string();
  const std::string fast = (dir_ / "fast_randomised").string();
  ASSERT_EQ(launchChecked("--expect " + nodelet +
                              "/q_table.yaml train.launch episodes:=12 seed:=3 lockstep:=true nodelet:=true "
                              "randomise_latency:=0,0.15 randomise_dropout:=0,0.05 randomise_scan_rate:=5,10 "
                              "randomise_accel_limits:=0.5 out:=" +
                              nodelet,
                          11768, "randomised.txt"),
            0)
      << readFile(dir_ / "randomised.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) +
                  " --quiet --episodes 12 --seed 3 --randomise-latency 0,0.15 --randomise-dropout 0,0.05 "
                  "--randomise-scan-rate 5,10 --randomise-accel-limits 0.5 --out " +
                  fast + " > " + (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  const std::string table = statesOf(nodelet + "/q_table.yaml");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table, statesOf(fast + "/q_table.yaml"));
  // episode, epsilon, steps (the times differ in their last digits: the two clocks count apart).
  const std::string episodes = leadingColumns(nodelet + "/episodes.csv", 3);
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 13) << episodes;  // header + 12
  EXPECT_EQ(episodes, leadingColumns(fast + "/episodes.csv", 3));
}

TEST_F(TrainNodelet, APresetsConditionsHoldForTheSimulatorNodeletAsInTrainFast)
{
  // The default preset with 12 episodes and latency 0.05 s and the acceleration limits held
  // (training.conditions): the simulator nodelet reads them from the preset, as train_fast does.
  std::string preset = readFile(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/default.yaml");
  for (const auto& line :
       { std::make_pair("\n  episodes: 3000", "\n  episodes: 12"),
         std::make_pair("\n  randomise:\n", "\n  conditions: {latency: 0.05, accel_limits: true}\n  randomise:\n") })
  {
    const auto at = preset.find(line.first);
    ASSERT_NE(at, std::string::npos) << "config/default.yaml's training map has no '" << line.first + 1 << "'";
    preset.replace(at, std::string(line.first).size(), line.second);
  }
  const std::string path = (dir_ / "held.yaml").string();
  writeFile(path, preset);
  const std::string nodelet = (dir_ / "held").string();
  const std::string fast = (dir_ / "fast_held").string();
  const std::string plain = (dir_ / "fast_plain").string();
  ASSERT_EQ(launchChecked("--expect " + nodelet + "/q_table.yaml train.launch seed:=3 nodelet:=true select_every:=0 preset:=" +
                              path + " out:=" + nodelet,
                          11770, "held.txt"),
            0)
      << readFile(dir_ / "held.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --select-every 0 --preset " + path + " --out " +
                  fast + " > " + (dir_ / "fast.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "fast.txt");
  ASSERT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --quiet --seed 3 --episodes 12 --select-every 0 --out " + plain +
                  " > " + (dir_ / "plain.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "plain.txt");
  const std::string table = statesOf(nodelet + "/q_table.yaml");
  ASSERT_FALSE(table.empty());
  // (EXPECT_TRUE: a table's text is too long for a failure message.)
  EXPECT_TRUE(table == statesOf(fast + "/q_table.yaml")) << "the nodelets and train_fast";
  EXPECT_FALSE(table == statesOf(plain + "/q_table.yaml")) << "the conditions changed nothing";
  const std::string episodes = leadingColumns(nodelet + "/episodes.csv", 3);
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 13) << episodes;  // header + 12
  EXPECT_EQ(episodes, leadingColumns(fast + "/episodes.csv", 3));
}

TEST_F(TrainNodelet, PlainRoslaunchEndsWhenTheLearnerNodeletIsDone)
{
  const std::string out = (dir_ / "run").string();
  // timeout's 124 would mean the launch outlived its learner.
  const int code = shell(
      "ROS_MASTER_URI=http://localhost:11763 timeout 120 roslaunch -p 11763 wallfollow_rl "
      "train.launch nodelet:=true episodes:=2 out:=" +
      out + " > " + (dir_ / "roslaunch.txt").string() + " 2>&1");
  EXPECT_NE(code, 124) << readFile(dir_ / "roslaunch.txt");
  EXPECT_FALSE(statesOf(out + "/q_table.yaml").empty()) << readFile(dir_ / "roslaunch.txt");
}

TEST_F(TrainNodelet, ARecordedNodeletRunIsASuccessThroughLaunchChecked)
{
  // The recorder ends, its bag complete, a little before the learner's loader does.
  const std::string out = (dir_ / "recorded").string();
  EXPECT_EQ(launchChecked("--expect " + out + "/q_table.yaml train.launch nodelet:=true record:=true episodes:=3 out:=" +
                              out,
                          11765, "recorded.txt"),
            0)
      << readFile(dir_ / "recorded.txt");
  EXPECT_NE(readFile(dir_ / "recorded.txt").find("bag complete"), std::string::npos) << readFile(dir_ / "recorded.txt");
}

TEST_F(TrainNodelet, AFailingLearnerNodeletIsAFailureThroughLaunchChecked)
{
  const std::string out = (dir_ / "bad").string();
  EXPECT_EQ(launchChecked("--expect " + out +
                              "/q_table.yaml train.launch nodelet:=true episodes:=2 "
                              "algorithm:=no_such_algorithm out:=" +
                              out,
                          11764, "bad.txt"),
            1)
      << readFile(dir_ / "bad.txt");
  EXPECT_NE(readFile(dir_ / "bad.txt").find("FAILED: learner exited with status 1"), std::string::npos)
      << readFile(dir_ / "bad.txt");
}

}  // namespace

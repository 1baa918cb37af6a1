// launch_checked.py (what setup.sh trains through) ends a launch with its main node's verdict:
// one success line and exit 0 when the learner finished and wrote its table, the learner's
// non-zero status and a FAILED line when it failed, and never roslaunch's "REQUIRED process has
// died" banner for a learner that ends. Each run gets its own master port.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kScript = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/scripts/launch_checked.py";

class LaunchChecked : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args, int port)
  {
    return shell("ROS_MASTER_URI=http://localhost:" + std::to_string(port) + " /usr/bin/python3 " + kScript + " " +
                 args + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }
};

TEST_F(LaunchChecked, ASuccessfulTrainingEndsWithOneSuccessLineAndStatusZero)
{
  const std::string table = (dir_ / "q_table.yaml").string();
  ASSERT_EQ(run("--expect " + table + " train.launch episodes:=2 out:=" + dir_.string(), 11741), 0) << output();
  EXPECT_NE(output().find("done: learner finished successfully"), std::string::npos) << output();
  EXPECT_EQ(output().find("REQUIRED process"), std::string::npos) << output();
  EXPECT_EQ(output().find("FAILED"), std::string::npos) << output();
}

TEST_F(LaunchChecked, AFailedTrainingExitsNonZeroSayingSo)
{
  const std::string table = (dir_ / "q_table.yaml").string();
  EXPECT_EQ(
      run("--expect " + table + " train.launch episodes:=2 algorithm:=no_such_algorithm out:=" + dir_.string(), 11742),
      1)
      << output();
  EXPECT_NE(output().find("FAILED: learner exited with status 1"), std::string::npos) << output();
}

TEST_F(LaunchChecked, AMissingExpectedFileIsAFailure)
{
  EXPECT_EQ(run("--expect " + (dir_ / "not_written.yaml").string() + " train.launch episodes:=1 out:=" + dir_.string(),
                11743),
            1)
      << output();
  EXPECT_NE(output().find("ended without writing"), std::string::npos) << output();
}

TEST_F(LaunchChecked, BadUsageIsRejectedBeforeAnythingStarts)
{
  EXPECT_EQ(run("train.launch episodes=2", 11744), 2) << output();
  EXPECT_EQ(run("no_such.launch", 11745), 1) << output();
  EXPECT_NE(output().find("no launch file no_such.launch"), std::string::npos) << output();
}

}  // namespace

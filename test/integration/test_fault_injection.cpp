// The fault-injection cases of fault_injection.py, one gtest each (each on its own master port):
// a simulator killed and restarted under a training learner, a learner killed and resumed (kill -9
// and Ctrl-C) with one episodes.csv row per episode, a frozen clock, a lost master.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kScript = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/test/integration/fault_injection.py";

class FaultInjection : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Runs one case of the script; its output is in output().
  int run(const std::string& name, int port)
  {
    return shell("PATH=/usr/bin:$PATH /usr/bin/python3 " + kScript + " " + std::to_string(port) + " FaultInjection." +
                 name + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }
};

TEST_F(FaultInjection, ARestartedSimulatorIsRecoveredFrom)
{
  EXPECT_EQ(run("test_a_restarted_simulator_is_recovered_from", 11761), 0) << output();
}

TEST_F(FaultInjection, AKilledOrInterruptedLearnerResumesWithOneRowPerEpisode)
{
  EXPECT_EQ(run("test_a_killed_or_interrupted_learner_resumes_with_one_row_per_episode", 11766), 0) << output();
}

TEST_F(FaultInjection, WaitsAreReportedInWallTimeWhileTheClockStandsStill)
{
  EXPECT_EQ(run("test_waits_are_reported_in_wall_time_while_the_clock_stands_still", 11771), 0) << output();
}

TEST_F(FaultInjection, ALostMasterIsReportedAgainAndAgain)
{
  EXPECT_EQ(run("test_a_lost_master_is_reported_again_and_again", 11776), 0) << output();
}

TEST_F(FaultInjection, UnknownParametersAreErrors)
{
  EXPECT_EQ(run("test_unknown_parameters_are_errors", 11786), 0) << output();
}

}  // namespace

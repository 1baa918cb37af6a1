// The cases of run_safety.py, one gtest each (each on its own master port): a finished training
// resumed trains nothing, one output folder takes one training, a launch inherits no parameter, a
// misspelt section is an error, Ctrl-C saves the table its label names, a bad bag is an error.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kScript = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/test/integration/run_safety.py";

class RunSafety : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Runs one case of the script; its output is in output().
  int run(const std::string& name, int port)
  {
    return shell("PATH=/usr/bin:$PATH /usr/bin/python3 " + kScript + " " + std::to_string(port) + " RunSafety." + name +
                 " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }
};

TEST_F(RunSafety, AFinishedRunResumedTrainsNothingAndCompletesAKilledSelection)
{
  EXPECT_EQ(run("test_a_finished_run_resumed_trains_nothing_and_completes_a_killed_selection", 11801), 0) << output();
}

TEST_F(RunSafety, OneOutputFolderTakesOneTrainingAtATime)
{
  EXPECT_EQ(run("test_one_output_folder_takes_one_training_at_a_time", 11811), 0) << output();
}

TEST_F(RunSafety, AMisspeltParameterSectionOrAMissingSelectionWorldIsAnError)
{
  EXPECT_EQ(run("test_a_misspelt_parameter_section_or_a_missing_selection_world_is_an_error", 11821), 0) << output();
}

TEST_F(RunSafety, ALaunchTakesNothingFromTheParametersARunBeforeItLeft)
{
  EXPECT_EQ(run("test_a_launch_takes_nothing_from_the_parameters_a_run_before_it_left", 11831), 0) << output();
}

TEST_F(RunSafety, CtrlCSavesTheTableOfTheLastFinishedEpisode)
{
  EXPECT_EQ(run("test_ctrl_c_saves_the_table_of_the_last_finished_episode", 11841), 0) << output();
}

TEST_F(RunSafety, ABadBagIsAnErrorNotAWaitOrAHalfReport)
{
  EXPECT_EQ(run("test_a_bad_bag_is_an_error_not_a_wait_or_a_half_report", 11851), 0) << output();
}

}  // namespace

// Runs the plot scripts on fixture files (test/fixtures) and checks that they write PNGs, and that
// malformed input gives a clear error and exit status 2 instead of a traceback or an image.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_dir.hpp"

namespace
{
namespace fs = std::filesystem;

const std::string kScripts = WALLFOLLOW_SCRIPTS_DIR;
const std::string kFixtures = WALLFOLLOW_FIXTURES_DIR;

class PlotScripts : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Exit status of `/usr/bin/python3 <script> <args>`, with its stderr in dir_/stderr.txt.
  int run(const std::string& script, const std::string& args)
  {
    return shell("/usr/bin/python3 " + kScripts + "/" + script + " " + args + " > " + (dir_ / "stdout.txt").string() +
                 " 2> " + (dir_ / "stderr.txt").string());
  }

  std::string stderrText() const
  {
    return readFile(dir_ / "stderr.txt");
  }

  static bool isPng(const fs::path& p)
  {
    std::ifstream in(p, std::ios::binary);
    char sig[8] = {};
    in.read(sig, 8);
    return in && std::string(sig + 1, 3) == "PNG" && fs::file_size(p) > 1000;
  }
};

TEST_F(PlotScripts, LearningCurvesFromTwoSeeds)
{
  const std::string out = (dir_ / "plots").string();
  ASSERT_EQ(run("plot_learning.py", "demo=" + kFixtures + "/episodes_seed1.csv demo=" + kFixtures +
                                        "/episodes_seed2.csv --window 5 --out " + out),
            0)
      << stderrText();
  for (const char* png : { "watched_demo.png", "return.png", "length.png", "good_band.png" })
  {
    EXPECT_TRUE(isPng(fs::path(out) / png)) << png;
  }
}

TEST_F(PlotScripts, TrajectoryOverTheWorld)
{
  const fs::path png = dir_ / "trajectory.png";
  ASSERT_EQ(run("plot_trajectory.py",
                kFixtures + "/trajectory.csv --world " + kFixtures + "/world.yaml --out " + png.string()),
            0)
      << stderrText();
  EXPECT_TRUE(isPng(png));
}

// Two runs over the same world (suite.py --pictures: the table and the PD from one start), each in a
// colour of its own; --also needs LABEL=CSV.
TEST_F(PlotScripts, TrajectoryBesideAnotherRun)
{
  const fs::path png = dir_ / "both.png";
  ASSERT_EQ(run("plot_trajectory.py", kFixtures + "/trajectory.csv --label table --also PD=" + kFixtures +
                                          "/trajectory.csv --world " + kFixtures + "/world.yaml --out " + png.string()),
            0)
      << stderrText();
  EXPECT_TRUE(isPng(png));
  EXPECT_EQ(run("plot_trajectory.py", kFixtures + "/trajectory.csv --also " + kFixtures + "/trajectory.csv --world " +
                                          kFixtures + "/world.yaml --out " + (dir_ / "bad.png").string()),
            2);
  EXPECT_NE(stderrText().find("expected LABEL=CSV"), std::string::npos) << stderrText();
  EXPECT_EQ(run("plot_trajectory.py", kFixtures + "/trajectory.csv --also PD=" + (dir_ / "missing.csv").string() +
                                          " --world " + kFixtures + "/world.yaml --out " + (dir_ / "bad.png").string()),
            2);
  EXPECT_NE(stderrText().find("missing.csv does not exist"), std::string::npos) << stderrText();
  EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

// The gallery of worlds (worlds/README.md "World families") draws boxes and circles, one panel
// per world; a bad circle is an error naming the field.
TEST_F(PlotScripts, WorldGalleryDrawsBoxesAndCircles)
{
  const std::string walls = "walls:\n"
                            "  - {name: a, box: {center: [0, 0], size: [4, 0.1], yaw: 0}}\n"
                            "  - {name: p, circle: {center: [1, 1], radius: 0.2}}\n"
                            "starts:\n"
                            "  - {name: s, pose: [0, 0.6, 0]}\n";
  writeFile(dir_ / "one.yaml", "name: one\n" + walls);
  writeFile(dir_ / "two.yaml", "name: two\n" + walls);
  const fs::path png = dir_ / "gallery.png";
  ASSERT_EQ(run("plot_world_gallery.py", (dir_ / "one.yaml").string() + " " + (dir_ / "two.yaml").string() +
                                             " --columns 2 --out " + png.string()),
            0)
      << stderrText();
  EXPECT_TRUE(isPng(png));
  writeFile(dir_ / "bad.yaml", "name: bad\nwalls:\n  - {name: p, circle: {center: [1, 1], radius: wide}}\n");
  EXPECT_EQ(run("plot_world_gallery.py", (dir_ / "bad.yaml").string() + " --out " + png.string()), 2);
  EXPECT_NE(stderrText().find("walls[0].circle.radius"), std::string::npos) << stderrText();
}

// The experiment summary's final watched-state ratio pools the visits of the last 10 % of the
// episodes (the paper: correct choices over all occurrences), it does not average the episodes'
// ratios. In the fixture's last 4 episodes slight_right has 0.752, 0.840, 0.678, 0.752 over 27,
// 27, 21, 19 visits: 71.51 / 94 = 0.7607; the plain mean would be 0.7555.
TEST_F(PlotScripts, ExperimentSummaryPoolsWatchedVisits)
{
  ASSERT_EQ(shell("/usr/bin/python3 -c \"import sys; sys.path.insert(0, '" + kScripts +
                  "'); import run_experiments as r; print('%.4f' % r.last_watched_ratio('" + kFixtures +
                  "/episodes_seed1.csv', 'slight_right'))\" > " + (dir_ / "stdout.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "stdout.txt");
  EXPECT_EQ(readFile(dir_ / "stdout.txt"), "0.7607\n");
}

// The behaviour suite repeats a lockstep run that lost messages. Two real evaluator outputs of the
// same table: a complete run, and one from a loaded machine with 2 scan gaps, a scan without a
// command and 89 scans without a pose of their own.
TEST_F(PlotScripts, BehaviourSuiteTellsRunsThatLostMessages)
{
  ASSERT_EQ(shell("/usr/bin/python3 -c \"import sys; sys.path.insert(0, '" + kScripts +
                  "'); import evaluate_behaviours as eb; print(repr(eb.lost_messages('" + kFixtures +
                  "/evaluation_complete.yaml'))); print(eb.lost_messages('" + kFixtures +
                  "/evaluation_lost_messages.yaml'))\" > " + (dir_ / "stdout.txt").string() + " 2>&1"),
            0)
      << readFile(dir_ / "stdout.txt");
  EXPECT_EQ(readFile(dir_ / "stdout.txt"), "''\nscan_gaps 2, uncommanded 1, pose_mismatch 89\n");
}

// ... and keeps the repeat when it is complete, or the last run when retries are off.
TEST_F(PlotScripts, BehaviourSuiteRepeatsARunThatLostMessages)
{
  const std::string check = "/usr/bin/python3 " + std::string(WALLFOLLOW_TEST_DIR) + "/check_behaviour_retries.py " +
                            kScripts + " " + kFixtures + " ";
  ASSERT_EQ(shell(check + (dir_ / "a").string() + " 2 > " + (dir_ / "stdout.txt").string() + " 2>&1"), 0)
      << readFile(dir_ / "stdout.txt");
  EXPECT_NE(readFile(dir_ / "stdout.txt").find("runs 2, kept complete, incomplete copies 1"), std::string::npos)
      << readFile(dir_ / "stdout.txt");
  ASSERT_EQ(shell(check + (dir_ / "b").string() + " 0 > " + (dir_ / "stdout.txt").string() + " 2>&1"), 0)
      << readFile(dir_ / "stdout.txt");
  EXPECT_NE(readFile(dir_ / "stdout.txt").find("runs 1, kept incomplete, incomplete copies 1"), std::string::npos)
      << readFile(dir_ / "stdout.txt");
}

TEST_F(PlotScripts, MalformedInputIsAClearError)
{
  const fs::path bad = dir_ / "episodes.csv";
  std::ofstream(bad) << "episode,epsilon\n1,0.9\n";
  EXPECT_EQ(run("plot_learning.py", bad.string() + " --out " + (dir_ / "p").string()), 2);
  EXPECT_NE(stderrText().find("header lacks column"), std::string::npos) << stderrText();
  EXPECT_FALSE(fs::exists(dir_ / "p" / "return.png"));

  EXPECT_EQ(run("plot_trajectory.py", (dir_ / "missing.csv").string() + " --world " + kFixtures + "/world.yaml"), 2);
  EXPECT_NE(stderrText().find("does not exist"), std::string::npos) << stderrText();

  const fs::path world = dir_ / "world.yaml";
  std::ofstream(world) << "name: broken\nwalls:\n  - {name: w, segment: [0, 0, 1]}\n";
  EXPECT_EQ(run("plot_trajectory.py",
                kFixtures + "/trajectory.csv --world " + world.string() + " --out " + (dir_ / "t.png").string()),
            2);
  EXPECT_NE(stderrText().find("walls[0].segment"), std::string::npos) << stderrText();
  EXPECT_FALSE(fs::exists(dir_ / "t.png"));
}

}  // namespace

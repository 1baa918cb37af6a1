// The in-process evaluation (train_fast --eval) scores each start as the ROS evaluator does: for
// starts that are not the world's first (where the noise stream and the clock of one long-running
// simulator used to differ), the PD baseline and a table give the same band share, mean error and
// collisions through evaluate.launch (lockstep, simulator + controller + evaluator nodes) and
// through train_fast, at the precision train_fast prints.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kPackage = WALLFOLLOW_RL_SOURCE_DIR;

struct Figures
{
  std::string band;   // percent, one decimal
  std::string error;  // m, three decimals
  bool collided = false;
};

class EvalEquivalence : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // A value of evaluation.yaml's metrics section.
  static double metric(const std::string& yaml, const std::string& key)
  {
    const auto at = yaml.find("\n  " + key + ": ");
    return at == std::string::npos ? -1.0 : std::stod(yaml.substr(at + key.size() + 5));
  }

  Figures viaRos(const std::string& controller_args, const std::string& start, int port)
  {
    const std::string out = (dir_ / ("ros_" + start)).string();
    const std::string log = (dir_ / "ros.txt").string();
    EXPECT_EQ(shell("ROS_MASTER_URI=http://localhost:" + std::to_string(port) + " /usr/bin/python3 " + kPackage +
                    "/scripts/launch_checked.py --expect " + out + "/evaluation.yaml evaluate.launch world:=paper " +
                    controller_args + " start:=" + start + " duration:=60 out:=" + out + " > " + log + " 2>&1"),
              0)
        << readFile(log);
    const std::string yaml = readFile(out + "/evaluation.yaml");
    char band[32];
    char error[32];
    std::snprintf(band, sizeof(band), "%.1f", 100.0 * metric(yaml, "band_share"));
    std::snprintf(error, sizeof(error), "%.3f", metric(yaml, "mean_abs_error"));
    return Figures{ band, error, metric(yaml, "collisions") > 0.0 };
  }

  Figures viaTrainFast(const std::string& controller_args, const std::string& start)
  {
    const std::string log = (dir_ / "fast.txt").string();
    EXPECT_EQ(shell(std::string(TRAIN_FAST_PATH) + " --episodes 0 --world paper " + controller_args +
                    " --eval 60 --eval-start " + start + " > " + log + " 2>&1"),
              0)
        << readFile(log);
    // "  pd from corridor  60.0 s  time_limit  12.0 m  laps 0  band  91.2 %  mean|d-dw| 0.027 m"
    const std::string text = readFile(log);
    const auto line_at = text.find(" from " + start + " ");
    if (line_at == std::string::npos)
    {
      ADD_FAILURE() << "no line for start " << start << ":\n" << text;
      return Figures();
    }
    const std::string line = text.substr(line_at, text.find('\n', line_at) - line_at);
    double band = -1.0;
    double error = -1.0;
    const auto band_at = line.find("band ");
    const auto error_at = line.find("mean|d-dw| ");
    if (band_at == std::string::npos || error_at == std::string::npos ||
        std::sscanf(line.c_str() + band_at + 5, "%lf", &band) != 1 ||
        std::sscanf(line.c_str() + error_at + 11, "%lf", &error) != 1)
    {
      ADD_FAILURE() << "cannot read the figures of: " << line;
      return Figures();
    }
    char b[32];
    char e[32];
    std::snprintf(b, sizeof(b), "%.1f", band);
    std::snprintf(e, sizeof(e), "%.3f", error);
    return Figures{ b, e, line.find("collision") != std::string::npos };
  }

  void expectSame(const std::string& ros_args, const std::string& fast_args, const std::string& start, int port)
  {
    const Figures ros = viaRos(ros_args, start, port);
    const Figures fast = viaTrainFast(fast_args, start);
    EXPECT_EQ(ros.band, fast.band) << "band share from " << start;
    EXPECT_EQ(ros.error, fast.error) << "mean error from " << start;
    EXPECT_EQ(ros.collided, fast.collided) << "collision from " << start;
  }
};

TEST_F(EvalEquivalence, ThePdBaselineScoresTheSameFromEveryStart)
{
  expectSame("controller:=pd", "--controller pd", "corridor", 11755);
  expectSame("controller:=pd", "--controller pd", "west", 11756);
}

TEST_F(EvalEquivalence, ATableScoresTheSameFromEveryStart)
{
  const std::string table = kPackage + "/config/hand_table.yaml";
  expectSame("controller:=table q_table:=" + table, "--controller table --table " + table, "corridor", 11757);
  expectSame("controller:=table q_table:=" + table, "--controller table --table " + table, "thin_south", 11758);
}

}  // namespace

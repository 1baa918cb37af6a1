#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "wallfollow_rl/evaluation_report.hpp"

namespace wallfollow_rl
{
namespace
{
TEST(EvaluationReport, BoxAndPolygonRegions)
{
  const EvaluationRegion b = boxRegion("goal", 1.0, 2.0, 3.0, 4.0);
  EXPECT_TRUE(b.contains(1.0, 2.0));
  EXPECT_TRUE(b.contains(2.0, 3.0));
  EXPECT_FALSE(b.contains(0.9, 3.0));
  EXPECT_FALSE(b.contains(2.0, 4.1));
  // An L-shaped (concave) polygon.
  const EvaluationRegion l = polygonRegion("cp", { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } });
  EXPECT_TRUE(l.contains(0.5, 1.5));
  EXPECT_TRUE(l.contains(1.5, 0.5));
  EXPECT_FALSE(l.contains(1.5, 1.5));
  EXPECT_FALSE(l.contains(-0.1, 0.5));
  EXPECT_THROW(boxRegion("bad", 1.0, 0.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(polygonRegion("bad", { { 0, 0 }, { 1, 1 } }), std::invalid_argument);
}

TEST(EvaluationReport, YamlHasEveryMetricAndReadsBack)
{
  Evaluation eval;
  eval.setTask(EvaluationTask{ "straight", boxRegion("goal", 0.5, -1.0, 1.0, 1.0), 60.0 });
  for (int i = 0; i <= 40 && !eval.done(); ++i)
  {
    EvaluationSample s;
    s.t = 0.1 * i;
    s.x = 0.02 * i;
    s.d_right = 0.5;
    s.v = 0.2;
    eval.addSample(s);
  }
  const EvaluationMetrics m = eval.metrics();
  MessageCounts counts;
  counts.scans = 26;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("test_evaluation_report_" + std::to_string(::getpid()) + ".yaml"))
          .string();
  writeEvaluationYaml(path, { { "world", "worlds/straight.yaml" }, { "controller", "pd" } }, StopConditions(), m,
                      counts);
  const YAML::Node y = YAML::LoadFile(path);
  std::remove(path.c_str());
  EXPECT_EQ(y["evaluated"]["world"].as<std::string>(), "worlds/straight.yaml");
  EXPECT_TRUE(y["behaviour"]["success"].as<bool>());
  EXPECT_EQ(y["behaviour"]["outcome"].as<std::string>(), "success");
  EXPECT_NEAR(y["behaviour"]["goal_time"].as<double>(), 2.5, 1e-6);
  EXPECT_EQ(y["metrics"]["stop_reason"].as<std::string>(), "goal");
  EXPECT_NEAR(y["metrics"]["band_share"].as<double>(), 1.0, 1e-9);
  EXPECT_EQ(y["metrics"]["collisions"].as<int>(), 0);
  EXPECT_TRUE(std::isnan(y["metrics"]["first_collision_time"].as<double>()));
  EXPECT_EQ(y["messages"]["scans"].as<int>(), 26);
  for (const char* key : { "distance", "mean_abs_error", "rms_error", "along_wall_speed", "collisions_per_100m",
                           "switches_per_metre", "laps", "laps_before_collision", "lap_times" })
  {
    EXPECT_TRUE(y["metrics"][key]) << key;
  }
  const std::string summary = formatSummary({ { "world", "straight" } }, m, counts);
  EXPECT_NE(summary.find("SUCCESS"), std::string::npos);
  EXPECT_NE(summary.find("100.0 %"), std::string::npos);
}

TEST(EvaluationReport, UnwritablePathThrowsNamingIt)
{
  try
  {
    writeEvaluationYaml("/nonexistent_dir/evaluation.yaml", {}, StopConditions(), EvaluationMetrics(), MessageCounts());
    FAIL() << "no exception";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/evaluation.yaml"), std::string::npos);
  }
}

TEST(EvaluationReport, TrajectoryRow)
{
  std::ostringstream out;
  EvaluationSample s;
  s.t = 1.5;
  s.x = 0.25;
  s.y = -1.0;
  s.d_right = 0.5;
  s.v = 0.2;
  s.w = -0.785398;
  writeTrajectoryRow(out, s, true);
  EXPECT_EQ(std::string(trajectoryCsvHeader()), "t,x,y,yaw,d_right,v,w,collision");
  EXPECT_EQ(out.str(), "1.5000,0.25000,-1.00000,0.00000,0.50000,0.20000,-0.78540,1\n");
}

}  // namespace
}  // namespace wallfollow_rl

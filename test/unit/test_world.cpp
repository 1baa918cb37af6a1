#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kExact = 1e-12;
const std::string kFixtures = TEST_WORLDS_DIR;

// The error message of loading `text`, or "" when it loads.
std::string errorOf(const std::string& text)
{
  try
  {
    parseWorld(text, "mem.yaml");
  }
  catch (const WorldError& e)
  {
    return e.what();
  }
  return "";
}

const std::string kMinimalHead = "name: t\nwalls:\n  - {name: w, segment: [0, 0, 1, 0], thickness: 0.1}\n";
const std::string kMinimalStarts = "starts:\n  - {name: s, pose: [0.5, 1.0, 0.0]}\n";

TEST(World, LoadsEveryField)
{
  const World w = loadWorld(kFixtures + "/good.yaml");
  EXPECT_EQ(w.name, "good");
  EXPECT_EQ(w.source, kFixtures + "/good.yaml");
  ASSERT_EQ(w.walls.size(), 5U);
  // A thick segment becomes a rectangle half a thickness longer at each end.
  EXPECT_NEAR(w.walls[0].center.x, 2.0, kExact);
  EXPECT_NEAR(w.walls[0].size.x, 4.1, kExact);
  EXPECT_NEAR(w.walls[0].size.y, 0.1, kExact);
  EXPECT_NEAR(w.walls[2].yaw, M_PI / 2, kExact);
  EXPECT_EQ(w.walls[4].name, "pillar");
  EXPECT_NEAR(w.walls[4].size.y, 0.4, kExact);
  ASSERT_EQ(w.starts.size(), 2U);
  EXPECT_NEAR(w.starts[1].pose.yaw, M_PI, kExact);
  ASSERT_EQ(w.regions.size(), 2U);
  EXPECT_EQ(w.lap.size(), 2U);
  ASSERT_TRUE(w.task.has_value());
  EXPECT_EQ(w.task->goal, "goal");
  EXPECT_DOUBLE_EQ(w.task->time_limit, 30.0);
  EXPECT_NE(w.findStart("b"), nullptr);
  EXPECT_EQ(w.findStart("zz"), nullptr);
}

TEST(World, WallCornersAndContains)
{
  Wall w;
  w.center = {1.0, 2.0};
  w.size = {2.0, 0.5};
  w.yaw = M_PI / 2;
  const auto c = w.corners();
  EXPECT_NEAR(c[0].x, 1.25, kExact);
  EXPECT_NEAR(c[0].y, 1.0, kExact);
  EXPECT_NEAR(c[2].x, 0.75, kExact);
  EXPECT_NEAR(c[2].y, 3.0, kExact);
  EXPECT_TRUE(w.contains(1.2, 2.9));
  EXPECT_FALSE(w.contains(1.3, 2.0));
}

TEST(World, RegionsContainPoints)
{
  const World w = loadWorld(kFixtures + "/good.yaml");
  const Region* goal = w.findRegion("goal");
  ASSERT_NE(goal, nullptr);
  EXPECT_TRUE(goal->contains(3.6, 1.0));
  EXPECT_FALSE(goal->contains(3.4, 1.0));
  const Region* tri = w.findRegion("tri");
  ASSERT_NE(tri, nullptr);
  EXPECT_TRUE(tri->contains(0.3, 0.3));
  EXPECT_FALSE(tri->contains(0.8, 0.8));  // beyond the hypotenuse
}

TEST(World, FileErrorsNameFileAndField)
{
  const auto expectError = [](const std::string& file, const std::string& expected) {
    try
    {
      loadWorld(kFixtures + "/" + file);
      ADD_FAILURE() << file << " loaded";
    }
    catch (const WorldError& e)
    {
      EXPECT_EQ(std::string(e.what()), kFixtures + "/" + file + ": " + expected);
    }
  };
  expectError("bad_thickness.yaml", "walls[3].thickness: must be > 0");
  expectError("unknown_key.yaml", "walls[0].colour: unknown key");
  expectError("start_in_wall.yaml", "starts[1].pose: lies inside wall 'block'");
  expectError("missing.yaml", "(file): cannot be opened");
}

TEST(World, NotYamlNamesTheLine)
{
  try
  {
    loadWorld(kFixtures + "/not_yaml.yaml");
    FAIL() << "loaded";
  }
  catch (const WorldError& e)
  {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(kFixtures + "/not_yaml.yaml: line ", 0), 0U) << msg;
    EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  }
}

TEST(World, RejectsBadStructure)
{
  EXPECT_EQ(errorOf(""), "mem.yaml: (document): is empty");
  EXPECT_EQ(errorOf("name: t\nstarts: []\n"), "mem.yaml: walls: missing");
  EXPECT_EQ(errorOf("name: t\nwalls: []\n" + kMinimalStarts), "mem.yaml: walls: must be a non-empty list");
  EXPECT_EQ(errorOf(kMinimalHead), "mem.yaml: starts: missing");
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "extra: 1\n"), "mem.yaml: extra: unknown key");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, 1], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[0].segment: must be a list of 4 numbers");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, 0, 0], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[0].segment: end points must differ");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, x, 0], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[0].segment[2]: must be a number, got 'x'");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, .nan, 0], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[0].segment[2]: must be finite");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w}\n" + kMinimalStarts),
            "mem.yaml: walls[0]: needs exactly one of 'segment' or 'box'");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 0], size: [1, -1]}}\n" + kMinimalStarts),
            "mem.yaml: walls[0].box.size: both sizes must be > 0");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 0], size: [1, 1]}, thickness: 1}\n" +
                    kMinimalStarts),
            "mem.yaml: walls[0].thickness: only allowed with 'segment'");
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [0.5, 1.0]}\n"),
            "mem.yaml: starts[0].pose: must be a list of 3 numbers");
}

TEST(World, RejectsDuplicateNames)
{
  EXPECT_EQ(errorOf(kMinimalHead + "  - {name: w, segment: [0, 3, 1, 3], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[1].name: duplicate name 'w'");
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "  - {name: s, pose: [0.2, 1.0, 0.0]}\n"),
            "mem.yaml: starts[1].name: duplicate name 's'");
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts +
                    "regions:\n  - {name: r, box: {min: [0, 0], max: [1, 1]}}\n"
                    "  - {name: r, polygon: [[0, 0], [1, 0], [0, 1]]}\n"),
            "mem.yaml: regions[1].name: duplicate name 'r'");
}

TEST(World, RejectsBadRegionsLapAndTask)
{
  const std::string base = kMinimalHead + kMinimalStarts + "regions:\n  - {name: r, box: {min: [0, 0], max: [1, 1]}}\n";
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "regions:\n  - {name: r, box: {min: [0, 0], max: [0, 1]}}\n"),
            "mem.yaml: regions[0].box.max: must be greater than min in x and y");
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "regions:\n  - {name: r, polygon: [[0, 0], [1, 1], [2, 2]]}\n"),
            "mem.yaml: regions[0].polygon: has zero area");
  EXPECT_EQ(errorOf(base + "lap: [r, q]\n"), "mem.yaml: lap[1]: no region named 'q'");
  EXPECT_EQ(errorOf(base + "task: {behaviour: spin, start: s, goal: r, time_limit: 1}\n"),
            "mem.yaml: task.behaviour: must be one of straight, inside_corner, outside_corner, i_turn, u_turn");
  EXPECT_EQ(errorOf(base + "task: {behaviour: u_turn, start: x, goal: r, time_limit: 1}\n"),
            "mem.yaml: task.start: no start named 'x'");
  EXPECT_EQ(errorOf(base + "task: {behaviour: u_turn, start: s, goal: g, time_limit: 1}\n"),
            "mem.yaml: task.goal: no region named 'g'");
  EXPECT_EQ(errorOf(base + "task: {behaviour: u_turn, start: s, goal: r, time_limit: 0}\n"),
            "mem.yaml: task.time_limit: must be > 0");
  EXPECT_EQ(errorOf(base + "task: {behaviour: u_turn, start: s, goal: r}\n"), "mem.yaml: task.time_limit: missing");
  EXPECT_EQ(errorOf(base), "");
}

TEST(World, ResolvesNamesAndPaths)
{
  EXPECT_EQ(resolveWorldPath("paper", "/pkg/worlds", "/home/u"), "/pkg/worlds/paper.yaml");
  EXPECT_EQ(resolveWorldPath("my/w.yaml", "/pkg/worlds", "/home/u"), "/home/u/my/w.yaml");
  EXPECT_EQ(resolveWorldPath("w.yaml", "/pkg/worlds", ""), "w.yaml");
  EXPECT_EQ(resolveWorldPath("/abs/w.yaml", "/pkg/worlds", "/home/u"), "/abs/w.yaml");
}

}  // namespace
}  // namespace wallfollow_rl

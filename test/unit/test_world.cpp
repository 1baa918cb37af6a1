#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "scratch_dir.hpp"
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
  w.center = { 1.0, 2.0 };
  w.size = { 2.0, 0.5 };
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

// A misspelt key in a world file names the file and the key (the message keeps the world format,
// "<file>: <field>: unknown key"); the error carries the key's line.
TEST(World, MisspeltKeyNamesFileLineAndKey)
{
  try
  {
    parseWorld(kMinimalHead + kMinimalStarts + "taks: {behaviour: straight}\n", "worlds/mine.yaml");
    FAIL() << "accepted a misspelt key";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(std::string(e.what()), "worlds/mine.yaml: taks: unknown key");
    EXPECT_EQ(e.file(), "worlds/mine.yaml");
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.field(), "taks");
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
            "mem.yaml: walls[0]: needs exactly one of 'segment', 'box' or 'circle'");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 0], size: [1, -1]}}\n" + kMinimalStarts),
            "mem.yaml: walls[0].box.size: both sizes must be > 0");
  EXPECT_EQ(
      errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 0], size: [1, 1]}, thickness: 1}\n" + kMinimalStarts),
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

TEST(World, RejectsCoordinatesOutsideTheRange)
{
  // Near 1e308 a segment's length overflows to infinity and the wall vanished from the scan.
  const std::string range = " is outside the world's coordinate range +-1000 m";
  EXPECT_EQ(
      errorOf("name: t\nwalls:\n  - {name: w, segment: [-1e308, 0, 1e308, 0], thickness: 0.1}\n" + kMinimalStarts),
      "mem.yaml: walls[0].segment[0]: -1e+308" + range);
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 1e308], size: [1, 1]}}\n" + kMinimalStarts),
            "mem.yaml: walls[0].box.center[1]: 1e+308" + range);
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, box: {center: [0, 0], size: [1, 5000]}}\n" + kMinimalStarts),
            "mem.yaml: walls[0].box.size[1]: 5000 is longer than the world's coordinate range +-1000 m allows");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, 1, 0], thickness: 1e300}\n" + kMinimalStarts),
            "mem.yaml: walls[0].thickness: 1e+300 is longer than the world's coordinate range +-1000 m allows");
  // End points in range, but half the thickness beyond the end reaches out of it.
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: w, segment: [0, 0, 1000, 0], thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[0]: reaches (1000.05, -0.05), outside the world's coordinate range +-1000 m");
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [1e300, 1e300, 0.0]}\n"),
            "mem.yaml: starts[0].pose[0]: 1e+300" + range);
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "regions:\n  - {name: r, box: {min: [-2000, 0], max: [1, 1]}}\n"),
            "mem.yaml: regions[0].box.min[0]: -2000" + range);
  EXPECT_EQ(errorOf(kMinimalHead + kMinimalStarts + "regions:\n  - {name: r, polygon: [[0, 0], [1, 0], [0, 1001]]}\n"),
            "mem.yaml: regions[0].polygon[2][1]: 1001" + range);
  // The edge of the range is still inside it, and a yaw is an angle, not a coordinate.
  EXPECT_EQ(errorOf(std::string("name: t\nwalls:\n  - {name: w, box: {center: [999.5, -999.5], size: [1, 1]}}\n") +
                    "starts:\n  - {name: s, pose: [0, 0, 2000.0]}\n"),
            "");
}

TEST(World, RejectsAStartWhoseFootprintOverlapsAWall)
{
  // The wall covers y in [-0.05, 0.05] for x in [-0.05, 1.05]; the footprint reaches 0.155 m to
  // either side of the pose, 0.077 m ahead and 0.205 m behind.
  const std::string overlaps =
      "the robot's footprint there (x from -0.205 to 0.077 m, y within +-0.155 m of the pose) "
      "overlaps wall 'w'";
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [0.5, 0.2, 0.0]}\n"),
            "mem.yaml: starts[0].pose: " + overlaps);
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [1.2, 0.0, 0.0]}\n"),  // the rear overhangs
            "mem.yaml: starts[0].pose: " + overlaps);
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [0.5, 0.25, 1.5707963267948966]}\n"),
            "mem.yaml: starts[0].pose: " + overlaps);  // facing north, the rear reaches down to y = 0.045
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [0.5, 0.21, 0.0]}\n"), "");
  EXPECT_EQ(errorOf(kMinimalHead + "starts:\n  - {name: s, pose: [0.5, 0.26, 1.5707963267948966]}\n"), "");
}

TEST(World, LoadsCirclesBesideTheWalls)
{
  const World w = loadWorld(kFixtures + "/circles.yaml");
  ASSERT_EQ(w.walls.size(), 4U);
  EXPECT_EQ(w.walls[1].name, "north");  // the rectangles keep their order without the circles
  ASSERT_EQ(w.circles.size(), 3U);
  EXPECT_EQ(w.circles[0].name, "pillar_west");
  EXPECT_EQ(w.circles[0].center.x, 1.0);
  EXPECT_EQ(w.circles[0].center.y, 1.5);
  EXPECT_EQ(w.circles[0].radius, 0.15);
  EXPECT_EQ(w.circles[1].name, "pillar_east");
  EXPECT_EQ(w.circles[1].radius, 0.25);
  EXPECT_EQ(w.circles[2].name, "bin");  // written in block style
  EXPECT_EQ(w.circles[2].center.x, 3.6);
  EXPECT_TRUE(w.circles[1].contains(3.2, 1.6));
  EXPECT_FALSE(w.circles[1].contains(3.2, 1.7));
}

TEST(World, CircleOverlapsARectangleOnlyWhenTheInteriorsDo)
{
  Wall square;  // [-1, 1]^2
  square.center = { 0.0, 0.0 };
  square.size = { 2.0, 2.0 };
  // Off a corner the distance is to the corner: sqrt(0.5) = 0.7071 from (1.5, 1.5).
  EXPECT_FALSE((Circle{ "c", { 1.5, 1.5 }, 0.7 }.overlaps(square)));
  EXPECT_TRUE((Circle{ "c", { 1.5, 1.5 }, 0.71 }.overlaps(square)));
  // Touching a side is not overlapping; reaching past it is.
  EXPECT_FALSE((Circle{ "c", { 2.0, 0.0 }, 1.0 }.overlaps(square)));
  EXPECT_TRUE((Circle{ "c", { 2.0, 0.0 }, 1.001 }.overlaps(square)));
  EXPECT_TRUE((Circle{ "c", { 0.2, -0.3 }, 0.01 }.overlaps(square)));  // inside
  // Turned by 45 degrees the square's corner points along +x, to x = sqrt(2).
  square.yaw = M_PI / 4;
  EXPECT_TRUE((Circle{ "c", { 2.0, 0.0 }, 0.6 }.overlaps(square)));
  EXPECT_FALSE((Circle{ "c", { 2.0, 0.0 }, 0.58 }.overlaps(square)));
}

TEST(World, RejectsBadCircles)
{
  const std::string head = kMinimalHead + "  - {name: p, circle: ";
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: 0}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.radius: must be > 0");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: -0.2}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.radius: must be > 0");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: .inf}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.radius: must be finite");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: big}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.radius: must be a number, got 'big'");
  EXPECT_EQ(errorOf(head + "{center: [3, 3]}}\n" + kMinimalStarts), "mem.yaml: walls[1].circle.radius: missing");
  EXPECT_EQ(errorOf(head + "{radius: 1}}\n" + kMinimalStarts), "mem.yaml: walls[1].circle.center: missing");
  EXPECT_EQ(errorOf(head + "{center: [3], radius: 1}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.center: must be a list of 2 numbers");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: 1, height: 2}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.height: unknown key");
  EXPECT_EQ(errorOf(head + "[3, 3, 1]}\n" + kMinimalStarts), "mem.yaml: walls[1].circle: must be a mapping");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: 1}, box: {center: [0, 0], size: [1, 1]}}\n" + kMinimalStarts),
            "mem.yaml: walls[1]: needs exactly one of 'segment', 'box' or 'circle'");
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: 1}, thickness: 0.1}\n" + kMinimalStarts),
            "mem.yaml: walls[1].thickness: only allowed with 'segment'");
  EXPECT_EQ(errorOf(kMinimalHead + "  - {circle: {center: [3, 3], radius: 1}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].name: missing");
  // Names are unique across rectangles and circles, named at the later entry in file order.
  EXPECT_EQ(errorOf(kMinimalHead + "  - {name: w, circle: {center: [3, 3], radius: 1}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].name: duplicate name 'w'");
  EXPECT_EQ(errorOf("name: t\nwalls:\n  - {name: p, circle: {center: [3, 3], radius: 1}}\n"
                    "  - {name: q, circle: {center: [6, 3], radius: 1}}\n"
                    "  - {name: p, segment: [0, 0, 1, 0], thickness: 0.1}\n" +
                    kMinimalStarts),
            "mem.yaml: walls[2].name: duplicate name 'p'");
}

TEST(World, RejectsCirclesOutsideTheRange)
{
  const std::string range = "outside the world's coordinate range +-1000 m";
  const std::string head = kMinimalHead + "  - {name: p, circle: ";
  EXPECT_EQ(errorOf(head + "{center: [2000, 3], radius: 1}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.center[0]: 2000 is " + range);
  EXPECT_EQ(errorOf(head + "{center: [3, 3], radius: 3000}}\n" + kMinimalStarts),
            "mem.yaml: walls[1].circle.radius: 3000 is longer than the world's coordinate range +-1000 m allows");
  // The centre in range, the rim beyond it.
  EXPECT_EQ(errorOf(head + "{center: [-999.9, 3], radius: 0.2}}\n" + kMinimalStarts),
            "mem.yaml: walls[1]: reaches (-1000.1, 3), " + range);
  EXPECT_EQ(errorOf(head + "{center: [3, 999.5], radius: 0.5}}\n" + kMinimalStarts), "");  // the rim on the edge
  EXPECT_EQ(errorOf(head + "{center: [3, 999.5], radius: 0.6}}\n" + kMinimalStarts),
            "mem.yaml: walls[1]: reaches (3, 1000.1), " + range);
}

TEST(World, RejectsAStartInsideOrTouchingACircle)
{
  // A pillar of radius 0.3 at (0.5, 1.6); the minimal start is at (0.5, 1.0) facing +x.
  const std::string pillar = "  - {name: pillar, circle: {center: [0.5, 1.6], radius: 0.3}}\n";
  EXPECT_EQ(errorOf(kMinimalHead + pillar + "starts:\n  - {name: s, pose: [0.5, 1.7, 0.0]}\n"),
            "mem.yaml: starts[0].pose: lies inside wall 'pillar'");
  // The footprint reaches y = 1.155, the pillar down to 1.3: clear; 0.15 m higher it is not.
  EXPECT_EQ(errorOf(kMinimalHead + pillar + kMinimalStarts), "");
  EXPECT_EQ(errorOf(kMinimalHead + pillar + "starts:\n  - {name: s, pose: [0.5, 1.15, 0.0]}\n"),
            "mem.yaml: starts[0].pose: the robot's footprint there (x from -0.205 to 0.077 m, y within +-0.155 m of "
            "the pose) overlaps wall 'pillar'");
  // Off the footprint's front-left corner (0.577, 1.155), 0.07 m out along both axes: 0.099 m from it.
  const auto bin = [](const std::string& radius) {
    return kMinimalHead + "  - {name: bin, circle: {center: [0.647, 1.225], radius: " + radius + "}}\n" +
           kMinimalStarts;
  };
  EXPECT_EQ(errorOf(bin("0.098")), "");  // its bounding square overlaps the footprint, the circle does not
  EXPECT_NE(errorOf(bin("0.1")).find("overlaps wall 'bin'"), std::string::npos);
}

TEST(World, CirclesSurviveTheWriterExactly)
{
  World w = parseWorld(kMinimalHead + kMinimalStarts, "mem.yaml");
  w.circles.push_back({ "third", { 1.0 / 3.0, 2.0 + 0.1 + 0.2 }, 0.1 + 0.2 });
  w.circles.push_back({ "needs \"quotes\": yes", { -7.123456789012345, 1e-7 }, 1.0 / 7.0 });
  const std::string yaml = worldToYaml(w);
  const World back = parseWorld(yaml, "back.yaml");
  ASSERT_EQ(back.walls.size(), 1U);
  ASSERT_EQ(back.circles.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i)
  {
    EXPECT_EQ(back.circles[i].name, w.circles[i].name);
    EXPECT_EQ(back.circles[i].center.x, w.circles[i].center.x);
    EXPECT_EQ(back.circles[i].center.y, w.circles[i].center.y);
    EXPECT_EQ(back.circles[i].radius, w.circles[i].radius);
  }
  EXPECT_EQ(worldToYaml(back), yaml);
  // The fixture too: rectangles first, then circles, read back the same.
  const World fixture = loadWorld(kFixtures + "/circles.yaml");
  const World again = parseWorld(worldToYaml(fixture), "again.yaml");
  ASSERT_EQ(again.circles.size(), fixture.circles.size());
  EXPECT_EQ(again.circles[2].name, "bin");
  EXPECT_EQ(again.circles[2].radius, 0.1);
  EXPECT_EQ(worldToYaml(again), worldToYaml(fixture));
}

class WorldFile : public test::ScratchDirTest
{
protected:
  std::string write(const std::string& name, const std::string& content)
  {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

  static std::string loadError(const std::string& path)
  {
    try
    {
      loadWorld(path);
    }
    catch (const WorldError& e)
    {
      return e.what();
    }
    return "";
  }
};

TEST_F(WorldFile, ADirectoryOrBinaryFileIsNamedAsSuch)
{
  EXPECT_EQ(loadError(dir_.string()), dir_.string() + ": (file): is a directory, not a world file");
  const std::string elf = write("elf.yaml", std::string("\x7f"
                                                        "ELF\x02\x01\x01\0\0\0",
                                                        10));
  EXPECT_EQ(loadError(elf), elf + ": (file): is binary (a NUL byte at offset 7), not a YAML world");
  const std::string utf32 = write("utf32.yaml", std::string("\xff\xfe\0\0", 4));
  EXPECT_EQ(loadError(utf32), utf32 + ": (file): is binary (a NUL byte at offset 2), not a YAML world");
  EXPECT_EQ(errorOf(std::string("name: t\0", 8)),
            "mem.yaml: (document): is binary (a NUL byte at offset 7), not a YAML world");
  EXPECT_EQ(loadError(write("empty.yaml", "")), dir_.string() + "/empty.yaml: (document): is empty");
}

TEST_F(WorldFile, AFileLargerThanTheLimitIsRejectedBeforeParsing)
{
  // Valid YAML of the limit plus one byte: a comment after a minimal world.
  const std::string world = kMinimalHead + kMinimalStarts;
  const std::string at_limit = world + "#" + std::string(kMaxWorldFileBytes - world.size() - 2, 'x') + "\n";
  ASSERT_EQ(at_limit.size(), kMaxWorldFileBytes);
  EXPECT_EQ(loadError(write("limit.yaml", at_limit)), "");
  const std::string big = write("big.yaml", at_limit + "\n");
  EXPECT_EQ(loadError(big), big + ": (file): is 1048577 bytes; a world file may hold at most 1048576 bytes");
  EXPECT_EQ(errorOf(at_limit + "\n"), "mem.yaml: (document): is 1048577 bytes; a world may hold at most 1048576 bytes");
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

// scripts/convert_world.py on fixtures of its own: an SDF world (test/fixtures/convert: box walls,
// a cylinder, an included model with a nested model, a tilted part, a mesh, parts above the robot
// and the scan plane) and an occupancy grid written here; and input it cannot read, which must give
// exit status 2 and a message naming the file and the element.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <string>

#include "scratch_dir.hpp"
#include "wallfollow_rl/world.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
namespace fs = std::filesystem;

const std::string kScript = std::string(WALLFOLLOW_SCRIPTS_DIR) + "/convert_world.py";
const std::string kFixtures = std::string(WALLFOLLOW_FIXTURES_DIR) + "/convert";
constexpr double kTol = 1e-6;  // m, rad: the file's numbers have 6 (yaw 9) decimals

class ConvertWorld : public test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell("/usr/bin/python3 " + kScript + " " + args + " > " + (dir_ / "stdout.txt").string() + " 2> " +
                 (dir_ / "stderr.txt").string());
  }
  std::string out() const
  {
    return readFile(dir_ / "stdout.txt");
  }
  std::string err() const
  {
    return readFile(dir_ / "stderr.txt");
  }
  std::string sdf(const std::string& world, const std::string& extra = "")
  {
    return "sdf " + world + " --model-path " + kFixtures + "/models --name room --out " + (dir_ / "room.yaml").string() +
           " --min-starts 1 " + extra;
  }
};

std::map<std::string, YAML::Node> wallsByName(const YAML::Node& world)
{
  std::map<std::string, YAML::Node> walls;
  for (const YAML::Node& w : world["walls"])
    walls[w["name"].as<std::string>()] = w;
  return walls;
}

TEST_F(ConvertWorld, SdfKeepsBoxesAndCylindersTheRobotMeetsAndReportsTheRest)
{
  ASSERT_EQ(run(sdf(kFixtures + "/room.world")), 0) << err();
  const YAML::Node world = YAML::LoadFile((dir_ / "room.yaml").string());
  const auto walls = wallsByName(world);
  ASSERT_EQ(walls.size(), 6U) << out();
  // Link pose (z 1) under the model pose (2, 2): the south wall's centre.
  const YAML::Node south = walls.at("room/walls/south")["box"];
  EXPECT_NEAR(south["center"][0].as<double>(), 2.0, kTol);
  EXPECT_NEAR(south["center"][1].as<double>(), -0.05, kTol);
  EXPECT_NEAR(south["size"][0].as<double>(), 4.2, kTol);
  EXPECT_NEAR(south["size"][1].as<double>(), 0.1, kTol);
  const YAML::Node pillar = walls.at("pillar/link/c")["circle"];
  EXPECT_NEAR(pillar["center"][0].as<double>(), 1.0, kTol);
  EXPECT_NEAR(pillar["center"][1].as<double>(), 1.0, kTol);
  EXPECT_NEAR(pillar["radius"].as<double>(), 0.15, kTol);
  // include (3, 1, yaw pi/2; it overrides the model's own pose) o nested model (0.2, 0) o link
  // (0, 0.1) o collision (yaw 0.5): (3, 1) + R(pi/2) (0.2, 0.1) = (2.9, 1.2), yaw pi/2 + 0.5.
  const YAML::Node panel = walls.at("shelf1/side/link/panel")["box"];
  EXPECT_NEAR(panel["center"][0].as<double>(), 2.9, kTol);
  EXPECT_NEAR(panel["center"][1].as<double>(), 1.2, kTol);
  EXPECT_NEAR(panel["yaw"].as<double>(), M_PI / 2 + 0.5, 1e-9);
  for (const char* dropped : { "board/link/c", "statue/link/c", "shelf1/top/board", "pillar/link/lamp_shade" })
  {
    EXPECT_EQ(walls.count(dropped), 0U) << dropped;
    EXPECT_NE(out().find(dropped), std::string::npos) << dropped << " not reported:\n" << out();
  }
  EXPECT_NE(out().find("tilted box"), std::string::npos) << out();
  EXPECT_NE(out().find("mesh geometry"), std::string::npos) << out();
  EXPECT_GE(world["starts"].size(), 6U);
  // The package's own reader takes the file, the pillar as a round wall, and every start passes
  // the shipped worlds' start checks.
  const World w = loadWorld((dir_ / "room.yaml").string());
  EXPECT_EQ(w.walls.size(), 5U);
  ASSERT_EQ(w.circles.size(), 1U);
  world_checks::checkStarts(w);
}

TEST_F(ConvertWorld, TheSameInputGivesTheSameFile)
{
  ASSERT_EQ(run(sdf(kFixtures + "/room.world")), 0) << err();
  const std::string first = readFile(dir_ / "room.yaml");
  ASSERT_EQ(run(sdf(kFixtures + "/room.world")), 0) << err();
  EXPECT_EQ(readFile(dir_ / "room.yaml"), first);
}

// A 6 x 6 m room of 0.1 m cells: a one-cell border and a 0.4 m block; the border is four
// rectangles by row runs, the block one. The starts pass the package's own start checks.
TEST_F(ConvertWorld, GridMergesOccupiedCellsIntoRectanglesAndPlacesValidStarts)
{
  constexpr int kCells = 60;
  std::string pixels(kCells * kCells, char(254));
  for (int r = 0; r < kCells; ++r)
    for (int c = 0; c < kCells; ++c)
      if (r == 0 || c == 0 || r == kCells - 1 || c == kCells - 1 || (r >= 10 && r < 14 && c >= 10 && c < 14))
        pixels[r * kCells + c] = char(0);
  writeFile(dir_ / "room.pgm", "P5\n# fixture\n60 60\n255\n" + pixels);
  writeFile(dir_ / "room_map.yaml", "image: room.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ASSERT_EQ(run("grid " + (dir_ / "room_map.yaml").string() + " --name grid_room --out " +
                (dir_ / "grid_room.yaml").string()),
            0)
      << err();
  const World w = loadWorld((dir_ / "grid_room.yaml").string());
  ASSERT_EQ(w.walls.size(), 5U);
  bool block = false;
  for (const Wall& wall : w.walls)
  {
    // Rows 10-13 from the top of 60 are y 4.6..5.0 above the origin's lower-left corner (y = 2).
    if (std::abs(wall.size.x - 0.4) < kTol && std::abs(wall.size.y - 0.4) < kTol)
    {
      block = true;
      EXPECT_NEAR(wall.center.x, -1.0 + 1.2, kTol);
      EXPECT_NEAR(wall.center.y, 2.0 + 4.8, kTol);
    }
  }
  EXPECT_TRUE(block);
  EXPECT_GE(w.starts.size(), 6U);
  world_checks::checkStarts(w);
}

TEST_F(ConvertWorld, InputItCannotReadIsNamed)
{
  const std::string missing = (dir_ / "nothing.world").string();
  EXPECT_EQ(run(sdf(missing)), 2);
  EXPECT_NE(err().find(missing + ": no such file"), std::string::npos) << err();

  writeFile(dir_ / "broken.world", "<sdf><world><model name='a'></world></sdf>");
  EXPECT_EQ(run(sdf((dir_ / "broken.world").string())), 2);
  EXPECT_NE(err().find("broken.world: not XML"), std::string::npos) << err();

  writeFile(dir_ / "unknown.world", "<sdf><world><include><uri>model://no_such_model</uri></include></world></sdf>");
  EXPECT_EQ(run(sdf((dir_ / "unknown.world").string())), 2);
  EXPECT_NE(err().find("model://no_such_model not found in the model path"), std::string::npos) << err();

  writeFile(dir_ / "pose.world", "<sdf><world><model name='m'><pose>1 2 3</pose></model></world></sdf>");
  EXPECT_EQ(run(sdf((dir_ / "pose.world").string())), 2);
  EXPECT_NE(err().find("pose.world: model 'm': <pose> '1 2 3' is not 6 finite numbers"), std::string::npos) << err();

  writeFile(dir_ / "map.yaml", "image: none.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  EXPECT_EQ(run("grid " + (dir_ / "map.yaml").string() + " --name m --out " + (dir_ / "m.yaml").string()), 2);
  EXPECT_NE(err().find("map.yaml: resolution: must be a number > 0"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(dir_ / "m.yaml"));
}

}  // namespace
}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/world_generator.hpp"
#include "wallfollow_rl/world_list.hpp"
#include "wallfollow_rl/world_tiling.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kWorlds = WORLDS_DIR;
constexpr double kRange = 3.5;  // m, the LDS-01's range_max

std::vector<std::pair<std::string, World>> someWorlds()
{
  return { { "paper", loadWorld(kWorlds + "/paper.yaml") },
           { "gen:5", generateWorld(5) },
           { "gen:6", generateWorld(6) },
           { "u_turn", loadWorld(kWorlds + "/u_turn.yaml") },
           { "gen:7", generateWorld(7) } };
}

TEST(WorldTiling, KeepsEveryPartRenamedAndDropsLaps)
{
  const auto parts = someWorlds();
  TilingConfig config;
  config.name = "mix";
  const World tiled = tileWorlds(parts, config);
  EXPECT_EQ(tiled.name, "mix");
  std::size_t walls = 0;
  std::size_t starts = 0;
  for (const auto& p : parts)
  {
    walls += p.second.walls.size();
    starts += p.second.starts.size();
  }
  EXPECT_EQ(tiled.walls.size(), walls);
  EXPECT_EQ(tiled.starts.size(), starts);
  EXPECT_EQ(tiled.walls.front().name, "0_" + parts[0].second.walls.front().name);
  EXPECT_EQ(tiled.starts.back().name, "4_" + parts[4].second.starts.back().name);
  EXPECT_TRUE(tiled.lap.empty());
  EXPECT_FALSE(tiled.task.has_value());
  EXPECT_NE(tiled.description.find("gen:6"), std::string::npos);
}

// Every start sees exactly what it saw in its own world: the parts are only moved, and too far
// apart for a beam of 3.5 m to reach a neighbour.
TEST(WorldTiling, EveryStartScansAsInItsOwnWorld)
{
  const auto parts = someWorlds();
  const World tiled = tileWorlds(parts);
  const RayCaster whole(tiled, BeamLayout());
  std::size_t index = 0;
  for (const auto& p : parts)
  {
    const RayCaster alone(p.second, BeamLayout());
    for (const Start& s : p.second.starts)
    {
      const Start& moved = tiled.starts[index++];
      std::vector<double> a;
      std::vector<double> b;
      alone.cast(s.pose, kRange, a);
      whole.cast(moved.pose, kRange, b);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i)
      {
        // Beyond the range a hit is no return (the LDS model's rule), whatever the caster reports.
        if (a[i] > kRange)
          EXPECT_GT(b[i], kRange) << moved.name << " beam " << i << " reads " << b[i];
        else
          EXPECT_NEAR(a[i], b[i], 1e-9) << moved.name << " beam " << i;
      }
    }
  }
}

TEST(WorldTiling, PartsDoNotOverlapAndAreAGapApart)
{
  const auto parts = someWorlds();
  TilingConfig config;
  config.gap = 4.0;
  const World tiled = tileWorlds(parts, config);
  // Walls of different parts never come within the gap of each other (checked on corners).
  for (const Wall& a : tiled.walls)
    for (const Wall& b : tiled.walls)
    {
      if (a.name.substr(0, a.name.find('_')) == b.name.substr(0, b.name.find('_')))
        continue;
      for (const Vec2& ca : a.corners())
        for (const Vec2& cb : b.corners())
          ASSERT_GE(std::hypot(ca.x - cb.x, ca.y - cb.y), config.gap - 1e-9) << a.name << " " << b.name;
    }
}

TEST(WorldTiling, RejectsNoWorldsAndABadGap)
{
  EXPECT_THROW(tileWorlds({}), std::invalid_argument);
  TilingConfig config;
  config.gap = 0.0;
  EXPECT_THROW(tileWorlds(someWorlds(), config), std::invalid_argument);
  config.gap = std::nan("");
  EXPECT_THROW(tileWorlds(someWorlds(), config), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

namespace wallfollow_rl
{
namespace
{
// worlds/training.yaml, the package default's training world, is what tile_worlds writes for this
// list (worlds/README.md): a change to the generator or a family changes the file, and this says so.
TEST(WorldTiling, TheShippedTrainingWorldIsTheTiledList)
{
  std::string list = "paper,gen:1000-1011";
  for (const char* family : { "polygon", "pillars", "clutter", "furniture", "floorplan", "curved" })
    list += std::string(",") + family + ":1000-1007";
  TilingConfig config;
  config.name = "training";
  const World tiled = tileWorlds(loadWorldList(list, kWorlds), config);
  const World shipped = loadWorld(kWorlds + "/training.yaml");
  EXPECT_EQ(worldToYaml(tiled), worldToYaml(shipped));
}
}  // namespace
}  // namespace wallfollow_rl

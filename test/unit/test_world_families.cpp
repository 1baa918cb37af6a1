// The world families (world_families.hpp): a family and a seed name one world, every family's
// starts pass the checks of the shipped worlds over many seeds, the PD laps the rooms that have a
// lap, bad configs name their field, polygon rooms keep their angles, clutter has gaps narrower
// than the robot, and the world lists take FAMILY:A-B and families:A-B.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/world_families.hpp"
#include "wallfollow_rl/world_generator.hpp"
#include "wallfollow_rl/world_list.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr int kSeeds = 50;
constexpr double kRobotWidth = 0.31;  // m: a gap narrower than this is followed round as wall
const WorldFamily kFamilies[] = { WorldFamily::polygon,   WorldFamily::pillars,   WorldFamily::clutter,
                                  WorldFamily::furniture, WorldFamily::floorplan, WorldFamily::curved };

TEST(WorldFamilies, NamesRoundTrip)
{
  ASSERT_EQ(worldFamilyNames().size(), 6U);
  for (const WorldFamily f : kFamilies)
    EXPECT_EQ(worldFamilyFromName(worldFamilyName(f)), f);
  try
  {
    worldFamilyFromName("castle");
    FAIL() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("castle"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("furniture"), std::string::npos);
  }
}

TEST(WorldFamilies, SameSeedSameWorldAndFamiliesDiffer)
{
  std::set<std::string> texts;
  for (const WorldFamily f : kFamilies)
  {
    for (const std::uint64_t seed : { 0ULL, 1ULL, 4242ULL })
    {
      const World w = generateFamilyWorld(f, seed);
      EXPECT_EQ(w.name, worldFamilyName(f) + "_" + std::to_string(seed));
      const std::string yaml = worldToYaml(w);
      EXPECT_EQ(yaml, worldToYaml(generateFamilyWorld(f, seed)));
      texts.insert(yaml.substr(yaml.find('\n')));  // without the name line
    }
  }
  EXPECT_EQ(texts.size(), 6U * 3U);
}

// Every start: the whole footprint 0.15 m clear of every wall and circle, 0.5 m from a wall on the
// robot's right (also 0.1 m ahead and behind, with circles counted), and the shipped worlds'
// checks (ray caster and simulator, which see the walls).
TEST(WorldFamilies, EveryFamilysStartsPassTheStartChecks)
{
  const WorldFamiliesConfig config;
  for (const WorldFamily f : kFamilies)
  {
    std::size_t circles = 0, laps = 0;
    for (std::uint64_t seed = 9000; seed < 9000 + kSeeds; ++seed)
    {
      const World w = generateFamilyWorld(f, seed, config);
      SCOPED_TRACE(w.name);
      ASSERT_GE(w.starts.size(), static_cast<std::size_t>(config.room.starts_min));
      ASSERT_LE(w.starts.size(), static_cast<std::size_t>(config.room.starts_max));
      world_checks::checkStarts(w);
      std::set<std::string> names;
      for (const Wall& wall : w.walls)
        EXPECT_TRUE(names.insert(wall.name).second) << wall.name;
      for (const Circle& c : w.circles)
      {
        EXPECT_TRUE(names.insert(c.name).second) << c.name;
        EXPECT_GT(c.radius, 0.0);
      }
      for (const Start& s : w.starts)
      {
        EXPECT_GE(footprintClearance(w, s.pose), config.room.start_clearance - 1e-9) << s.name;
        for (const double d : { -0.1, 0.0, 0.1 })
        {
          const Vec2 p{ s.pose.x + d * std::cos(s.pose.yaw), s.pose.y + d * std::sin(s.pose.yaw) };
          EXPECT_NEAR(rayToShapes(w, p, s.pose.yaw - M_PI / 2, 100.0), config.room.wall_distance, 1e-9) << s.name;
        }
      }
      for (const std::string& cp : w.lap)
        EXPECT_NE(w.findRegion(cp), nullptr) << cp;
      circles += w.circles.size();
      laps += w.lap.empty() ? 0 : 1;
    }
    std::cout << "[          ] " << worldFamilyName(f) << ": " << circles << " circles, " << laps << " of " << kSeeds
              << " worlds with a lap\n";
    if (f == WorldFamily::polygon)
    {
      EXPECT_EQ(laps, static_cast<std::size_t>(kSeeds));
    }
    if (f == WorldFamily::curved)  // a lap wherever two straight edges hold no stub
    {
      EXPECT_GE(laps, static_cast<std::size_t>(kSeeds * 3 / 4));
    }
    if (f == WorldFamily::pillars || f == WorldFamily::clutter || f == WorldFamily::furniture)
    {
      EXPECT_GT(circles, 0U);
    }
  }
}

// The room's corners from its walls wall1..wallN: the inner faces of consecutive walls meet at
// the corners, so the turn between their directions gives the interior angle.
TEST(WorldFamilies, PolygonRoomsKeepTheirInteriorAngles)
{
  const PolygonFamilyConfig c;
  int reflex = 0, corners = 0;
  for (std::uint64_t seed = 9000; seed < 9000 + kSeeds; ++seed)
  {
    const World w = generateFamilyWorld(WorldFamily::polygon, seed);
    ASSERT_GE(w.walls.size(), 5U);
    for (std::size_t i = 0; i < w.walls.size(); ++i)
    {
      const Wall& a = w.walls[i];
      const Wall& b = w.walls[(i + 1) % w.walls.size()];
      ASSERT_EQ(a.name, "wall" + std::to_string(i + 1));
      const double turn = std::remainder(b.yaw - a.yaw, 2.0 * M_PI) * 180.0 / M_PI;
      const double angle = 180.0 - turn;
      if (angle < 180.0)
      {
        EXPECT_GE(angle, c.convex_angle_min - 1e-9) << w.name << " corner " << i;
        EXPECT_LE(angle, c.convex_angle_max + 1e-9) << w.name << " corner " << i;
      }
      else
      {
        EXPECT_GE(angle, c.reflex_angle_min - 1e-9) << w.name << " corner " << i;
        EXPECT_LE(angle, c.reflex_angle_max + 1e-9) << w.name << " corner " << i;
        ++reflex;
      }
      ++corners;
    }
  }
  std::cout << "[          ] " << reflex << " reflex corners of " << corners << "\n";
  EXPECT_GT(reflex, 0);
}

// The gap from an obstacle to everything else, seen along 720 beams from its centre: an upper
// bound of the true gap (the beams may miss the nearest point by a little).
double gapAround(const World& w, const Vec2& centre, const std::function<double(double)>& own_extent_along,
                 const std::string& name)
{
  World others = w;
  others.walls.clear();
  others.circles.clear();
  for (const Wall& wall : w.walls)
    if (wall.name != name)
      others.walls.push_back(wall);
  for (const Circle& c : w.circles)
    if (c.name != name)
      others.circles.push_back(c);
  double gap = INFINITY;
  for (int k = 0; k < 720; ++k)
  {
    const double yaw = k * M_PI / 360.0;
    gap = std::min(gap, rayToShapes(others, centre, yaw, 100.0) - own_extent_along(yaw));
  }
  return gap;
}

TEST(WorldFamilies, ClutterHasGapsNarrowerThanTheRobot)
{
  const ClutterFamilyConfig c;
  for (std::uint64_t seed = 9000; seed < 9000 + kSeeds; ++seed)
  {
    const World w = generateFamilyWorld(WorldFamily::clutter, seed);
    int narrow = 0;
    for (const Circle& circle : w.circles)
    {
      const double gap = gapAround(
          w, circle.center, [&circle](double) { return circle.radius; }, circle.name);
      EXPECT_GT(gap, 0.0) << w.name << " " << circle.name;
      EXPECT_GE(2.0 * circle.radius, c.size_min - 1e-9);
      EXPECT_LE(2.0 * circle.radius, c.size_max + 1e-9);
      narrow += gap < kRobotWidth ? 1 : 0;
    }
    for (const Wall& wall : w.walls)
    {
      if (wall.name.rfind("obstacle", 0) != 0)
        continue;
      const Wall& own = wall;
      // Centre to the box's own boundary along yaw.
      auto extent = [&own](double yaw) {
        const double u = std::abs(std::cos(yaw - own.yaw));
        const double v = std::abs(std::sin(yaw - own.yaw));
        return std::min(u > 1e-12 ? 0.5 * own.size.x / u : INFINITY, v > 1e-12 ? 0.5 * own.size.y / v : INFINITY);
      };
      const double gap = gapAround(w, wall.center, extent, wall.name);
      EXPECT_GT(gap, 0.0) << w.name << " " << wall.name;
      narrow += gap < kRobotWidth ? 1 : 0;
    }
    EXPECT_GE(narrow, 2) << w.name << ": a cluster has at least two obstacles in narrow gaps";
  }
}

TEST(WorldFamilies, PillarsAndFurnitureKeepTheirSizes)
{
  const WorldFamiliesConfig c;
  int shelves = 0;
  for (std::uint64_t seed = 9000; seed < 9000 + kSeeds; ++seed)
  {
    for (const Circle& p : generateFamilyWorld(WorldFamily::pillars, seed).circles)
    {
      EXPECT_GE(2.0 * p.radius, c.pillars.size_min - 1e-9);
      EXPECT_LE(2.0 * p.radius, c.pillars.size_max + 1e-9);
    }
    const World f = generateFamilyWorld(WorldFamily::furniture, seed);
    for (const Wall& wall : f.walls)
    {
      if (wall.name.rfind("shelf", 0) != 0)
        continue;
      ++shelves;
      // Its back stands off the wall: not touching any room wall.
      World room = f;
      room.walls.clear();
      room.circles.clear();
      for (const Wall& other : f.walls)
        if (other.name.rfind("wall", 0) == 0)
          room.walls.push_back(other);
      const double back = rayToShapes(room, wall.center, wall.yaw - M_PI / 2, 100.0) - 0.5 * wall.size.y;
      EXPECT_GE(back, c.furniture.shelf_wall_gap_min - 1e-9) << f.name << " " << wall.name;
      EXPECT_LE(back, c.furniture.shelf_wall_gap_max + 1e-9) << f.name << " " << wall.name;
    }
  }
  EXPECT_GE(shelves, kSeeds);  // one shelf in every world at least
}

TEST(WorldFamilies, FloorplanDoorwaysAreDoorWide)
{
  const FloorplanFamilyConfig c;
  for (std::uint64_t seed = 9000; seed < 9000 + kSeeds; ++seed)
  {
    const World w = generateFamilyWorld(WorldFamily::floorplan, seed);
    int doors = 0;
    // The two pieces of a partition face each other across the doorway, end to end.
    for (std::size_t i = 0; i + 1 < w.walls.size(); ++i)
    {
      const Wall& a = w.walls[i];
      const Wall& b = w.walls[i + 1];
      if (a.name.rfind("partition", 0) != 0 || b.name.rfind("partition", 0) != 0)
        continue;
      const double along_a = std::max(a.size.x, a.size.y);
      const double along_b = std::max(b.size.x, b.size.y);
      const double span = std::hypot(b.center.x - a.center.x, b.center.y - a.center.y);
      const double door = span - 0.5 * along_a - 0.5 * along_b;
      // partition<2k+1> and partition<2k+2> are the pieces of one partition.
      if (std::stoi(a.name.substr(9)) % 2 != 1)
        continue;
      EXPECT_GE(door, c.door_width_min - 1e-6) << w.name;
      EXPECT_LE(door, c.door_width_max + 1e-6) << w.name;
      ++doors;
    }
    EXPECT_GE(doors, 1) << w.name;
  }
}

// The PD baseline on exact ranges laps sampled worlds of the families with a lap: the 0.5 m path
// round the room exists and meets the checkpoints in lap order.
TEST(WorldFamilies, PdFollowerLapsSampledPolygonAndCurvedWorlds)
{
  for (const WorldFamily f : { WorldFamily::polygon, WorldFamily::curved })
  {
    int laps = 0, worlds = 0;
    for (std::uint64_t seed = 9000; seed < 9010; ++seed)
    {
      const World w = generateFamilyWorld(f, seed);
      if (w.lap.empty())
        continue;
      std::string why;
      const bool ok = world_checks::pdLaps(w, w.starts.front().pose, 6000, why);  // 600 s
      EXPECT_TRUE(ok) << w.name << ": " << why;
      laps += ok ? 1 : 0;
      ++worlds;
    }
    std::cout << "[          ] the PD lapped " << laps << " of " << worlds << " " << worldFamilyName(f) << " worlds\n";
  }
}

TEST(WorldFamilies, BadConfigsNameTheirField)
{
  auto expectError = [](const WorldFamiliesConfig& c, const std::string& field) {
    try
    {
      generateFamilyWorld(WorldFamily::polygon, 0, c);
      ADD_FAILURE() << "no error for " << field;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  WorldFamiliesConfig c;
  c.pillars.size_min = 0.5;
  expectError(c, "pillars.size_min");
  c = WorldFamiliesConfig();
  c.clutter.narrow_gap_max = 0.35;
  expectError(c, "clutter.narrow_gap_max");
  c = WorldFamiliesConfig();
  c.polygon.convex_angle_max = 190.0;
  expectError(c, "polygon.convex_angle_max");
  c = WorldFamiliesConfig();
  c.room.starts_min = 0;
  expectError(c, "room.starts_min");
  c = WorldFamiliesConfig();
  c.furniture.shelf_wall_gap_min = -0.1;
  expectError(c, "furniture.shelf_wall_gap_min");
  c = WorldFamiliesConfig();
  c.floorplan.door_width_min = 1.2;
  expectError(c, "floorplan.door_width_min");
  c = WorldFamiliesConfig();
  c.curved.bay_depth_max = 2.0;
  expectError(c, "curved.bay_depth_max");
  // A room too small for its features: no world, and the error says so.
  c = WorldFamiliesConfig();
  c.furniture.room_length_min = c.furniture.room_length_max = 1.0;
  c.furniture.room_width_min = c.furniture.room_width_max = 1.0;
  c.room.world_attempts = 2;
  EXPECT_THROW(generateFamilyWorld(WorldFamily::furniture, 0, c), std::runtime_error);
}

TEST(WorldFamilies, FootprintClearanceCountsCircles)
{
  World w;
  Circle c;
  c.name = "pillar";
  c.center = { 1.0, 0.0 };
  c.radius = 0.2;
  w.circles.push_back(c);
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, 0.0 }), 1.0 - 0.2 - 0.077, 1e-12);
  EXPECT_EQ(footprintClearance(w, { 1.0, 0.0, 0.0 }), 0.0);
  EXPECT_NEAR(footprintClearance(w, { 1.0, -0.5, M_PI / 2 }), 0.5 - 0.2 - 0.077, 1e-12);
  EXPECT_NEAR(rayToShapes(w, { 0.0, 0.0 }, 0.0, 100.0), 0.8, 1e-12);
  EXPECT_EQ(rayToShapes(w, { 0.0, 0.0 }, M_PI, 3.5), 3.5);
}

TEST(WorldLists, TakeFamiliesAndSeedRanges)
{
  const auto two = loadWorldList("polygon:3-4", "");
  ASSERT_EQ(two.size(), 2U);
  EXPECT_EQ(two[0].first, "polygon:3");
  EXPECT_EQ(two[1].first, "polygon:4");
  EXPECT_EQ(worldToYaml(two[1].second), worldToYaml(generateFamilyWorld(WorldFamily::polygon, 4)));
  const auto all = loadWorldList("families:5-6,gen:1", "");
  ASSERT_EQ(all.size(), 13U);
  EXPECT_EQ(all[0].first, "polygon:5");
  EXPECT_EQ(all[5].first, "curved:5");
  EXPECT_EQ(all[6].first, "polygon:6");
  EXPECT_EQ(all[12].first, "gen:1");
  EXPECT_THROW(loadWorldList("pillars:x", ""), std::invalid_argument);
  EXPECT_THROW(loadWorldList("pillars:5-3", ""), std::invalid_argument);
  EXPECT_THROW(loadWorldList("furniture:-1", ""), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

// The seeded world generator (world_generator.hpp) and the YAML writer (worldToYaml): a seed names
// one world, every generated world reads back unchanged and passes the checks of the shipped
// worlds (world_checks.hpp), and the PD baseline laps a sample of them without a collision.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/world_generator.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kWorlds = WORLDS_DIR;
constexpr int kSeeds = 200;
constexpr int kPdSeeds = 50;  // about 2 s; 1500 seeds pass too (worlds/README.md)

void expectSameWorld(const World& a, const World& b)
{
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i)
  {
    EXPECT_EQ(a.walls[i].name, b.walls[i].name);
    EXPECT_EQ(a.walls[i].center.x, b.walls[i].center.x);
    EXPECT_EQ(a.walls[i].center.y, b.walls[i].center.y);
    EXPECT_EQ(a.walls[i].size.x, b.walls[i].size.x);
    EXPECT_EQ(a.walls[i].size.y, b.walls[i].size.y);
    EXPECT_EQ(a.walls[i].yaw, b.walls[i].yaw);
  }
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (std::size_t i = 0; i < a.starts.size(); ++i)
  {
    EXPECT_EQ(a.starts[i].name, b.starts[i].name);
    EXPECT_EQ(a.starts[i].pose.x, b.starts[i].pose.x);
    EXPECT_EQ(a.starts[i].pose.y, b.starts[i].pose.y);
    EXPECT_EQ(a.starts[i].pose.yaw, b.starts[i].pose.yaw);
  }
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i)
  {
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    ASSERT_EQ(a.regions[i].polygon.size(), b.regions[i].polygon.size());
    for (std::size_t k = 0; k < a.regions[i].polygon.size(); ++k)
    {
      EXPECT_EQ(a.regions[i].polygon[k].x, b.regions[i].polygon[k].x);
      EXPECT_EQ(a.regions[i].polygon[k].y, b.regions[i].polygon[k].y);
    }
  }
  EXPECT_EQ(a.lap, b.lap);
  ASSERT_EQ(a.task.has_value(), b.task.has_value());
  if (a.task)
  {
    EXPECT_EQ(a.task->behaviour, b.task->behaviour);
    EXPECT_EQ(a.task->start, b.task->start);
    EXPECT_EQ(a.task->goal, b.task->goal);
    EXPECT_EQ(a.task->time_limit, b.task->time_limit);
  }
}

double castFrom(const RayCaster& ray, const Vec2& p, const Vec2& dir)
{
  std::vector<double> r;
  ray.cast({ p.x, p.y, std::atan2(dir.y, dir.x) }, 100.0, r);
  return r[0];
}

// Widths of the dead ends: for each wall named corridor*, the narrower of its two sides where a
// parallel wall faces it at the same distance along its whole free length, and the space between
// is closed at one end (the wall it hangs from) and open at the other (the mouth).
std::vector<double> deadEndWidths(const World& w)
{
  const RayCaster ray(w, BeamLayout{ 1, 0.0, 1.0 });
  std::vector<double> widths;
  for (const Wall& wall : w.walls)
  {
    if (wall.name.rfind("corridor", 0) != 0)
      continue;
    const bool along_x = wall.size.x > wall.size.y;
    const double yaw = along_x ? wall.yaw : wall.yaw + M_PI / 2;
    const double half_length = 0.5 * std::max(wall.size.x, wall.size.y);
    const double half_thickness = 0.5 * std::min(wall.size.x, wall.size.y);
    const Vec2 a{ std::cos(yaw), std::sin(yaw) };
    double narrowest = INFINITY;
    for (const double side : { -1.0, 1.0 })
    {
      const Vec2 n{ -side * a.y, side * a.x };
      auto faceAt = [&](double t) {
        return Vec2{ wall.center.x + n.x * (half_thickness + 1e-9) + a.x * t,
                     wall.center.y + n.y * (half_thickness + 1e-9) + a.y * t };
      };
      const double width = castFrom(ray, faceAt(0.0), n);
      const Vec2 mid{ faceAt(0.0).x + n.x * 0.5 * width, faceAt(0.0).y + n.y * 0.5 * width };
      const double forward = castFrom(ray, mid, a);
      const double backward = castFrom(ray, mid, { -a.x, -a.y });
      if (!(std::min(forward, backward) < half_length && std::max(forward, backward) > half_length))
        continue;
      // Across at 80 % of the free length towards either end: the same parallel wall.
      const double closed = forward < backward ? forward : -backward;
      const double open = forward < backward ? -half_length : half_length;
      bool parallel = true;
      for (const double t : { 0.8 * closed, 0.8 * open })
      {
        parallel = parallel && std::abs(castFrom(ray, faceAt(t), n) - width) < 1e-6;
      }
      if (parallel)
        narrowest = std::min(narrowest, width);
    }
    if (std::isfinite(narrowest))
      widths.push_back(narrowest);
  }
  return widths;
}

TEST(WorldGenerator, SameSeedSameWorld)
{
  for (const std::uint64_t seed : { 0ULL, 1ULL, 4242ULL })
  {
    EXPECT_EQ(worldToYaml(generateWorld(seed)), worldToYaml(generateWorld(seed)));
  }
}

TEST(WorldGenerator, DifferentSeedsDiffer)
{
  std::set<std::string> texts;
  for (std::uint64_t seed = 0; seed < 20; ++seed)
  {
    const World w = generateWorld(seed);
    EXPECT_EQ(w.name, "gen_" + std::to_string(seed));
    std::string yaml = worldToYaml(w);
    yaml.erase(0, yaml.find('\n'));  // the name line differs anyway
    texts.insert(yaml);
  }
  EXPECT_EQ(texts.size(), 20U);
}

TEST(WorldYamlWriter, ShippedWorldsRoundTrip)
{
  for (const std::string name : { "paper", "straight", "inside_corner", "outside_corner", "i_turn", "u_turn" })
  {
    SCOPED_TRACE(name);
    const World w = loadWorld(kWorlds + "/" + name + ".yaml");
    const std::string yaml = worldToYaml(w);
    const World back = parseWorld(yaml, name);
    expectSameWorld(w, back);
    EXPECT_EQ(worldToYaml(back), yaml);
  }
}

TEST(WorldYamlWriter, QuotesNamesAndDescriptions)
{
  World w = loadWorld(kWorlds + "/straight.yaml");
  w.name = "yes";  // a YAML 1.1 boolean unless quoted
  w.description = "a \"quoted\" back\\slash: and\na new line";
  const World back = parseWorld(worldToYaml(w), "quoted");
  EXPECT_EQ(back.name, "yes");
  EXPECT_EQ(back.description, w.description);
}

TEST(WorldGenerator, GeneratedWorldsReadBackAndPassTheShippedChecks)
{
  const WorldGeneratorConfig config;
  int corridors = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const World generated = generateWorld(seed, config);
    const std::string yaml = worldToYaml(generated);
    World w;
    ASSERT_NO_THROW(w = parseWorld(yaml, generated.name));
    expectSameWorld(generated, w);
    EXPECT_EQ(worldToYaml(w), yaml);
    world_checks::checkStarts(w);

    EXPECT_GE(w.starts.size(), static_cast<std::size_t>(config.starts_min));
    EXPECT_LE(w.starts.size(), static_cast<std::size_t>(config.starts_max));
    for (const Start& s : w.starts)
    {
      EXPECT_GE(footprintClearance(w, s.pose), config.start_clearance - 1e-9) << s.name;
    }
    ASSERT_GE(w.lap.size(), 2U);
    for (const std::string& cp : w.lap)
    {
      EXPECT_NE(w.findRegion(cp), nullptr) << cp;
    }
    EXPECT_GE(w.walls.size(), 4U + 3U);  // the room and at least three features
    const std::vector<double> widths = deadEndWidths(w);
    ASSERT_FALSE(widths.empty());  // at least one dead end, 0.9 - 1.3 m wide
    for (const double width : widths)
    {
      EXPECT_GE(width, std::max(0.9, config.corridor_width_min) - 1e-6);
      EXPECT_LE(width, std::min(1.3, config.corridor_width_max) + 1e-6);
    }
    corridors += static_cast<int>(widths.size());
  }
  std::cout << "[          ] " << corridors << " dead ends in " << kSeeds << " worlds\n";
}

// The PD baseline on exact ranges drives a lap of each sampled world without a collision: the
// 0.5 m path around the room exists, dead ends included, and meets the checkpoints in lap order.
TEST(WorldGenerator, PdFollowerLapsSampledWorlds)
{
  int laps = 0;
  for (std::uint64_t seed = 0; seed < kPdSeeds; ++seed)
  {
    const World w = generateWorld(seed);
    std::string why;
    const bool ok = world_checks::pdLaps(w, w.starts.front().pose, 6000,
                                         why);  // 600 s, 120 m at 0.2 m/s: more than a lap of any room
    EXPECT_TRUE(ok) << w.name << ": " << why;
    laps += ok ? 1 : 0;
  }
  std::cout << "[          ] the PD lapped " << laps << " of " << kPdSeeds << " generated worlds\n";
}

TEST(WorldGenerator, AxisAlignedWhenNotRotated)
{
  WorldGeneratorConfig config;
  config.rotate = false;
  config.max_translation = 0.0;
  const World w = generateWorld(3, config);
  for (const Wall& wall : w.walls)
  {
    EXPECT_EQ(wall.yaw, 0.0) << wall.name;
  }
  world_checks::checkStarts(w);
}

TEST(WorldGenerator, RejectsInconsistentConfigs)
{
  WorldGeneratorConfig bad;
  bad.corridor_width_min = 1.4;
  EXPECT_THROW(generateWorld(0, bad), std::invalid_argument);
  bad = WorldGeneratorConfig();
  bad.corridors_min = 0;
  EXPECT_THROW(generateWorld(0, bad), std::invalid_argument);
  bad = WorldGeneratorConfig();
  bad.room_length_min = -1.0;
  EXPECT_THROW(generateWorld(0, bad), std::invalid_argument);
  // A room too small for any corridor and gap: no world, and the error says so.
  bad = WorldGeneratorConfig();
  bad.room_length_min = bad.room_length_max = 1.5;
  bad.room_width_min = bad.room_width_max = 1.5;
  bad.world_attempts = 3;
  EXPECT_THROW(generateWorld(0, bad), std::runtime_error);
}

TEST(WorldGenerator, FootprintClearance)
{
  World w;
  Wall wall;
  wall.name = "box";
  wall.center = { 1.5, 0.0 };
  wall.size = { 1.0, 1.0 };
  w.walls.push_back(wall);
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, 0.0 }), 1.0 - 0.077, 1e-12);       // front edge
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, M_PI }), 1.0 - 0.205, 1e-12);      // back edge
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, M_PI / 2 }), 1.0 - 0.155, 1e-12);  // right side
  EXPECT_EQ(footprintClearance(w, { 1.0, 0.0, 0.0 }), 0.0);                        // overlapping
}

TEST(WorldGenerator, FootprintClearanceCountsCircles)
{
  World w;
  w.circles.push_back({ "pillar", { 1.0, 0.0 }, 0.1 });
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, 0.0 }), 1.0 - 0.1 - 0.077, 1e-12);       // front edge
  EXPECT_NEAR(footprintClearance(w, { 0.0, 0.0, M_PI / 2 }), 1.0 - 0.1 - 0.155, 1e-12);  // right side
  // Off the footprint's front-left corner (0.077, 0.155): the distance to that corner.
  EXPECT_NEAR(footprintClearance(w, { 0.0, -1.0, 0.0 }), std::hypot(1.0 - 0.077, 1.0 - 0.155) - 0.1, 1e-12);
  EXPECT_EQ(footprintClearance(w, { 0.85, 0.0, 0.0 }), 0.0);  // the nose inside the circle
  EXPECT_EQ(footprintClearance(w, { 1.0, 0.0, 0.0 }), 0.0);   // the centre inside the footprint
}

}  // namespace
}  // namespace wallfollow_rl

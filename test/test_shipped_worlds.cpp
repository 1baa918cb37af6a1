// Geometry checks of the world files the package ships (worlds/*.yaml): they load, and every start
// is collision-free, 0.5 m from a wall on the robot's right and heading along it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kWallDistance = 0.5;  // m, the paper's d_w
constexpr double kDistanceTolerance = 1e-6;
constexpr double kAlongCheck = 0.1;  // m ahead of and behind the start: same distance = parallel
const std::string kWorlds = WORLDS_DIR;
const std::vector<std::string> kBehaviours = {"straight", "inside_corner", "outside_corner", "i_turn", "u_turn"};

double rightDistance(const World& w, const Pose2D& p)
{
  const RayCaster right(w, BeamLayout{1, -M_PI / 2, 1.0});
  std::vector<double> r;
  right.cast(p, 100.0, r);
  return r[0];
}

void checkStarts(const World& w)
{
  SimConfig config;
  config.lds.noise = false;
  SimWorld sim(w, config);
  for (const Start& s : w.starts)
  {
    SCOPED_TRACE(w.name + " start " + s.name);
    EXPECT_TRUE(sim.poseIsFree(s.pose));
    EXPECT_NEAR(rightDistance(w, s.pose), kWallDistance, kDistanceTolerance);
    for (double d : {-kAlongCheck, kAlongCheck})
    {
      const Pose2D q{s.pose.x + d * std::cos(s.pose.yaw), s.pose.y + d * std::sin(s.pose.yaw), s.pose.yaw};
      EXPECT_NEAR(rightDistance(w, q), kWallDistance, kDistanceTolerance);
    }
    sim.reset(s.pose);
    EXPECT_FALSE(sim.inContact());
  }
}

TEST(ShippedWorlds, PaperWorldHasALapAndSaneStarts)
{
  const World w = loadWorld(kWorlds + "/paper.yaml");
  EXPECT_GE(w.starts.size(), 4U);
  EXPECT_GE(w.lap.size(), 4U);
  checkStarts(w);
  // The corridor is one tile wide and two deep; the thin wall's free end stands 2.2 m out.
  const Wall* cw = nullptr;
  const Wall* ce = nullptr;
  for (const Wall& wall : w.walls)
  {
    if (wall.name == "corridor_west") cw = &wall;
    if (wall.name == "corridor_east") ce = &wall;
  }
  ASSERT_TRUE(cw && ce);
  EXPECT_NEAR((ce->center.x - 0.5 * ce->size.x) - (cw->center.x + 0.5 * cw->size.x), 1.0, 1e-12);
  EXPECT_NEAR(cw->size.y, 2.0, 1e-12);
}

TEST(ShippedWorlds, BehaviourWorldsHaveATask)
{
  for (const std::string& name : kBehaviours)
  {
    SCOPED_TRACE(name);
    const World w = loadWorld(kWorlds + "/" + name + ".yaml");
    ASSERT_TRUE(w.task.has_value());
    EXPECT_EQ(w.task->behaviour, name);
    const Start* s = w.findStart(w.task->start);
    const Region* goal = w.findRegion(w.task->goal);
    ASSERT_TRUE(s && goal);
    EXPECT_FALSE(goal->contains(s->pose.x, s->pose.y));
    checkStarts(w);
  }
}

// SPEC §4's hand-written table over the 60 states, reduced to what it does: front close -> hard
// left; right close or tilted close -> slight left; good -> straight; tilted far -> slight right;
// far -> hard right. It exercises the world, not a policy: one lap without a crash proves that the
// 0.5 m path around the room exists and meets the checkpoints in the order the file gives.
double handTable(const std::vector<double>& d)
{
  const auto sectorMin = [&d](int from, int to) {
    double m = 3.5;
    for (int k = from; k <= to; ++k)
    {
      const double r = d[static_cast<std::size_t>((k + 360) % 360)];
      if (r >= 0.12 && r < m) m = r;
    }
    return m;
  };
  const double right = sectorMin(245, 335);
  if (sectorMin(-30, 30) <= 0.5) return M_PI / 2;
  if (right <= 0.45) return M_PI / 4;
  if (right <= 0.55) return 0.0;
  if (right <= 0.75) return -M_PI / 4;
  return -M_PI / 2;
}

TEST(ShippedWorlds, HandTableLapsThePaperWorldInCheckpointOrder)
{
  const World w = loadWorld(kWorlds + "/paper.yaml");
  SimConfig config;
  config.lds.noise = false;
  SimWorld sim(w, config);
  sim.reset(w.findStart("west")->pose);
  std::vector<double> d;
  std::size_t next = 0;
  int laps = 0;
  constexpr int kMaxSteps = 3000;  // 300 s; a lap takes about 200 s at 0.2 m/s
  for (int i = 0; i < kMaxSteps && laps == 0; ++i)
  {
    sim.exactRanges(d);
    sim.setCommand(0.2, handTable(d), sim.time());
    sim.step(0.1);
    ASSERT_TRUE(sim.takeCollisions().empty()) << "collision at t=" << sim.time();
    const Pose2D p = sim.pose();
    if (w.findRegion(w.lap[next])->contains(p.x, p.y) && ++next == w.lap.size())
    {
      ++laps;
    }
  }
  EXPECT_EQ(laps, 1) << "stopped before checkpoint " << w.lap[next];
}

}  // namespace
}  // namespace wallfollow_rl

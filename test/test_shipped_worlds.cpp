// Geometry checks of the world files the package ships (worlds/*.yaml): they load, and every start
// is collision-free, 0.5 m from a wall on the robot's right and heading along it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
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
  // The corridor between the thin corridor wall and the east wall's inner face (x = 8) is one
  // tile wide and two deep.
  const Wall* cw = nullptr;
  const Wall* east = nullptr;
  for (const Wall& wall : w.walls)
  {
    if (wall.name == "corridor_wall") cw = &wall;
    if (wall.name == "east") east = &wall;
  }
  ASSERT_TRUE(cw && east);
  EXPECT_NEAR((east->center.x - 0.05) - (cw->center.x + 0.5 * cw->size.x), 1.0, 1e-12);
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

// The classical PD baseline on exact ranges. It exercises the world, not a policy: one lap without
// a crash proves that the 0.5 m path around the room, U-turn included, exists and meets the
// checkpoints in the order the file gives.
TEST(ShippedWorlds, PdFollowerLapsThePaperWorldInCheckpointOrder)
{
  const World w = loadWorld(kWorlds + "/paper.yaml");
  SimConfig config;
  config.lds.noise = false;
  SimWorld sim(w, config);
  sim.reset(w.findStart("west")->pose);
  const PdWallFollower pd;
  std::vector<float> r;
  std::size_t next = 0;
  int laps = 0;
  constexpr int kMaxSteps = 3000;  // 300 s; a lap takes about 200 s at 0.2 m/s
  for (int i = 0; i < kMaxSteps && laps == 0; ++i)
  {
    sim.scan(r);
    ScanView view;
    view.angle_min = sim.config().beams.angle_min;
    view.angle_increment = sim.config().beams.angle_increment;
    view.range_min = sim.config().lds.range_min;
    view.range_max = sim.config().lds.range_max;
    view.ranges = r.data();
    view.size = r.size();
    const PdCommand cmd = pd.compute(view);
    sim.setCommand(cmd.v, cmd.w, sim.time());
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

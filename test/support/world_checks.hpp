// Geometry checks every world the package ships or generates passes (test_shipped_worlds,
// test_world_generator): every start is collision-free, 0.5 m from a wall on the robot's right and
// heading along it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <string>

#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{
namespace world_checks
{
constexpr double kWallDistance = 0.5;  // m, the paper's d_w
constexpr double kDistanceTolerance = 1e-6;
constexpr double kAlongCheck = 0.1;  // m ahead of and behind the start: same distance = parallel

inline double rightDistance(const World& w, const Pose2D& p)
{
  const RayCaster right(w, BeamLayout{ 1, -M_PI / 2, 1.0 });
  std::vector<double> r;
  right.cast(p, 100.0, r);
  return r[0];
}

inline void checkStarts(const World& w)
{
  SimConfig config;
  config.lds.noise = false;
  SimWorld sim(w, config);
  for (const Start& s : w.starts)
  {
    SCOPED_TRACE(w.name + " start " + s.name);
    EXPECT_TRUE(sim.poseIsFree(s.pose));
    EXPECT_NEAR(rightDistance(w, s.pose), kWallDistance, kDistanceTolerance);
    for (double d : { -kAlongCheck, kAlongCheck })
    {
      const Pose2D q{ s.pose.x + d * std::cos(s.pose.yaw), s.pose.y + d * std::sin(s.pose.yaw), s.pose.yaw };
      EXPECT_NEAR(rightDistance(w, q), kWallDistance, kDistanceTolerance);
    }
    sim.reset(s.pose);
    EXPECT_FALSE(sim.inContact());
  }
}

// The classical PD baseline on exact ranges from `start`: true when it meets every checkpoint in
// lap order before it collides or runs out of steps (0.1 s each); otherwise `why` says what
// stopped it. It exercises the world, not a policy.
inline bool pdLaps(const World& w, const Pose2D& start, int max_steps, std::string& why)
{
  SimConfig config;
  config.lds.noise = false;
  SimWorld sim(w, config);
  sim.reset(start);
  const PdWallFollower pd;
  std::vector<float> r;
  std::size_t next = 0;
  for (int i = 0; i < max_steps; ++i)
  {
    sim.scan(r);
    ScanView view = scanLayoutOf(sim.config());
    view.ranges = r.data();
    view.size = r.size();
    const PdCommand cmd = pd.compute(view);
    sim.setCommand(cmd.v, cmd.w, sim.time());
    sim.step(0.1);
    const std::vector<CollisionEvent> collisions = sim.takeCollisions();
    if (!collisions.empty())
    {
      const CollisionEvent& c = collisions.front();
      why = "collision with " + c.wall + " at t=" + std::to_string(c.time) + " at (" + std::to_string(c.pose.x) + ", " +
            std::to_string(c.pose.y) + ", " + std::to_string(c.pose.yaw) + ") before " + w.lap[next];
      return false;
    }
    const Pose2D p = sim.pose();
    if (w.findRegion(w.lap[next])->contains(p.x, p.y) && ++next == w.lap.size())
    {
      return true;
    }
  }
  why = "stopped before checkpoint " + w.lap[next];
  return false;
}

}  // namespace world_checks
}  // namespace wallfollow_rl

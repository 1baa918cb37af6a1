// Geometry checks of the world files the package ships (worlds/*.yaml): they load, and every start
// is collision-free, 0.5 m from a wall on the robot's right and heading along it (world_checks.hpp,
// which the generated worlds pass too).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/world_evaluation.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
using world_checks::checkStarts;

const std::string kWorlds = WORLDS_DIR;
const std::vector<std::string> kBehaviours = { "straight", "inside_corner", "outside_corner", "i_turn", "u_turn" };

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
    if (wall.name == "corridor_wall")
      cw = &wall;
    if (wall.name == "east")
      east = &wall;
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
  constexpr int kMaxSteps = 3000;  // 300 s; a lap takes about 200 s at 0.2 m/s
  std::string why;
  // One lap, no collision on the way (world_checks::pdLaps stops at the first collision).
  EXPECT_TRUE(world_checks::pdLaps(w, w.findStart("west")->pose, kMaxSteps, why)) << why;
}

// The bridge from a world's regions to the evaluation (world_evaluation.hpp), which the ROS
// evaluator and train_fast share.
TEST(WorldEvaluation, TaskAndLapOfTheShippedWorlds)
{
  const World u = loadWorld(kWorlds + "/u_turn.yaml");
  const std::optional<EvaluationTask> task = evaluationTaskOf(u);
  ASSERT_TRUE(task.has_value());
  EXPECT_EQ(task->behaviour, "u_turn");
  EXPECT_EQ(task->goal.name, "goal");
  EXPECT_DOUBLE_EQ(task->time_limit, 60.0);
  EXPECT_TRUE(task->goal.contains(0.5, -1.25));  // goal box [0, 1] x [-1.5, -1]
  EXPECT_FALSE(task->goal.contains(0.5, -0.9));
  EXPECT_TRUE(lapCheckpointsOf(u).empty());
  EXPECT_THROW(evaluationRegionOf(u, "nowhere"), std::invalid_argument);

  const World paper = loadWorld(kWorlds + "/paper.yaml");
  EXPECT_FALSE(evaluationTaskOf(paper).has_value());
  const std::vector<EvaluationRegion> lap = lapCheckpointsOf(paper);
  ASSERT_EQ(lap.size(), paper.lap.size());
  for (std::size_t i = 0; i < lap.size(); ++i)
  {
    EXPECT_EQ(lap[i].name, paper.lap[i]);
  }
}

TEST(WorldEvaluation, AWalkThroughTheCheckpointsInOrderIsALap)
{
  const World paper = loadWorld(kWorlds + "/paper.yaml");
  Evaluation evaluation = evaluationOf(paper);
  // Centres of the checkpoints in lap order, then the first again; 0.2 m steps in between so that
  // no interval looks like a reset jump.
  std::vector<Vec2> centres;
  for (const std::string& name : paper.lap)
  {
    const Region* r = paper.findRegion(name);
    Vec2 c{ 0.0, 0.0 };
    for (const Vec2& v : r->polygon)
    {
      c.x += v.x / static_cast<double>(r->polygon.size());
      c.y += v.y / static_cast<double>(r->polygon.size());
    }
    centres.push_back(c);
  }
  centres.push_back(centres.front());
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < centres.size(); ++i)
  {
    const Vec2 a = centres[i];
    const Vec2 b = centres[i + 1];
    const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.2));
    for (int k = 0; k < n; ++k)
    {
      EvaluationSample s;
      s.t = t;
      s.x = a.x + (b.x - a.x) * k / n;
      s.y = a.y + (b.y - a.y) * k / n;
      s.d_right = 0.5;
      evaluation.addSample(s);
      t += 1.0;
    }
  }
  EvaluationSample last;
  last.t = t;
  last.x = centres.back().x;
  last.y = centres.back().y;
  evaluation.addSample(last);
  EXPECT_EQ(evaluation.metrics().laps, 1U);
  EXPECT_EQ(evaluation.metrics().laps_before_collision, 1U);
}

}  // namespace
}  // namespace wallfollow_rl

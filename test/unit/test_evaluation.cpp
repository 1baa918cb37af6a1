#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/evaluation.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-9;
constexpr double kDt = 0.1;
constexpr double kSpeed = 0.2;

EvaluationRegion box(const std::string& name, double x0, double y0, double x1, double y1)
{
  return EvaluationRegion{ name, [=](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; } };
}

EvaluationSample sampleAt(double t, double x, double y, double d, double w = 0.0)
{
  EvaluationSample s;
  s.t = t;
  s.x = x;
  s.y = y;
  s.d_right = d;
  s.v = kSpeed;
  s.w = w;
  return s;
}

// Drives straight along +x at kSpeed for `steps` intervals, right distance d.
void driveStraight(Evaluation* eval, int steps, double d, double t0 = 0.0, double x0 = 0.0)
{
  for (int i = 0; i <= steps; ++i)
  {
    eval->addSample(sampleAt(t0 + i * kDt, x0 + kSpeed * i * kDt, 0.0, d));
  }
}

TEST(Evaluation, PerfectDistanceIsAllInBandWithNoError)
{
  EvaluationConfig config;
  config.stop.on_collision = false;
  Evaluation eval(config);
  driveStraight(&eval, 100, 0.5);
  const EvaluationMetrics m = eval.metrics();
  EXPECT_EQ(m.samples, 101U);
  EXPECT_NEAR(m.duration, 10.0, kTol);
  EXPECT_NEAR(m.distance, 2.0, kTol);
  EXPECT_NEAR(m.band_share, 1.0, kTol);
  EXPECT_NEAR(m.mean_abs_error, 0.0, kTol);
  EXPECT_NEAR(m.rms_error, 0.0, kTol);
  EXPECT_NEAR(m.along_wall_speed, kSpeed, kTol);
  EXPECT_EQ(m.collisions, 0U);
  EXPECT_NEAR(m.collisions_per_100m, 0.0, kTol);
  EXPECT_EQ(m.switches, 0U);
  EXPECT_FALSE(eval.done());
}

TEST(Evaluation, ErrorsAreTimeWeightedAndBandIsInclusive)
{
  Evaluation eval;
  // Three intervals: d = 0.45 (in band, |e| 0.05), 0.6 (out, 0.1), 0.3 (out, 0.2); last opens none.
  const std::vector<double> d = { 0.45, 0.6, 0.3, 2.0 };
  for (std::size_t i = 0; i < d.size(); ++i)
  {
    eval.addSample(sampleAt(i * kDt, kSpeed * i * kDt, 0.0, d[i]));
  }
  const EvaluationMetrics m = eval.metrics();
  EXPECT_NEAR(m.band_share, 1.0 / 3.0, kTol);
  EXPECT_NEAR(m.mean_abs_error, (0.05 + 0.1 + 0.2) / 3.0, kTol);
  EXPECT_NEAR(m.rms_error, std::sqrt((0.0025 + 0.01 + 0.04) / 3.0), kTol);
}

TEST(Evaluation, HittingAWallFailsTheBehaviourAndStops)
{
  Evaluation eval;
  eval.setTask(EvaluationTask{ "straight", box("goal", 5.0, -1.0, 6.0, 1.0), 60.0 });
  // Drives towards a wall at x = 1 m; the contact begins at t = 5 s, before the goal.
  for (int i = 0; i <= 50; ++i)
  {
    if (i == 50)
    {
      eval.addCollision(5.0, 1.0, 0.0, "east");
    }
    eval.addSample(sampleAt(i * kDt, kSpeed * i * kDt, 0.0, 0.5));
    if (eval.done())
    {
      break;
    }
  }
  EXPECT_TRUE(eval.done());
  const EvaluationMetrics m = eval.metrics();
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.outcome, "collision");
  EXPECT_EQ(m.stop_reason, "collision");
  EXPECT_EQ(m.collisions, 1U);
  EXPECT_NEAR(m.first_collision_time, 5.0, kTol);
  EXPECT_TRUE(std::isnan(m.goal_time));
}

TEST(Evaluation, ReachingTheGoalInTimeSucceedsAndLateDoesNot)
{
  Evaluation eval;
  eval.setTask(EvaluationTask{ "straight", box("goal", 1.0, -1.0, 2.0, 1.0), 60.0 });
  driveStraight(&eval, 60, 0.5);
  EXPECT_TRUE(eval.done());
  EvaluationMetrics m = eval.metrics();
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.outcome, "success");
  EXPECT_EQ(m.stop_reason, "goal");
  EXPECT_NEAR(m.goal_time, 5.0, 1e-6);  // x = 1.0 m at 0.2 m/s

  Evaluation late;
  late.setTask(EvaluationTask{ "straight", box("goal", 1.0, -1.0, 2.0, 1.0), 4.0 });
  for (int i = 0; i <= 60 && !late.done(); ++i)
  {
    late.addSample(sampleAt(i * kDt, kSpeed * i * kDt, 0.0, 0.5));
  }
  m = late.metrics();
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.outcome, "time_limit");
  EXPECT_EQ(m.stop_reason, "time_limit");
  EXPECT_NEAR(m.end_time, 4.0, 1e-6);
}

TEST(Evaluation, RunEndingEarlyIsNotReached)
{
  EvaluationConfig config;
  config.stop.duration = 2.0;
  Evaluation eval(config);
  eval.setTask(EvaluationTask{ "u_turn", box("goal", 10.0, 10.0, 11.0, 11.0), 60.0 });
  driveStraight(&eval, 100, 0.5);
  const EvaluationMetrics m = eval.metrics();
  EXPECT_EQ(m.stop_reason, "duration");
  EXPECT_EQ(m.outcome, "not_reached");
}

// A square lap around the origin through four checkpoint boxes at the corners, visited by
// teleport-free steps of at most 0.02 m along the square's edges.
std::vector<EvaluationRegion> squareLap()
{
  return { box("cp1", 0.85, -1.15, 1.15, -0.85), box("cp2", 0.85, 0.85, 1.15, 1.15),
           box("cp3", -1.15, 0.85, -0.85, 1.15), box("cp4", -1.15, -1.15, -0.85, -0.85) };
}

struct Walker
{
  Evaluation* eval;
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;

  // Walks in straight steps of at most 0.02 m (a legal 0.2 m/s drive) to (tx, ty).
  void to(double tx, double ty)
  {
    const double length = std::hypot(tx - x, ty - y);
    const int steps = static_cast<int>(std::ceil(length / (kSpeed * kDt)));
    const double x0 = x;
    const double y0 = y;
    for (int i = 1; i <= steps; ++i)
    {
      t += kDt;
      x = x0 + (tx - x0) * i / steps;
      y = y0 + (ty - y0) * i / steps;
      eval->addSample(sampleAt(t, x, y, 0.5));
    }
  }
};

TEST(Evaluation, LapsCountCheckpointsInOrderOnly)
{
  EvaluationConfig config;
  config.stop.on_collision = false;
  Evaluation eval(config);
  eval.setLap(squareLap());
  Walker walk{ &eval };
  walk.x = 0.0;
  walk.y = -1.0;
  eval.addSample(sampleAt(0.0, walk.x, walk.y, 0.5));
  walk.to(1.0, -1.0);   // enters cp1: anchor
  walk.to(1.0, 1.0);    // cp2
  walk.to(-1.0, 1.0);   // cp3
  walk.to(-1.0, -1.0);  // cp4
  EXPECT_EQ(eval.metrics().laps, 0U);
  walk.to(1.0, -1.0);  // back at cp1: one lap
  EXPECT_EQ(eval.metrics().laps, 1U);
  EXPECT_NEAR(eval.metrics().lap_times.at(0), 40.0, 1e-6);  // 8 m at 0.2 m/s

  // Backwards: cp4, cp3, cp2, cp1 -- only cp2 is the one expected next, so no lap.
  walk.to(-1.0, -1.0);
  walk.to(-1.0, 1.0);
  walk.to(1.0, 1.0);
  walk.to(1.0, -1.0);
  EXPECT_EQ(eval.metrics().laps, 1U);
  // cp3 is expected next: re-entering cp2 and cp1 is ignored, then cp3, cp4, cp1 complete it.
  walk.to(1.0, 1.0);
  walk.to(1.0, -1.0);
  walk.to(1.0, 1.0);
  walk.to(-1.0, 1.0);
  walk.to(-1.0, -1.0);
  walk.to(1.0, -1.0);
  EXPECT_EQ(eval.metrics().laps, 2U);
  EXPECT_EQ(eval.metrics().laps_before_collision, 2U);
  eval.addCollision(walk.t, walk.x, walk.y, "south");
  walk.to(1.0, 1.0);
  walk.to(-1.0, 1.0);
  walk.to(-1.0, -1.0);
  walk.to(1.0, -1.0);
  EXPECT_EQ(eval.metrics().laps, 3U);
  EXPECT_EQ(eval.metrics().laps_before_collision, 2U);
}

TEST(Evaluation, LapStartsAtTheFirstCheckpointEnteredAndStopsAfterN)
{
  EvaluationConfig config;
  config.stop.laps = 1;
  Evaluation eval(config);
  eval.setLap(squareLap());
  Walker walk{ &eval };
  walk.x = 1.0;
  walk.y = 0.0;
  eval.addSample(sampleAt(0.0, walk.x, walk.y, 0.5));
  walk.to(1.0, 1.0);  // cp2 anchors
  walk.to(-1.0, 1.0);
  walk.to(-1.0, -1.0);
  walk.to(1.0, -1.0);
  EXPECT_FALSE(eval.done());
  walk.to(1.0, 1.0);
  EXPECT_TRUE(eval.done());
  EXPECT_EQ(eval.metrics().stop_reason, "laps");
}

TEST(Evaluation, ResetJumpAddsNoDistanceAndRestartsTheLap)
{
  EvaluationConfig config;
  config.stop.on_collision = false;
  Evaluation eval(config);
  eval.setLap(squareLap());
  Walker walk{ &eval };
  walk.x = 0.0;
  walk.y = -1.0;
  eval.addSample(sampleAt(0.0, walk.x, walk.y, 0.5));
  walk.to(1.0, -1.0);
  walk.to(1.0, 1.0);
  walk.to(-1.0, 1.0);
  walk.to(-1.0, -1.0);
  const double before = eval.metrics().distance;
  // Teleported to cp1 by a reset: 2 m in one period is no drive and no lap.
  walk.t += kDt;
  walk.x = 1.0;
  walk.y = -1.0;
  eval.addSample(sampleAt(walk.t, walk.x, walk.y, 0.5));
  const EvaluationMetrics m = eval.metrics();
  EXPECT_EQ(m.resets, 1U);
  EXPECT_NEAR(m.distance, before, kTol);
  EXPECT_EQ(m.laps, 0U);
}

TEST(Evaluation, SwitchesPerMetreOnAHandWorkedSequence)
{
  Evaluation eval;
  // w: 0, 0, 0.785, 0.785, 0, -1.571, -1.571, 1e-7 -> switches at 2, 4, 5, 7 = 4
  // (the last: |1e-7 - (-1.571)| > 1e-6). The tiny change 1e-7 -> 6e-7 is not a switch.
  const std::vector<double> w = { 0.0, 0.0, 0.785, 0.785, 0.0, -1.571, -1.571, 1e-7, 6e-7 };
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    eval.addSample(sampleAt(i * kDt, 0.05 * i, 0.0, 0.5, w[i]));
  }
  const EvaluationMetrics m = eval.metrics();
  EXPECT_EQ(m.switches, 4U);
  EXPECT_NEAR(m.distance, 0.4, kTol);  // 8 intervals of 0.05 m
  EXPECT_NEAR(m.switches_per_metre, 10.0, 1e-9);
}

TEST(Evaluation, CollisionsPer100Metres)
{
  EvaluationConfig config;
  config.stop.on_collision = false;
  Evaluation eval(config);
  driveStraight(&eval, 250, 0.5);  // 5 m
  eval.addCollision(10.0, 2.0, 0.0, "a");
  eval.addCollision(20.0, 4.0, 0.0, "b");
  const EvaluationMetrics m = eval.metrics();
  EXPECT_EQ(m.collisions, 2U);
  EXPECT_NEAR(m.collisions_per_100m, 40.0, 1e-9);
  EXPECT_NEAR(m.first_collision_time, 10.0, kTol);
  EXPECT_FALSE(eval.done());

  Evaluation still(config);
  still.addSample(sampleAt(0.0, 0.0, 0.0, 0.5));
  still.addSample(sampleAt(kDt, 0.0, 0.0, 0.5));
  still.addCollision(kDt, 0.0, 0.0, "a");
  EXPECT_TRUE(std::isinf(still.metrics().collisions_per_100m));
}

TEST(Evaluation, SpeedAlongTheWallIgnoresOpenSpace)
{
  Evaluation eval;
  // 1 s at 0.2 m/s with the wall at 0.5 m, then 1 s at 0.1 m/s in open space (d = 3.5).
  double x = 0.0;
  for (int i = 0; i < 10; ++i, x += 0.02)
  {
    eval.addSample(sampleAt(i * kDt, x, 0.0, 0.5));
  }
  for (int i = 10; i <= 20; ++i, x += 0.01)
  {
    eval.addSample(sampleAt(i * kDt, x, 0.0, 3.5));
  }
  const EvaluationMetrics m = eval.metrics();
  EXPECT_NEAR(m.along_wall_time, 1.0, 1e-9);
  EXPECT_NEAR(m.along_wall_speed, 0.2, 1e-9);
  EXPECT_NEAR(m.distance, 0.3, 1e-9);
}

TEST(Evaluation, RejectsBadInput)
{
  EvaluationConfig bad;
  bad.band_low = 0.6;
  EXPECT_THROW(Evaluation{ bad }, std::invalid_argument);
  EvaluationConfig negative;
  negative.stop.duration = -1.0;
  EXPECT_THROW(Evaluation{ negative }, std::invalid_argument);
  Evaluation eval;
  EXPECT_THROW(eval.setTask(EvaluationTask{ "straight", EvaluationRegion{ "goal", nullptr }, 10.0 }),
               std::invalid_argument);
  EXPECT_THROW(eval.setLap({}), std::invalid_argument);
  eval.addSample(sampleAt(1.0, 0.0, 0.0, 0.5));
  EXPECT_THROW(eval.addSample(sampleAt(1.0, 0.0, 0.0, 0.5)), std::invalid_argument);
  EXPECT_THROW(eval.addSample(sampleAt(2.0, std::nan(""), 0.0, 0.5)), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

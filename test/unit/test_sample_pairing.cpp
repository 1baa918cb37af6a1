// The evaluator's sample pairing without ROS: streams in any arrival order become one sample per
// scan with the pose of its stamp and the command that answered it; late collisions re-score the
// run; commands paired places off are re-paired from the ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "wallfollow_rl/sample_pairing.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kPeriod = 0.1;

std::unique_ptr<Evaluation> evaluation(bool stop_on_collision = true)
{
  EvaluationConfig config;
  config.stop.on_collision = stop_on_collision;
  return std::make_unique<Evaluation>(config);
}

SamplePairing lockstepPairing(bool stop_on_collision = true)
{
  return SamplePairing(true, 1.0, [stop_on_collision] { return evaluation(stop_on_collision); });
}

// Step k of a robot driving along x at 0.2 m/s, 0.5 m from the wall, answering scan k with w
// (0.1 k unless given). With `command_first`, the answer to scan k - 1 arrives just before scan k.
void addStep(SamplePairing* p, int k, double w, bool command_first)
{
  const double t = k * kPeriod;
  if (command_first && k > 0)
  {
    p->addCommand(0.2, w < 0.0 ? 0.1 * (k - 1) : w, true);
  }
  p->addPose(t, 0.02 * k, 0.0, 0.0);
  p->addScan(t, 0.5);
  if (!command_first)
  {
    p->addCommand(0.2, w < 0.0 ? 0.1 * k : w, true);
  }
  p->assemble(false);
}

TEST(SamplePairing, LockstepPairsEachScanWithItsPoseAndCommandWhateverTheArrivalOrder)
{
  for (bool command_first : { false, true })
  {
    SamplePairing p = lockstepPairing();
    for (int k = 0; k < 10; ++k)
    {
      addStep(&p, k, -1.0, command_first);
    }
    // A sample is complete once the next scan is in; the last waits for the flush.
    ASSERT_EQ(p.samples().size(), 9U);
    if (command_first)
    {
      p.addCommand(0.2, 0.9, true);  // the answer to the last scan
    }
    p.assemble(true);
    ASSERT_EQ(p.samples().size(), 10U);
    for (std::size_t k = 0; k < 10; ++k)
    {
      const PairedSample& s = p.samples()[k];
      EXPECT_NEAR(s.sample.t, k * kPeriod, 1e-12);
      EXPECT_NEAR(s.sample.x, 0.02 * k, 1e-12);
      EXPECT_TRUE(s.exact_pose);
      EXPECT_TRUE(s.commanded);
      EXPECT_NEAR(s.sample.w, 0.1 * k, 1e-12) << "sample " << k << (command_first ? " (commands first)" : "");
    }
    EXPECT_EQ(p.evaluation().metrics().samples, 10U);
  }
}

TEST(SamplePairing, ALateCollisionScoresTheRunAgainAndEndsItThere)
{
  SamplePairing p = lockstepPairing();
  for (int k = 0; k < 20; ++k)
  {
    addStep(&p, k, 0.0, false);
  }
  ASSERT_EQ(p.samples().size(), 19U);
  ASSERT_FALSE(p.done());
  // A collision stamped at step 12 arrives after the sample of step 18.
  EXPECT_TRUE(p.addCollision(TimedCollision{ 12 * kPeriod, 0.24, 0.0, "wall" }));
  EXPECT_TRUE(p.done());
  EXPECT_EQ(p.samples().size(), 13U) << "the run ends at the first sample stamped at or after the collision";
  EXPECT_EQ(p.collisions().size(), 1U);
  // One that comes in time is fed when its sample is made, without re-scoring.
  SamplePairing q = lockstepPairing();
  addStep(&q, 0, 0.0, false);
  EXPECT_FALSE(q.addCollision(TimedCollision{ 1 * kPeriod, 0.02, 0.0, "wall" }));
  addStep(&q, 1, 0.0, false);
  addStep(&q, 2, 0.0, false);
  EXPECT_TRUE(q.done());
  EXPECT_EQ(q.samples().size(), 2U);
}

TEST(SamplePairing, CommandsPairedPlacesOffAreRepairedFromTheGroundTruth)
{
  // The robot turns as command k says, but the first two commands were lost to the pairing (a
  // late connection queued two extra ones in front): every sample got the command two places off.
  SamplePairing p = lockstepPairing();
  p.addPose(0.0, 0.0, 0.0, 0.0);
  p.addScan(0.0, 0.5);
  p.addCommand(0.2, 0.7, true);  // two stale commands queued after the first scan
  p.addCommand(0.2, -0.7, true);
  double yaw = 0.0;
  for (int k = 0; k < 60; ++k)
  {
    const double w = 0.5 * std::sin(0.3 * k);
    p.addCommand(0.2, w, true);
    yaw += w * kPeriod;
    p.addPose((k + 1) * kPeriod, 0.02 * (k + 1), 0.0, yaw);
    p.addScan((k + 1) * kPeriod, 0.5);
    p.assemble(false);
  }
  p.assemble(true);
  const CommandAlignment a = p.realignCommands(10);
  EXPECT_EQ(a.shift, 2);
  EXPECT_LT(a.error_after, 1e-6);
  EXPECT_GT(a.error_before, 0.05);
  // Sample k now carries the command that turned the robot from k to k + 1.
  for (int k = 0; k + 1 < 60; ++k)
  {
    EXPECT_NEAR(p.samples()[static_cast<std::size_t>(k)].sample.w, 0.5 * std::sin(0.3 * k), 1e-9) << k;
  }
}

TEST(SamplePairing, RealTimeTakesTheCommandInForceWhenTheNextScanArrives)
{
  SamplePairing p(false, 1.0, [] { return evaluation(); });
  p.addPose(0.0, 0.0, 0.0, 0.0);
  p.addScan(0.0, 0.5);
  p.addCommand(0.2, 0.3, false);
  p.addCommand(0.2, 0.4, false);  // the one in force at the next scan
  p.addPose(0.1, 0.02, 0.0, 0.0);
  p.addScan(0.1, 0.5);
  p.addPose(0.2, 0.04, 0.0, 0.0);
  p.addScan(0.2, 0.5);
  p.assemble(true);
  ASSERT_EQ(p.samples().size(), 3U);
  EXPECT_DOUBLE_EQ(p.samples()[0].sample.w, 0.4);
  EXPECT_TRUE(p.samples()[1].commanded);
  EXPECT_DOUBLE_EQ(p.samples()[1].sample.w, 0.4);
  EXPECT_FALSE(p.samples()[2].commanded) << "no scan came after it";
}

TEST(SamplePairing, AScanNotLaterThanTheLastSampleIsDroppedAndCounted)
{
  SamplePairing p = lockstepPairing();
  addStep(&p, 0, 0.0, false);
  addStep(&p, 1, 0.0, false);
  addStep(&p, 2, 0.0, false);
  p.addScan(0.05, 0.5);  // from a second clock
  p.addCommand(0.2, 0.0, true);
  addStep(&p, 3, 0.0, false);
  p.assemble(true);
  EXPECT_EQ(p.outOfOrderScans(), 1U);
  for (std::size_t i = 1; i < p.samples().size(); ++i)
  {
    EXPECT_GT(p.samples()[i].sample.t, p.samples()[i - 1].sample.t);
  }
  std::ostringstream csv;
  p.writeTrajectory(csv);
  const std::string rows = csv.str();
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), static_cast<long>(p.samples().size()));
}

}  // namespace
}  // namespace wallfollow_rl

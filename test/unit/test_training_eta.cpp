#include <gtest/gtest.h>

#include "wallfollow_rl/training_eta.hpp"

namespace wallfollow_rl
{
namespace
{
// Episodes that grow by 10 steps each, at 1000 steps per wall second: after 10 of 20 the time left
// is the steps of episodes 11..20 (110 + ... + 200 = 1550) / 1000 s, where "episodes left x
// seconds per episode so far" would say 10 x 0.055 = 0.55 s.
TEST(TrainingEta, FollowsEpisodesThatGrowLonger)
{
  TrainingEta eta(1, 20, 1200);
  long steps = 0;
  for (int e = 1; e <= 10; ++e)
  {
    steps += 10 * e;
    eta.add(e, 10 * e, steps / 1000.0);
  }
  EXPECT_NEAR(eta.stepsPerSecond(), 1000.0, 1e-9);
  EXPECT_NEAR(eta.secondsLeft(), 1.55, 1e-9);
}

TEST(TrainingEta, NeverPredictsBeyondTheEpisodeBoundOrBelowTheShortest)
{
  TrainingEta eta(1, 4, 25);
  eta.add(1, 10, 0.01);
  eta.add(2, 20, 0.03);
  // The line says 30 and 40 for episodes 3 and 4; the bound is 25 steps.
  EXPECT_NEAR(eta.secondsLeft(), 50 / 1000.0, 1e-9);
  TrainingEta falling(1, 4, 100);
  falling.add(1, 50, 0.05);
  falling.add(2, 10, 0.06);
  // The line falls below zero; no episode is shorter than the shortest seen (10).
  EXPECT_NEAR(falling.secondsLeft(), 20 / 1000.0, 1e-9);
}

TEST(TrainingEta, UnknownBeforeTheFirstEpisodeAndZeroAtTheEnd)
{
  TrainingEta eta(5, 6, 100);
  EXPECT_LT(eta.secondsLeft(), 0.0);
  EXPECT_EQ(formatDuration(eta.secondsLeft()), "?");
  eta.add(5, 10, 0.01);
  eta.add(6, 10, 0.02);
  EXPECT_EQ(eta.secondsLeft(), 0.0);
  EXPECT_EQ(formatDuration(65.0), "1m05s");
  EXPECT_EQ(formatDuration(7380.0), "2h03m");
}
}  // namespace
}  // namespace wallfollow_rl

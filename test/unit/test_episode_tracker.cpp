#include <gtest/gtest.h>

#include "wallfollow_rl/episode_tracker.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-9;
constexpr double kSpeed = 0.2;

TEST(EpisodeTracker, CollisionEndsTheEpisode)
{
  EpisodeTracker t(EpisodeConfig(), 0.5);
  t.begin(10.0, 33);
  EXPECT_EQ(t.step(10.1, 33, false, 5.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(10.2, 33, true, -5.0, kSpeed, 0.3), EndReason::kCollision);
  EXPECT_EQ(t.steps(), 2);
  EXPECT_NEAR(t.simTime(), 0.2, kTol);
  EXPECT_NEAR(t.totalReward(), 0.0, kTol);
  EXPECT_NEAR(t.distance(), 0.04, kTol);
  EXPECT_NEAR(t.goodBandShare(), 0.5, kTol);
  EXPECT_NEAR(t.meanAbsError(), 0.1, kTol);  // (0 + 0.2) / 2
}

TEST(EpisodeTracker, CollisionCanBeSwitchedOff)
{
  EpisodeConfig c;
  c.end_on_collision = false;
  EpisodeTracker t(c, 0.5);
  t.begin(0.0, 1);
  EXPECT_EQ(t.step(0.1, 2, true, 0.0, kSpeed, 0.5), EndReason::kNone);
}

TEST(EpisodeTracker, StuckWhenTheStateDoesNotChangeForStuckTime)
{
  EpisodeConfig c;
  c.stuck_time = 0.5;
  EpisodeTracker t(c, 0.5);
  t.begin(0.0, 7);
  double stamp = 0.0;
  for (int i = 1; i <= 4; ++i)
  {
    stamp = 0.1 * i;
    EXPECT_EQ(t.step(stamp, 7, false, 0.0, kSpeed, 0.5), EndReason::kNone) << i;
  }
  // 0.1 * 5 is 0.5 within rounding: the limit counts as reached.
  EXPECT_EQ(t.step(0.1 * 5, 7, false, 0.0, kSpeed, 0.5), EndReason::kStuck);
}

TEST(EpisodeTracker, AStateChangeRestartsTheStuckClock)
{
  EpisodeConfig c;
  c.stuck_time = 0.3;
  EpisodeTracker t(c, 0.5);
  t.begin(0.0, 7);
  EXPECT_EQ(t.step(0.1, 7, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(0.2, 8, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(0.3, 8, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(0.4, 8, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(0.5, 8, false, 0.0, kSpeed, 0.5), EndReason::kStuck);
}

TEST(EpisodeTracker, TimeLimitAndPriorities)
{
  EpisodeConfig c;
  c.stuck_time = 0.0;  // off
  c.time_limit = 0.3;
  EpisodeTracker t(c, 0.5);
  t.begin(2.0, 1);
  EXPECT_EQ(t.step(2.1, 1, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(2.2, 1, false, 0.0, kSpeed, 0.5), EndReason::kNone);
  EXPECT_EQ(t.step(2.3, 1, false, 0.0, kSpeed, 0.5), EndReason::kTimeLimit);

  EpisodeConfig both;
  both.stuck_time = 0.1;
  both.time_limit = 0.1;
  EpisodeTracker u(both, 0.5);
  u.begin(0.0, 1);
  EXPECT_EQ(u.step(0.1, 1, true, 0.0, kSpeed, 0.5), EndReason::kCollision);
  u.begin(0.0, 1);
  EXPECT_EQ(u.step(0.1, 1, false, 0.0, kSpeed, 0.5), EndReason::kStuck);
}

TEST(EpisodeTracker, BeginResetsTheStatistics)
{
  EpisodeTracker t(EpisodeConfig(), 0.5);
  t.begin(0.0, 1);
  t.step(0.1, 2, false, 3.0, kSpeed, 0.9);
  t.begin(5.0, 1);
  EXPECT_EQ(t.steps(), 0);
  EXPECT_EQ(t.totalReward(), 0.0);
  EXPECT_EQ(t.simTime(), 0.0);
  EXPECT_EQ(t.goodBandShare(), 0.0);
  EXPECT_STREQ(endReasonName(EndReason::kTimeLimit), "time_limit");
  EXPECT_STREQ(endReasonName(EndReason::kShutdown), "shutdown");
}

}  // namespace
}  // namespace wallfollow_rl

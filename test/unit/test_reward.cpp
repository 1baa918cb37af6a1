#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/reward.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-12;

TEST(Reward, InBandIsFive)
{
  const Reward r;
  EXPECT_NEAR(r.extrinsic(0.5, 2.0), 5.0, kTol);
  EXPECT_NEAR(r.extrinsic(0.45, 0.1), 5.0, kTol);
  EXPECT_NEAR(r.extrinsic(0.59, 3.5), 5.0, kTol);
}

TEST(Reward, OutsideTheBandFollowsEq16WithRightDistanceAndFront)
{
  const Reward r;
  // -5 sin(pi (0.2 - 0.5) / 6) + 0.3 = 5 sin(pi / 20) + 0.3
  EXPECT_NEAR(r.extrinsic(0.2, 0.3), 1.0821723252011544, kTol);
  // -5 sin(pi 0.6 / 6) + 3.5 = -5 sin(pi / 10) + 3.5
  EXPECT_NEAR(r.extrinsic(1.1, 3.5), 1.9549150281252627, kTol);
  EXPECT_NEAR(r.extrinsic(0.61, 1.0), 0.7121798652021636, kTol);
}

TEST(Reward, MirrorCloseMakesTooCloseCostLikeTooFar)
{
  RewardConfig c;
  c.mirror_close = true;
  const Reward mirrored(c);
  // 0.2 m is 0.3 m too close: -5 sin(pi 0.3 / 6) + 0.3, the cost of being at 0.8 m.
  EXPECT_NEAR(mirrored.extrinsic(0.2, 0.3), -5.0 * std::sin(M_PI / 20.0) + 0.3, kTol);
  EXPECT_NEAR(mirrored.extrinsic(0.2, 0.3), Reward().extrinsic(0.8, 0.3), kTol);
  // Too far and in the band are unchanged.
  EXPECT_NEAR(mirrored.extrinsic(1.1, 3.5), Reward().extrinsic(1.1, 3.5), kTol);
  EXPECT_NEAR(mirrored.extrinsic(0.45, 0.1), 5.0, kTol);
}

TEST(Reward, HardTurnsCostHalfTheirRate)
{
  const Reward r;
  EXPECT_NEAR(r.intrinsic(kHardLeft), -M_PI / 4.0, kTol);
  EXPECT_NEAR(r.intrinsic(kHardRight), -M_PI / 4.0, kTol);
  EXPECT_EQ(r.intrinsic(kSlightLeft), 0.0);
  EXPECT_EQ(r.intrinsic(kStraight), 0.0);
  EXPECT_EQ(r.intrinsic(kSlightRight), 0.0);
  EXPECT_NEAR(r(kHardLeft, 0.5, 1.0, false), 5.0 - M_PI / 4.0, kTol);
}

TEST(Reward, CollisionAddsTheConfiguredReward)
{
  EXPECT_NEAR(Reward()(kStraight, 0.5, 1.0, true), 0.0, kTol);  // 5 - 5
  RewardConfig c;
  c.collision_reward = -100.0;
  EXPECT_NEAR(Reward(c)(kStraight, 0.2, 0.3, true), 1.0821723252011544 - 100.0, kTol);
}

TEST(Reward, EveryConstantIsAParameter)
{
  RewardConfig c;
  c.desired_distance = 0.4;
  c.band = 0.05;
  c.in_band_reward = 7.0;
  EXPECT_NEAR(Reward(c).extrinsic(0.42, 1.0), 7.0, kTol);
  c.sine_amplitude = 2.0;
  c.sine_offset = 0.0;
  c.sine_divisor = 2.0;
  c.front_weight = 0.0;
  EXPECT_NEAR(Reward(c).extrinsic(1.0, 3.0), -2.0, kTol);  // -2 sin(pi / 2)
  c.hard_turn_weight = 1.0;
  EXPECT_NEAR(Reward(c).intrinsic(kHardRight), -M_PI / 2.0, kTol);
}

TEST(Reward, RejectsBadConstants)
{
  RewardConfig c;
  c.band = 0.0;
  EXPECT_THROW(Reward{ c }, std::invalid_argument);
  RewardConfig d;
  d.collision_reward = std::nan("");
  EXPECT_THROW(Reward{ d }, std::invalid_argument);
}

TEST(Reward, GradedPaysMostAtTheDesiredDistance)
{
  RewardConfig c;
  c.graded = true;
  const Reward r(c);
  EXPECT_DOUBLE_EQ(r.extrinsic(0.5, 3.5), 5.0);
  // 0.45 m: half the band off, 5 * (1 - 0.25).
  EXPECT_NEAR(r.extrinsic(0.45, 3.5), 3.75, 1e-12);
  EXPECT_NEAR(r.extrinsic(0.55, 3.5), 3.75, 1e-12);
  // Outside the band the paper's eq. 16 as before.
  EXPECT_DOUBLE_EQ(r.extrinsic(0.8, 1.0), Reward().extrinsic(0.8, 1.0));
}

TEST(Reward, ClearanceCostsBelowTheClearanceOnly)
{
  RewardConfig c;
  c.clearance = 0.3;
  c.clearance_weight = 6.0;
  const Reward r(c);
  EXPECT_DOUBLE_EQ(r.extrinsic(0.5, 0.3), Reward().extrinsic(0.5, 0.3));
  // Front at 0.15 m: half the clearance missing, 6 * 0.5 = 3 off the in-band 5.
  EXPECT_DOUBLE_EQ(r.extrinsic(0.5, 0.15), 2.0);
  // Right at 0.2 m (outside the band): the sine term plus front, minus 6 * (0.1 / 0.3).
  EXPECT_NEAR(r.extrinsic(0.2, 3.5), Reward().extrinsic(0.2, 3.5) - 2.0, 1e-12);
  c.clearance = -0.1;
  EXPECT_THROW(Reward{ c }, std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

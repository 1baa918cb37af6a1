#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/pd_wall_follower.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr double kRangeMax = 3.5;
constexpr double kStraightTol = 0.05;  // rad/s: "about zero" for a parallel wall
constexpr double kMaxW = 1.82;

struct Segment
{
  double x1, y1, x2, y2;  // scanner frame (m)
};

// A 360-beam LDS-01-like scan of segments around the scanner; misses read 0.0 as the driver does.
class FakeScan
{
public:
  explicit FakeScan(const std::vector<Segment>& walls, double noise = 0.0, unsigned seed = 7) : ranges_(360, 0.0F)
  {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (int i = 0; i < 360; ++i)
    {
      const double a = i * kDeg;
      const double dx = std::cos(a);
      const double dy = std::sin(a);
      double best = std::numeric_limits<double>::infinity();
      for (const Segment& s : walls)
      {
        const double ex = s.x2 - s.x1;
        const double ey = s.y2 - s.y1;
        const double den = dx * ey - dy * ex;
        if (std::fabs(den) < 1e-12)
        {
          continue;
        }
        const double t = (s.x1 * ey - s.y1 * ex) / den;  // along the beam
        const double u = (s.x1 * dy - s.y1 * dx) / den;  // along the segment
        if (t > 0.0 && u >= 0.0 && u <= 1.0)
        {
          best = std::min(best, t);
        }
      }
      if (best <= kRangeMax)
      {
        ranges_[i] = static_cast<float>(best + noise * gauss(rng));
      }
    }
  }

  ScanView view() const
  {
    ScanView v;
    v.angle_min = 0.0;
    v.angle_increment = kDeg;
    v.range_min = 0.12;
    v.range_max = kRangeMax;
    v.ranges = ranges_.data();
    v.size = ranges_.size();
    return v;
  }

private:
  std::vector<float> ranges_;
};

// A long straight wall on the right at distance d, the robot's heading turned `yaw` to the left of
// the wall direction.
Segment rightWall(double d, double yaw = 0.0)
{
  // Wall points in a wall-aligned frame: (s, -d); the scanner frame is rotated by yaw.
  const double c = std::cos(-yaw);
  const double s = std::sin(-yaw);
  const double l = 5.0;
  return Segment{ c * -l - s * -d, s * -l + c * -d, c * l - s * -d, s * l + c * -d };
}

TEST(PdWallFollower, ParallelWallAtSetDistanceGoesStraight)
{
  PdWallFollower pd;
  const PdCommand cmd = pd.compute(FakeScan({ rightWall(0.5) }).view());
  EXPECT_EQ(cmd.mode, PdMode::follow_wall);
  EXPECT_DOUBLE_EQ(cmd.v, 0.2);
  EXPECT_NEAR(cmd.distance, 0.5, 1e-3);
  EXPECT_NEAR(cmd.bearing, 0.0, 1e-3);
  EXPECT_NEAR(cmd.w, 0.0, kStraightTol);
}

TEST(PdWallFollower, NoisyParallelWallStaysNearlyStraight)
{
  PdWallFollower pd;
  // LDS-01: about 15 mm under 0.5 m; a few seeds, each must stay well below a slight turn.
  for (unsigned seed = 1; seed <= 5; ++seed)
  {
    const PdCommand cmd = pd.compute(FakeScan({ rightWall(0.5) }, 0.015, seed).view());
    EXPECT_EQ(cmd.mode, PdMode::follow_wall);
    EXPECT_LT(std::fabs(cmd.w), M_PI / 8.0) << "seed " << seed;
  }
}

TEST(PdWallFollower, TooCloseTurnsLeftAndTooFarTurnsRight)
{
  PdWallFollower pd;
  const PdCommand close = pd.compute(FakeScan({ rightWall(0.3) }).view());
  EXPECT_EQ(close.mode, PdMode::follow_wall);
  EXPECT_GT(close.w, 0.5);
  const PdCommand far = pd.compute(FakeScan({ rightWall(0.7) }).view());
  EXPECT_LT(far.w, -0.5);
  EXPECT_EQ(far.mode, PdMode::follow_wall);
}

TEST(PdWallFollower, HeadingIntoTheWallTurnsLeftAwayTurnsRight)
{
  PdWallFollower pd;
  const PdCommand into = pd.compute(FakeScan({ rightWall(0.5, -20.0 * kDeg) }).view());
  EXPECT_NEAR(into.bearing, 20.0 * kDeg, 1e-3);
  EXPECT_GT(into.w, 0.3);
  const PdCommand away = pd.compute(FakeScan({ rightWall(0.5, 20.0 * kDeg) }).view());
  EXPECT_LT(away.w, -0.3);
}

TEST(PdWallFollower, FrontBlockedTurnsHardLeft)
{
  PdWallFollower pd;
  const Segment front{ 0.4, -3.0, 0.4, 3.0 };
  const PdCommand cmd = pd.compute(FakeScan({ rightWall(0.5), front }).view());
  EXPECT_EQ(cmd.mode, PdMode::front_blocked);
  EXPECT_DOUBLE_EQ(cmd.w, kMaxW);
  EXPECT_DOUBLE_EQ(cmd.v, 0.2);
}

TEST(PdWallFollower, NoWallTurnsRight)
{
  PdWallFollower pd;
  const PdCommand empty = pd.compute(FakeScan({}).view());
  EXPECT_EQ(empty.mode, PdMode::wall_lost);
  EXPECT_LT(empty.w, 0.0);
  EXPECT_NEAR(empty.w, -0.2 / 0.5, 1e-9);
  // A wall on the left only does not count as the right wall.
  const PdCommand left_only = pd.compute(FakeScan({ { -3.0, 0.5, 3.0, 0.5 } }).view());
  EXPECT_EQ(left_only.mode, PdMode::wall_lost);
  EXPECT_LT(left_only.w, 0.0);
}

TEST(PdWallFollower, WallEndBehindIsCircledToTheRight)
{
  PdWallFollower pd;
  // The right wall ended 0.1 m behind the scanner: circle its end.
  const PdCommand cmd = pd.compute(FakeScan({ { -5.0, -0.5, -0.1, -0.5 } }).view());
  EXPECT_EQ(cmd.mode, PdMode::circle_end);
  EXPECT_NEAR(cmd.distance, std::hypot(0.1, 0.5), 0.02);
  EXPECT_LT(cmd.w, -0.2);
}

TEST(PdWallFollower, CorridorMovesTheTargetRight)
{
  PdWallFollower pd;
  const Segment left{ -5.0, 0.45, 5.0, 0.45 };
  const PdCommand cmd = pd.compute(FakeScan({ rightWall(0.5), left }).view());
  EXPECT_DOUBLE_EQ(cmd.target, pd.config().corridor_wall_distance);
  EXPECT_LT(cmd.target, pd.config().wall_distance);
  // Right of the target: turn right, by kp times the shift.
  EXPECT_NEAR(cmd.w, -pd.config().kp * (0.5 - cmd.target), 0.05);
}

TEST(PdWallFollower, OutputIsClampedAndBadConfigRejected)
{
  PdWallFollower pd;
  const PdCommand cmd = pd.compute(FakeScan({ rightWall(0.15, -60.0 * kDeg) }).view());
  EXPECT_LE(std::fabs(cmd.w), kMaxW);
  PdWallFollowerConfig bad;
  bad.kp = -1.0;
  EXPECT_THROW(PdWallFollower{ bad }, std::invalid_argument);
  PdWallFollowerConfig lost;
  lost.lost_distance = 0.4;
  EXPECT_THROW(PdWallFollower{ lost }, std::invalid_argument);
  std::vector<float> r(10, 1.0F);
  ScanView broken;
  broken.ranges = r.data();
  broken.size = r.size();
  EXPECT_THROW(pd.compute(broken), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "scan_fixtures.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kAbove = 1e-9;  // a hair above a bin bound
constexpr double kDeg = M_PI / 180.0;

SectorDistances dist(double right, double front = 3.5, double diag = 3.5, double left = 3.5)
{
  return SectorDistances{ right, front, diag, left };
}

TEST(StateSpace, RightBinBoundariesAreClosedAbove)
{
  const StateSpace space;
  EXPECT_EQ(space.bin(dist(0.0)).right, 0);
  EXPECT_EQ(space.bin(dist(0.35)).right, 0);
  EXPECT_EQ(space.bin(dist(0.35 + kAbove)).right, 1);
  EXPECT_EQ(space.bin(dist(0.45)).right, 1);
  EXPECT_EQ(space.bin(dist(0.45 + kAbove)).right, 2);
  EXPECT_EQ(space.bin(dist(0.55)).right, 2);
  EXPECT_EQ(space.bin(dist(0.55 + kAbove)).right, 3);
  EXPECT_EQ(space.bin(dist(0.75)).right, 3);
  EXPECT_EQ(space.bin(dist(0.75 + kAbove)).right, 4);
  EXPECT_EQ(space.bin(dist(3.5)).right, 4);
}

TEST(StateSpace, FrontDiagLeftBinBoundaries)
{
  const StateSpace space;
  EXPECT_EQ(space.bin(dist(1, 0.5)).front, 0);
  EXPECT_EQ(space.bin(dist(1, 0.5 + kAbove)).front, 1);
  EXPECT_EQ(space.bin(dist(1, 0.75)).front, 1);
  EXPECT_EQ(space.bin(dist(1, 0.75 + kAbove)).front, 2);
  EXPECT_EQ(space.bin(dist(1, 1, 0.5)).diag, 0);
  EXPECT_EQ(space.bin(dist(1, 1, 0.5 + kAbove)).diag, 1);
  EXPECT_EQ(space.bin(dist(1, 1, 1, 0.75)).left, 0);
  EXPECT_EQ(space.bin(dist(1, 1, 1, 0.75 + kAbove)).left, 1);
}

TEST(StateSpace, DiagThresholdIsAParameter)
{
  StateConfig c;
  c.diag_bound = 0.8;
  const StateSpace space(c);
  EXPECT_EQ(space.bin(dist(1, 1, 0.7)).diag, 0);
  EXPECT_EQ(space.bin(dist(1, 1, 0.81)).diag, 1);
}

TEST(StateSpace, IndexLayoutAndLabels)
{
  // index = ((right*3 + front)*2 + diag)*2 + left
  EXPECT_EQ(paperStateSpace().index({ 2, 2, 0, 1 }), 33);
  EXPECT_EQ(paperStateSpace().label(33), "right=good front=far diag=close left=far");
  EXPECT_EQ(paperStateSpace().label(0), "right=close front=close diag=close left=close");
  EXPECT_EQ(paperStateSpace().label(59), "right=far front=far diag=far left=far");
  std::set<std::string> labels;
  for (int s = 0; s < kNumStates; ++s)
  {
    const StateComponents c = paperStateSpace().components(s);
    EXPECT_EQ(paperStateSpace().index(c), s);
    EXPECT_EQ(paperStateSpace().fromLabel(paperStateSpace().label(s)), s);
    labels.insert(paperStateSpace().label(s));
  }
  EXPECT_EQ(labels.size(), 60U);
  EXPECT_EQ(paperStateSpace().fromLabel("right=good"), -1);
  EXPECT_THROW(paperStateSpace().components(60), std::out_of_range);
  EXPECT_THROW(paperStateSpace().components(-1), std::out_of_range);
}

TEST(StateSpace, SectorsFrom360Beams)
{
  test::TestScan s;
  s.ranges.assign(360, 3.0F);
  s.ranges[300] = 0.5F;  // right (and diag)
  s.ranges[10] = 0.6F;   // front
  s.ranges[90] = 0.7F;   // left
  const SectorDistances d = StateSpace().distances(s.view());
  EXPECT_FLOAT_EQ(d.right, 0.5F);
  EXPECT_FLOAT_EQ(d.front, 0.6F);
  EXPECT_FLOAT_EQ(d.diag, 0.5F);
  EXPECT_FLOAT_EQ(d.left, 0.7F);
  EXPECT_EQ(paperStateSpace().label(StateSpace().stateOf(s.view())), "right=good front=medium diag=close left=close");
}

TEST(StateSpace, SectorsFrom720Beams)
{
  test::TestScan s;
  s.ranges.assign(720, 3.0F);
  s.angle_increment = 0.5 * kDeg;
  s.ranges[2 * 340 + 1] = 0.4F;  // 340.5 degrees: front and diag, not right
  const SectorDistances d = StateSpace().distances(s.view());
  EXPECT_FLOAT_EQ(d.front, 0.4F);
  EXPECT_FLOAT_EQ(d.diag, 0.4F);
  EXPECT_FLOAT_EQ(d.right, 3.0F);
}

TEST(StateSpace, SectorsFrom230BeamsWithShiftedAngleMin)
{
  // 230 beams over the full turn starting at -180 degrees, as some drivers publish.
  test::TestScan s;
  s.ranges.assign(230, 3.0F);
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / 230.0;
  // The beam nearest to -70 degrees (= 290): right and diag.
  const auto i = static_cast<std::size_t>(std::lround((-70.0 * kDeg + M_PI) / s.angle_increment));
  s.ranges[i] = 0.3F;
  // The beam nearest to +100 degrees: left only.
  const auto j = static_cast<std::size_t>(std::lround((100.0 * kDeg + M_PI) / s.angle_increment));
  s.ranges[j] = 0.6F;
  const SectorDistances d = StateSpace().distances(s.view());
  EXPECT_FLOAT_EQ(d.right, 0.3F);
  EXPECT_FLOAT_EQ(d.diag, 0.3F);
  EXPECT_FLOAT_EQ(d.left, 0.6F);
  EXPECT_FLOAT_EQ(d.front, 3.0F);
}

TEST(StateSpace, NoReturnReadingsAreFreeSpace)
{
  test::TestScan s;  // all 0.0
  EXPECT_EQ(StateSpace().stateOf(s.view()), 59);
  for (float r : { 0.0F, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 0.05F })
  {
    test::TestScan t = test::rightWallScan(0.5F);
    for (int k = 245; k <= 329; ++k)
    {
      t.ranges[static_cast<std::size_t>(k)] = r;
    }
    EXPECT_EQ(StateSpace().distances(t.view()).right, 3.5) << "reading " << r;
  }
}

TEST(StateSpace, RejectsBadBounds)
{
  StateConfig c;
  c.right_bounds = { 0.35, 0.3, 0.55, 0.75 };
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
  StateConfig d;
  d.left_bound = 0.0;
  EXPECT_THROW(StateSpace{ d }, std::invalid_argument);
}

// A straight wall on the robot's right at perpendicular distance `d`, turned by `deg` (positive:
// the wall ahead comes closer, i.e. the robot heads into it).
test::TestScan wallOnTheRight(double d, double deg)
{
  test::TestScan s;
  const double a = deg * kDeg;
  // The wall's line: points p with n . p = -d, n = (sin a, -cos a) rotated with the wall.
  const double nx = std::sin(a), ny = -std::cos(a);
  for (int i = 0; i < 360; ++i)
  {
    const double bx = std::cos(i * kDeg), by = std::sin(i * kDeg);
    const double along = nx * bx + ny * by;  // how fast the beam approaches the wall
    if (along > 1e-6)
    {
      const double r = d / along;
      if (r < 3.5)
        s.ranges[static_cast<std::size_t>(i)] = static_cast<float>(r);
    }
  }
  return s;
}

TEST(StateSpace, WallHeadingIsTheFittedLinesAngle)
{
  const Sector right{ 230.0, 310.0 };
  EXPECT_NEAR(wallHeading(wallOnTheRight(0.5, 0.0).view(), right, 1.2, 6), 0.0, 1e-6);
  EXPECT_NEAR(wallHeading(wallOnTheRight(0.5, 15.0).view(), right, 1.2, 6), 15.0, 1e-4);
  EXPECT_NEAR(wallHeading(wallOnTheRight(0.5, -20.0).view(), right, 1.2, 6), -20.0, 1e-4);
  // No wall within reach on the right: no heading, 0.
  EXPECT_EQ(wallHeading(test::TestScan().view(), right, 1.2, 6), 0.0);
}

// A wall on the robot's right, parallel to its heading at distance `d`, that ends at x = x_end
// (m, ahead positive): the free end of a wall stub the robot passes or circles.
test::TestScan wallEndingAt(double d, double x_end)
{
  test::TestScan s;
  for (int i = 0; i < 360; ++i)
  {
    const double a = i * kDeg;
    if (std::sin(a) < -1e-6)
    {
      const double r = -d / std::sin(a);
      if (r < 3.5 && r * std::cos(a) <= x_end)
        s.ranges[static_cast<std::size_t>(i)] = static_cast<float>(r);
    }
  }
  return s;
}

TEST(StateSpace, WallBearingAlongAStraightWallIsItsAngle)
{
  const Sector right{ 230.0, 310.0 };
  EXPECT_NEAR(wallBearing(wallOnTheRight(0.5, 0.0).view(), right, 1.2, 0.3, 6), 0.0, 1e-6);
  EXPECT_NEAR(wallBearing(wallOnTheRight(0.5, 15.0).view(), right, 1.2, 0.3, 6), 15.0, 1e-3);
  EXPECT_NEAR(wallBearing(wallOnTheRight(0.5, -20.0).view(), right, 1.2, 0.3, 6), -20.0, 1e-3);
  EXPECT_EQ(wallBearing(test::TestScan().view(), right, 1.2, 0.3, 6), 0.0);
}

TEST(StateSpace, RoundAWallsFreeEndTheBearingIsTheEnds)
{
  const Sector right{ 230.0, 310.0 };
  // The end beside the robot's right: circling it at this distance is following it (parallel);
  // the line through the wall behind says the same.
  EXPECT_NEAR(wallBearing(wallEndingAt(0.5, 0.0).view(), right, 1.2, 0.3, 6), 0.0, 1.0);
  // The end 0.3 m behind: the robot moves away from the wall it follows, by the end's bearing
  // atan2(0.5, 0.3) - 90 = -31 degrees, where the line through the wall behind reads parallel.
  const test::TestScan passed = wallEndingAt(0.5, -0.3);
  EXPECT_NEAR(wallBearing(passed.view(), right, 1.2, 0.3, 6), -30.96, 1.0);
  EXPECT_NEAR(wallHeading(passed.view(), right, 1.2, 6), 0.0, 1e-3);

  // heading_fit_radius chooses it in the state space, and a negative one is refused.
  StateConfig c;
  c.heading_bounds = { -10.0, 10.0 };
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(passed.view())).heading, 1);  // parallel
  c.heading_fit_radius = 0.3;
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(passed.view())).heading, 0);  // away
  c.heading_fit_radius = -0.1;
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
}

TEST(StateSpace, TheFrontLaneIgnoresWhatIsBesideIt)
{
  const Sector front{ -30.0, 30.0 };
  // Heading 10 degrees into the followed wall 0.44 m off: the sector's edge (-30 degrees) reads the
  // wall at 0.44 / sin 40 = 0.68 m; the lane 0.2 m to either side first meets it 1.42 m ahead
  // (the beam at -8 degrees; at -9 the return is 0.21 m to the side).
  const test::TestScan into_wall = wallOnTheRight(0.44, 10.0);
  EXPECT_NEAR(sectorMin(into_wall.view(), front), 0.684, 0.01);
  EXPECT_NEAR(sectorMinInLane(into_wall.view(), front, 0.2), 1.424, 0.01);
  // A wall straight ahead reads the same either way.
  const test::TestScan ahead = wallOnTheRight(0.55, 90.0);
  EXPECT_NEAR(sectorMin(ahead.view(), front), 0.55, 1e-4);
  EXPECT_NEAR(sectorMinInLane(ahead.view(), front, 0.2), 0.55, 1e-4);
  // A wall's free end 0.55 m away, 28 degrees left (0.26 m to the side): outside the lane, which is
  // then empty (range_max); a return in the lane but outside the sector does not count either.
  test::TestScan wall_end;
  wall_end.ranges[28] = 0.55F;
  wall_end.ranges[40] = 0.2F;  // 0.13 m to the side, at 40 degrees
  EXPECT_NEAR(sectorMin(wall_end.view(), front), 0.55, 1e-6);
  EXPECT_EQ(sectorMinInLane(wall_end.view(), front, 0.2), 3.5);

  // front_width chooses it in the state space (close up to 0.6 m, medium up to 0.75, far beyond), and a
  // negative width is refused.
  StateConfig c;
  c.front_bounds = { 0.6, 0.75 };
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(into_wall.view())).front, 1);  // medium
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(wall_end.view())).front, 0);   // close
  c.front_width = 0.4;
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(into_wall.view())).front, 2);  // far
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(wall_end.view())).front, 2);
  EXPECT_EQ(StateSpace(c).bin(StateSpace(c).distances(ahead.view())).front, 0);  // close
  c.front_width = -0.4;
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
}

TEST(StateSpace, HeadingIsAnOptionalLastDigit)
{
  StateConfig c;
  c.heading_bounds = { -10.0, 10.0 };
  const StateSpace space(c);
  EXPECT_EQ(space.numStates(), 180);
  EXPECT_FALSE(space.isPaperLayout());
  EXPECT_TRUE(StateSpace().isPaperLayout());
  // The paper's index times three plus the heading bin: right=good front=far diag=close left=far is
  // paper state 33.
  const int parallel = space.stateOf(wallOnTheRight(0.5, 0.0).view());
  EXPECT_EQ(space.label(parallel), "right=good front=far diag=close left=far heading=parallel");
  EXPECT_EQ(parallel, 33 * 3 + 1);
  EXPECT_EQ(space.bin(space.distances(wallOnTheRight(0.5, 25.0).view())).heading, 2);   // toward
  EXPECT_EQ(space.bin(space.distances(wallOnTheRight(0.5, -25.0).view())).heading, 0);  // away
  for (int s = 0; s < space.numStates(); ++s)
  {
    EXPECT_EQ(space.index(space.components(s)), s);
    EXPECT_EQ(space.fromLabel(space.label(s)), s);
  }
  EXPECT_THROW(space.components(180), std::out_of_range);
}

TEST(StateSpace, WithoutHeadingWhenFrontCloseTheFrontCloseStatesKeepTheMiddleBin)
{
  StateConfig c;
  c.heading_bounds = { -10.0, 10.0 };
  c.heading_when_front_close = false;
  const StateSpace space(c);
  SectorDistances d = dist(0.5, 0.4);  // front close
  d.heading = 25.0;                    // toward
  EXPECT_EQ(space.bin(d).heading, 1);  // parallel all the same
  d.front = 0.6;                       // front medium: the heading counts again
  EXPECT_EQ(space.bin(d).heading, 2);
  c.heading_when_front_close = true;
  d.front = 0.4;
  EXPECT_EQ(StateSpace(c).bin(d).heading, 2);
}

TEST(StateSpace, FinerRightBinsAreNamedByTheirRange)
{
  StateConfig c;
  c.right_bounds = { 0.35, 0.45, 0.5, 0.55, 0.75 };
  const StateSpace space(c);
  EXPECT_EQ(space.numStates(), 72);
  EXPECT_EQ(space.bin(dist(0.48)).right, 2);
  EXPECT_EQ(space.bin(dist(0.52)).right, 3);
  EXPECT_EQ(space.label(space.index({ 2, 2, 0, 1, 0 })), "right=45-50 front=far diag=close left=far");
  EXPECT_EQ(space.label(space.index({ 5, 2, 0, 1, 0 })), "right=75+ front=far diag=close left=far");
  EXPECT_EQ(space.label(space.index({ 0, 2, 0, 1, 0 })), "right=0-35 front=far diag=close left=far");
}

TEST(StateSpace, CoarserRightBinsWhileTheFrontIsClose)
{
  StateConfig c;
  c.right_bounds = { 0.35, 0.45, 0.5, 0.55, 0.75 };
  c.right_bounds_front_close = { 0.35, 0.45, 0.55, 0.75 };
  const StateSpace space(c);
  EXPECT_EQ(space.numStates(), 72);  // the same layout: the front-close states of 50-55 go unused
  // Front far: the fine bins.
  EXPECT_EQ(space.bin(dist(0.48)).right, 2);
  EXPECT_EQ(space.bin(dist(0.52)).right, 3);
  // Front close: 0.45-0.55 is one bin, stored as 45-50, the fine bin starting at 0.45.
  EXPECT_EQ(space.bin(dist(0.48, 0.4)).right, 2);
  EXPECT_EQ(space.bin(dist(0.52, 0.4)).right, 2);
  EXPECT_EQ(space.bin(dist(0.30, 0.4)).right, 0);
  EXPECT_EQ(space.bin(dist(0.60, 0.4)).right, 4);  // 55-75
  EXPECT_EQ(space.bin(dist(0.90, 0.4)).right, 5);  // 75+
  EXPECT_EQ(space.bin(dist(0.52, 0.6)).right, 3);  // front medium: fine again

  // Coarse bounds that are not fine ones are rejected, and so are unordered ones.
  c.right_bounds_front_close = { 0.35, 0.5, 0.6 };
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
  c.right_bounds_front_close = { 0.45, 0.35 };
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
}

TEST(StateSpace, BadHeadingSettingsAreRejected)
{
  StateConfig c;
  c.heading_bounds = { 10.0, -10.0 };
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
  c.heading_bounds = { -10.0, 10.0 };
  c.heading_min_points = 1;
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
  c = StateConfig();
  c.right_bounds.clear();
  EXPECT_THROW(StateSpace{ c }, std::invalid_argument);
}

TEST(StateSpace, ThePreviousActionIsAnOptionalLastDigit)
{
  StateConfig c;
  c.heading_bounds = { -10.0, 10.0 };
  c.previous_action = true;
  const StateSpace space(c);
  EXPECT_EQ(space.numStates(), 180 * kNumActions);
  EXPECT_EQ(space.previousBins(), kNumActions);
  EXPECT_FALSE(space.isPaperLayout());
  // The heading layout's index times five plus the action being driven.
  const test::TestScan wall = wallOnTheRight(0.5, 0.0);
  EXPECT_EQ(space.stateOf(wall.view(), kHardLeft), (33 * 3 + 1) * kNumActions + kHardLeft);
  EXPECT_EQ(space.stateOf(wall.view()), (33 * 3 + 1) * kNumActions + kStraight);  // standing still
  EXPECT_EQ(space.label(space.stateOf(wall.view(), kSlightRight)),
            "right=good front=far diag=close left=far heading=parallel driving=slight_right");
  EXPECT_EQ(space.withPrevious(space.stateOf(wall.view(), kHardLeft), kHardRight),
            space.stateOf(wall.view(), kHardRight));
  for (int s = 0; s < space.numStates(); ++s)
  {
    EXPECT_EQ(space.index(space.components(s)), s);
    EXPECT_EQ(space.fromLabel(space.label(s)), s);
  }
  EXPECT_THROW(space.stateOf(wall.view(), kNumActions), std::out_of_range);
  EXPECT_THROW(space.stateOf(wall.view(), -1), std::out_of_range);
  // Without the feature the action being driven does not count.
  const StateSpace without;
  EXPECT_EQ(without.stateOf(wall.view(), kHardLeft), 33);
  EXPECT_EQ(without.withPrevious(33, kHardLeft), 33);
}

}  // namespace
}  // namespace wallfollow_rl

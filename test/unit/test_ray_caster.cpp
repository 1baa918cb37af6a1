#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "brute_force_ray.hpp"
#include "wallfollow_rl/ray_caster.hpp"
#include "wall_box.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kDeg = M_PI / 180.0;
constexpr double kTight = 1e-9;  // m: analytic distances must match to rounding
constexpr double kInf = std::numeric_limits<double>::infinity();

World worldOf(std::vector<Wall> walls)
{
  World w;
  w.name = "t";
  w.walls = std::move(walls);
  return w;
}


// Reference: every beam against every edge, by segment intersection.
double bruteForce(const World& world, const Pose2D& o, double angle)
{
  return bruteForceRange(world, o.x, o.y, angle);
}

TEST(RayCaster, HandComputedDistancesToABox)
{
  const World w = worldOf({ box("b", 2.0, 0.0, 1.0, 2.0) });  // faces x = 1.5, 2.5; y = -1, 1
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  ASSERT_EQ(r.size(), 360U);
  EXPECT_NEAR(r[0], 1.5, kTight);
  EXPECT_NEAR(r[30], 1.5 / std::cos(30 * kDeg), kTight);  // hits x = 1.5 at y = 0.866
  EXPECT_NEAR(r[330], 1.5 / std::cos(30 * kDeg), kTight);
  EXPECT_NEAR(r[359], 1.5 / std::cos(1 * kDeg), kTight);  // window wrapping through 0
  EXPECT_EQ(r[45], kInf);                                 // passes the near corner (1.5, 1) on its left
  EXPECT_EQ(r[90], kInf);
  EXPECT_EQ(r[180], kInf);
}

TEST(RayCaster, HeadingRotatesTheFan)
{
  const World w = worldOf({ box("b", 0.0, 2.0, 2.0, 1.0) });  // near face y = 1.5
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, M_PI / 2 }, 10.0, r);
  EXPECT_NEAR(r[0], 1.5, kTight);
  EXPECT_NEAR(r[20], 1.5 / std::cos(20 * kDeg), kTight);
  EXPECT_EQ(r[180], kInf);
}

TEST(RayCaster, InsideASquareRoomAndThroughACorner)
{
  // Room [0, 4]^2 of inner faces, walls 0.2 thick.
  const World w = worldOf({ box("s", 2.0, -0.1, 4.4, 0.2), box("n", 2.0, 4.1, 4.4, 0.2), box("w", -0.1, 2.0, 0.2, 4.4),
                            box("e", 4.1, 2.0, 0.2, 4.4) });
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 1.0, 2.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 3.0, kTight);
  EXPECT_NEAR(r[90], 2.0, kTight);
  EXPECT_NEAR(r[180], 1.0, kTight);
  EXPECT_NEAR(r[270], 2.0, kTight);
  // 45 degrees from (2, 2) runs exactly into the inside corner (4, 4).
  caster.cast({ 2.0, 2.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[45], 2.0 * std::sqrt(2.0), kTight);
  EXPECT_NEAR(r[225], 2.0 * std::sqrt(2.0), kTight);
}

TEST(RayCaster, OutsideCornerExactlyOnABeam)
{
  const World w = worldOf({ box("b", 2.0, 2.0, 2.0, 2.0) });  // corner (1, 1)
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[45], std::sqrt(2.0), kTight);
}

TEST(RayCaster, RangeCutAndOriginInsideAWall)
{
  const World w = worldOf({ box("far", 6.0, 0.0, 1.0, 1.0), box("near", -1.0, 0.0, 0.5, 0.5) });
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, 0.0 }, 3.5, r);
  EXPECT_EQ(r[0], kInf);  // the far box is beyond max_range
  EXPECT_NEAR(r[180], 0.75, kTight);
  caster.cast({ -1.0, 0.1, 0.0 }, 3.5, r);
  for (double v : r)
    ASSERT_EQ(v, 0.0);
}

TEST(RayCaster, MatchesBruteForceAtRandomPoses)
{
  const World w =
      worldOf({ box("s", 4.0, -0.05, 8.2, 0.1), box("n", 4.0, 6.05, 8.2, 0.1), box("w", -0.05, 3.0, 0.1, 6.2),
                box("e", 8.05, 3.0, 0.1, 6.2), box("blk", 4.0, 0.5, 2.0, 1.0), box("thin", 1.1, 3.0, 2.2, 0.05),
                box("rot", 6.0, 2.0, 0.8, 0.3, 0.7) });
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> ux(0.0, 8.0);
  std::uniform_real_distribution<double> uy(0.0, 6.0);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
  for (const BeamLayout layout :
       { BeamLayout{}, BeamLayout{ 90, -M_PI / 4, 0.5 * kDeg }, BeamLayout{ 720, 0.0, 0.5 * kDeg } })
  {
    const RayCaster caster(w, layout);
    std::vector<double> r;
    for (int k = 0; k < 200; ++k)
    {
      const Pose2D o{ ux(gen), uy(gen), uyaw(gen) };
      caster.cast(o, kInf, r);
      for (std::size_t i = 0; i < layout.count; ++i)
      {
        const double expected =
            bruteForce(w, o, o.yaw + layout.angle_min + static_cast<double>(i) * layout.angle_increment);
        if (std::isinf(expected))
          ASSERT_EQ(r[i], kInf) << "pose " << k << " beam " << i;
        else
          ASSERT_NEAR(r[i], expected, kTight) << "pose " << k << " beam " << i;
      }
    }
  }
}

World worldOf(std::vector<Wall> walls, std::vector<Circle> circles)
{
  World w = worldOf(std::move(walls));
  w.circles = std::move(circles);
  return w;
}

// Along a beam at `angle` from the origin to a circle of radius r whose centre lies at distance D
// on the x axis: D cos(angle) - sqrt(r^2 - D^2 sin^2(angle)).
double analyticCircle(double D, double r, double angle)
{
  return D * std::cos(angle) - std::sqrt(r * r - D * D * std::sin(angle) * std::sin(angle));
}

TEST(RayCaster, HandComputedDistancesToACircle)
{
  const World w = worldOf({}, { { "pillar", { 3.0, 0.0 }, 1.0 } });  // seen under +-asin(1/3) = 19.47 deg
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 2.0, kTight);
  for (const int deg : { 1, 5, 10, 15, 19 })
  {
    EXPECT_NEAR(r[deg], analyticCircle(3.0, 1.0, deg * kDeg), kTight) << deg;
    EXPECT_NEAR(r[360 - deg], analyticCircle(3.0, 1.0, deg * kDeg), kTight) << deg;  // through the wrap at 0
  }
  EXPECT_EQ(r[20], kInf);
  EXPECT_EQ(r[340], kInf);
  EXPECT_EQ(r[180], kInf);  // nothing behind
  // Turned by the heading, and from an origin offset in y.
  caster.cast({ 0.0, -3.0, M_PI / 2 }, 10.0, r);  // the centre 3 m ahead of the new origin, up at 45 deg
  const double D = std::hypot(3.0, 3.0);
  EXPECT_NEAR(r[315], analyticCircle(D, 1.0, 0.0), kTight);
  EXPECT_NEAR(r[320], analyticCircle(D, 1.0, 5 * kDeg), kTight);
  EXPECT_NEAR(r[305], analyticCircle(D, 1.0, 10 * kDeg), kTight);
}

TEST(RayCaster, TangentBeamsJustHitOrJustMiss)
{
  // The beam along +x touches a circle of radius 1 centred at (2, 1) at (2, 0).
  std::vector<double> r;
  RayCaster(worldOf({}, { { "c", { 2.0, 1.0 }, 1.0 } }), BeamLayout{}).cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 2.0, kTight);
  EXPECT_EQ(r[359], kInf);
  RayCaster(worldOf({}, { { "c", { 2.0, 1.0 }, 1.0 - 1e-9 } }), BeamLayout{}).cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_EQ(r[0], kInf);
  // 1e-9 m deeper the chord is 2 sqrt(2e-9) long: the hit moves 4.5e-5 m closer.
  RayCaster(worldOf({}, { { "c", { 2.0, 1.0 }, 1.0 + 1e-9 } }), BeamLayout{}).cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 2.0 - std::sqrt(2e-9 + 1e-18), kTight);
  // Beam 30 passes at D sin(15 deg) from a centre D = 2 m out at 45 deg: a radius a millionth larger
  // is met (near the tangent point), a millionth smaller is missed.
  const double D = 2.0;
  const Vec2 centre{ D * std::cos(45 * kDeg), D * std::sin(45 * kDeg) };
  const double touching = D * std::sin(15 * kDeg);
  RayCaster(worldOf({}, { { "c", centre, touching * (1.0 + 1e-6) } }), BeamLayout{}).cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[30], analyticCircle(D, touching * (1.0 + 1e-6), 15 * kDeg), kTight);
  EXPECT_NEAR(r[30], D * std::cos(15 * kDeg), 1e-3);
  EXPECT_NEAR(r[45], D - touching * (1.0 + 1e-6), kTight);
  EXPECT_NEAR(r[59], analyticCircle(D, touching * (1.0 + 1e-6), 14 * kDeg), kTight);
  EXPECT_EQ(r[29], kInf);
  RayCaster(worldOf({}, { { "c", centre, touching * (1.0 - 1e-6) } }), BeamLayout{}).cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_EQ(r[30], kInf);
  EXPECT_EQ(r[60], kInf);
  EXPECT_NEAR(r[31], analyticCircle(D, touching * (1.0 - 1e-6), 14 * kDeg), kTight);
}

TEST(RayCaster, OriginInsideACircleReadsZeroAndCirclesOccludeLikeWalls)
{
  const World w =
      worldOf({ box("wall", 5.0, 0.0, 0.2, 4.0) }, { { "near", { 2.0, 0.0 }, 0.5 }, { "far", { 8.0, 0.0 }, 0.5 } });
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 2.1, 0.2, 1.0 }, 10.0, r);
  for (double v : r)
    ASSERT_EQ(v, 0.0);
  caster.cast({ 0.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 1.5, kTight);  // the near circle hides the wall
  caster.cast({ 3.0, 0.0, 0.0 }, 10.0, r);
  EXPECT_NEAR(r[0], 1.9, kTight);  // the wall hides the far circle
  EXPECT_NEAR(r[180], 0.5, kTight);
  caster.cast({ 0.0, 0.0, 0.0 }, 1.4, r);
  EXPECT_EQ(r[0], kInf);  // the nearest point of the near circle is beyond max_range
}

TEST(RayCaster, CirclesMatchBruteForceAtRandomPoses)
{
  std::vector<Circle> circles = { { "p1", { 2.0, 2.0 }, 0.3 },
                                  { "p2", { 6.5, 4.5 }, 0.05 },
                                  { "leg", { 3.3, 4.9 }, 0.02 },
                                  { "big", { 5.5, 1.5 }, 0.8 },
                                  { "on_wall", { 8.0, 3.0 }, 0.25 } };
  const World w =
      worldOf({ box("s", 4.0, -0.05, 8.2, 0.1), box("n", 4.0, 6.05, 8.2, 0.1), box("w", -0.05, 3.0, 0.1, 6.2),
                box("e", 8.05, 3.0, 0.1, 6.2), box("thin", 1.1, 3.0, 2.2, 0.05) },
              circles);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> ux(0.0, 8.0);
  std::uniform_real_distribution<double> uy(0.0, 6.0);
  std::uniform_real_distribution<double> uyaw(-M_PI, M_PI);
  int circle_hits = 0;
  for (const BeamLayout layout : { BeamLayout{}, BeamLayout{ 90, -M_PI / 4, 0.5 * kDeg } })
  {
    const RayCaster caster(w, layout);
    std::vector<double> r;
    for (int k = 0; k < 300; ++k)
    {
      const Pose2D o{ ux(gen), uy(gen), uyaw(gen) };
      caster.cast(o, kInf, r);
      const World walls_only = worldOf(w.walls);
      for (std::size_t i = 0; i < layout.count; ++i)
      {
        const double angle = o.yaw + layout.angle_min + static_cast<double>(i) * layout.angle_increment;
        const double expected = bruteForce(w, o, angle);
        circle_hits += expected < bruteForce(walls_only, o, angle) ? 1 : 0;
        if (std::isinf(expected))
          ASSERT_EQ(r[i], kInf) << "pose " << k << " beam " << i;
        else
          ASSERT_NEAR(r[i], expected, kTight) << "pose " << k << " beam " << i;
      }
    }
  }
  EXPECT_GT(circle_hits, 1000);  // the circles were seen, not only the walls around them
}


// The grid only chooses which edges and circles are swept; each beam's nearest hit is the same
// minimum, so cast() and castExhaustive() agree to the last bit: in and around random big worlds,
// at the simulator's 7 m and at longer and unlimited ranges, and from far outside the grid.
TEST(RayCaster, TheGridGivesTheExhaustiveDistancesBitForBit)
{
  std::mt19937 gen(2024);
  std::size_t finite = 0;
  std::size_t beams = 0;
  for (const int n : { 40, 300, 1200 })
  {
    const double side = 4.0 * std::sqrt(static_cast<double>(n));
    const World w = randomWorld(gen, n, side);
    std::uniform_real_distribution<double> at(-2.0, side + 2.0);
    std::uniform_real_distribution<double> uyaw(-4.0, 4.0);
    for (const BeamLayout layout : { BeamLayout{}, BeamLayout{ 90, -M_PI / 4, 0.5 * kDeg } })
    {
      const RayCaster caster(w, layout);
      std::vector<double> fast;
      std::vector<double> all;
      for (int k = 0; k < 150; ++k)
      {
        const Pose2D o = k == 0 ? Pose2D{ -900.0, 850.0, 0.3 } : Pose2D{ at(gen), at(gen), uyaw(gen) };
        for (const double range : { 7.0, 30.0, kInf })
        {
          caster.cast(o, range, fast);
          caster.castExhaustive(o, range, all);
          ASSERT_EQ(fast.size(), all.size());
          for (std::size_t i = 0; i < fast.size(); ++i)
          {
            ASSERT_EQ(std::memcmp(&fast[i], &all[i], sizeof(double)), 0)
                << n << " walls, pose " << k << " range " << range << " beam " << i << ": " << fast[i] << " vs "
                << all[i];
            finite += std::isfinite(all[i]) && all[i] > 0.0 ? 1 : 0;
            ++beams;
          }
        }
      }
    }
  }
  EXPECT_GT(finite, beams / 2);  // mostly real hits, not empty space or origins inside walls
}

// An origin deep inside a wall larger than the grid's cells, in a cell that none of the wall's
// edges reach, still reads 0 on every beam, as the exhaustive cast does (beams leaving it would
// otherwise reach the pillars beyond).
TEST(RayCaster, TheGridSeesAnOriginDeepInsideABigWall)
{
  std::vector<Wall> walls{ box("big", 0.0, 0.0, 30.0, 30.0) };
  for (int i = 0; i < 200; ++i)
  {
    walls.push_back(box("p" + std::to_string(i), 0.5 * i, 40.0, 0.2, 0.2));
  }
  const World w = worldOf(std::move(walls));
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> fast;
  std::vector<double> all;
  for (const Pose2D& o : { Pose2D{ 0.1, 0.1, 0.0 }, Pose2D{ -6.7, 7.8, -3.9 }, Pose2D{ 5.0, -9.0, 1.0 } })
  {
    caster.cast(o, kInf, fast);
    caster.castExhaustive(o, kInf, all);
    EXPECT_EQ(fast, std::vector<double>(360, 0.0)) << o.x << ", " << o.y;
    EXPECT_EQ(all, std::vector<double>(360, 0.0)) << o.x << ", " << o.y;
  }
}

TEST(RayCaster, HitsBeyondMaxRangeReadInfinite)
{
  const World w = worldOf({ box("b", 5.0, 0.0, 1.0, 20.0) });  // near face x = 4.5
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.0, 0.0, 0.0 }, 5.0, r);
  EXPECT_NEAR(r[0], 4.5, kTight);
  EXPECT_NEAR(r[20], 4.5 / std::cos(20 * kDeg), kTight);  // 4.79 m
  EXPECT_EQ(r[30], kInf);                                 // 5.196 m: the face's line is in range, the hit is not
}

TEST(RayCaster, RejectsBadLayouts)
{
  const World w = worldOf({ box("b", 2.0, 0.0, 1.0, 1.0) });
  EXPECT_THROW(RayCaster(w, BeamLayout{ 0, 0.0, kDeg }), std::invalid_argument);
  EXPECT_THROW(RayCaster(w, BeamLayout{ 360, 0.0, 0.0 }), std::invalid_argument);
  EXPECT_THROW(RayCaster(w, BeamLayout{ 400, 0.0, kDeg }), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

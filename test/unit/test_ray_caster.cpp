#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "brute_force_ray.hpp"
#include "wallfollow_rl/ray_caster.hpp"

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

Wall box(const std::string& name, double cx, double cy, double sx, double sy, double yaw = 0.0)
{
  Wall w;
  w.name = name;
  w.center = { cx, cy };
  w.size = { sx, sy };
  w.yaw = yaw;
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

TEST(RayCaster, RejectsBadLayouts)
{
  const World w = worldOf({ box("b", 2.0, 0.0, 1.0, 1.0) });
  EXPECT_THROW(RayCaster(w, BeamLayout{ 0, 0.0, kDeg }), std::invalid_argument);
  EXPECT_THROW(RayCaster(w, BeamLayout{ 360, 0.0, 0.0 }), std::invalid_argument);
  EXPECT_THROW(RayCaster(w, BeamLayout{ 400, 0.0, kDeg }), std::invalid_argument);
}

}  // namespace
}  // namespace wallfollow_rl

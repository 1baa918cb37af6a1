// RayCaster's view cells (ray_caster_view.cpp): the cast from an origin's cell list must give the
// exhaustive sweep's distances bit for bit wherever the origin lies in the cell (inside, on its
// borders and corners, in a cell a wall crosses, on the line of a distant wall's face, near or
// inside a wall) and whatever ranges come one after another to the same caster (a cell's lists are
// built for the first range that needs them and rebuilt for a longer one).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "wallfollow_rl/ray_caster.hpp"
#include "wallfollow_rl/world.hpp"
#include "wall_box.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
// Ranges one caster sees in turn: up, down, past the view cells' limit (10 m) and back.
const std::vector<double> kRanges{ 3.5, 7.0, 10.0, 3.5, 10.5, 7.0, kInf, 10.0 };


// Rows x cols closed 6 x 4 m rooms 1 m apart (0.1 m walls overlapping at the corners, faces of a
// row on one line), each with an inner wall, a block and a pillar; the lower-left outer corner at
// (0, 0), so the world's box starts there.
World roomsWorld(int rows, int cols)
{
  World w;
  w.name = "rooms";
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      const double x = 7.0 * c;
      const double y = 5.0 * r;
      const std::string s = "_" + std::to_string(r) + "_" + std::to_string(c);
      w.walls.push_back(box("s" + s, x + 3.0, y + 0.05, 6.0, 0.1));
      w.walls.push_back(box("n" + s, x + 3.0, y + 3.95, 6.0, 0.1));
      w.walls.push_back(box("w" + s, x + 0.05, y + 2.0, 0.1, 4.0));
      w.walls.push_back(box("e" + s, x + 5.95, y + 2.0, 0.1, 4.0));
      w.walls.push_back(box("i" + s, x + 1.0, y + 2.0, 2.0, 0.05));
      w.walls.push_back(box("b" + s, x + 4.0, y + 1.0, 1.0, 0.5, 0.3));
      w.circles.push_back({ "p" + s, { x + 4.5, y + 3.0 }, 0.15 });
    }
  }
  return w;
}


// Origins that probe the cells: random ones, points of the 0.5 m lattice the view grid is cut on
// when the world's box starts at a multiple of 0.5 (cell corners), points on its lines (cell
// borders) and just off them, points on the lines of wall faces (a distant wall seen edge-on) and
// 0.1 mm, 0.9 mm, 1.1 mm and 2 cm off a wall's face, and wall corners.
std::vector<Pose2D> probes(std::mt19937& gen, const World& w, double lo, double hi, int n)
{
  std::uniform_real_distribution<double> at(lo, hi);
  std::uniform_real_distribution<double> yaw(-4.0, 4.0);
  std::uniform_int_distribution<int> lattice(static_cast<int>(2.0 * lo), static_cast<int>(2.0 * hi));
  std::uniform_int_distribution<std::size_t> wall(0, w.walls.size() - 1);
  std::uniform_int_distribution<int> corner(0, 3);
  const std::vector<double> offsets{ 0.0, 1e-13, -1e-13, 1e-9, 1e-4, 9e-4, 1.1e-3, 0.02 };
  std::uniform_int_distribution<std::size_t> offset(0, offsets.size() - 1);
  std::vector<Pose2D> out;
  for (int k = 0; k < n; ++k)
  {
    const double x = at(gen);
    const double y = at(gen);
    // Now and then a heading of many turns (beyond 1e5 rad the ring cast answers).
    const double th = k % 50 == 7 ? yaw(gen) * (k % 100 == 7 ? 1e4 : 1e5) : yaw(gen);
    switch (k % 6)
    {
      case 0:
        out.push_back({ x, y, th });
        break;
      case 1:
        out.push_back({ 0.5 * lattice(gen), 0.5 * lattice(gen), th });
        break;
      case 2:
        out.push_back({ 0.5 * lattice(gen) + offsets[offset(gen)], y, th });
        break;
      case 3: {
        // On (or off) the line of one face of a random wall, anywhere along it.
        const auto c = w.walls[wall(gen)].corners();
        const int i = corner(gen);
        const Vec2 a = c[static_cast<std::size_t>(i)];
        const Vec2 b = c[static_cast<std::size_t>((i + 1) % 4)];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const double t = std::uniform_real_distribution<double>(-3.0, 4.0)(gen);
        const double off = offsets[offset(gen)];
        out.push_back(
            { a.x + t * (b.x - a.x) + off * (b.y - a.y) / len, a.y + t * (b.y - a.y) - off * (b.x - a.x) / len, th });
        break;
      }
      case 4: {
        const auto c = w.walls[wall(gen)].corners();
        const Vec2 p = c[static_cast<std::size_t>(corner(gen))];
        out.push_back({ p.x + offsets[offset(gen)], p.y - offsets[offset(gen)], th });
        break;
      }
      default:
        out.push_back({ 0.5 * lattice(gen), 0.5 * lattice(gen) + offsets[offset(gen)], th });
    }
  }
  return out;
}

// Casts every probe at every range of kRanges with one caster and compares with castExhaustive;
// returns the share of beams that read a finite, positive distance.
double expectBitForBit(const World& w, const std::vector<Pose2D>& poses, const std::vector<double>& ranges,
                       const BeamLayout& layout = BeamLayout{})
{
  const RayCaster caster(w, layout);
  std::vector<double> fast;
  std::vector<double> all;
  std::size_t finite = 0;
  std::size_t beams = 0;
  for (std::size_t k = 0; k < poses.size(); ++k)
  {
    const Pose2D& o = poses[k];
    for (const double range : ranges)
    {
      caster.cast(o, range, fast);
      caster.castExhaustive(o, range, all);
      EXPECT_EQ(fast.size(), all.size());
      for (std::size_t i = 0; i < fast.size() && i < all.size(); ++i)
      {
        if (std::memcmp(&fast[i], &all[i], sizeof(double)) != 0)
        {
          ADD_FAILURE() << w.name << ": pose " << k << " (" << o.x << ", " << o.y << ", " << o.yaw << ") range "
                        << range << " beam " << i << ": " << fast[i] << " vs " << all[i];
          return 0.0;
        }
        finite += std::isfinite(all[i]) && all[i] > 0.0 ? 1 : 0;
        ++beams;
      }
    }
  }
  return static_cast<double>(finite) / static_cast<double>(beams);
}

TEST(RayCasterView, ClosedRoomsGiveTheExhaustiveDistancesBitForBit)
{
  std::mt19937 gen(7);
  const World w = roomsWorld(6, 7);  // 252 walls, 42 circles
  const std::vector<Pose2D> poses = probes(gen, w, -0.5, 36.0, 1500);
  EXPECT_GT(expectBitForBit(w, poses, kRanges), 0.5);
  // A caster whose cells are first built for the longest range, then asked for shorter ones.
  EXPECT_GT(expectBitForBit(w, poses, { 10.0, 3.5, 7.0 }), 0.5);
}

TEST(RayCasterView, RandomWorldsGiveTheExhaustiveDistancesBitForBit)
{
  std::mt19937 gen(11);
  for (const int n : { 80, 400, 1200 })
  {
    const double side = 4.0 * std::sqrt(static_cast<double>(n));
    const World w = randomWorld(gen, n, side);
    const std::vector<Pose2D> poses = probes(gen, w, -1.0, side + 1.0, 400);
    EXPECT_GT(expectBitForBit(w, poses, kRanges), 0.3) << n;
    EXPECT_GT(expectBitForBit(w, poses, { 7.0 }, BeamLayout{ 90, -M_PI / 4, 0.5 * M_PI / 180.0 }), 0.3) << n;
  }
}

// The shipped training world (61 worlds tiled into one), at the LDS-01's range and at 7 m.
TEST(RayCasterView, TheTrainingWorldGivesTheExhaustiveDistancesBitForBit)
{
  const World w = loadWorld(std::string(WORLDS_DIR) + "/training.yaml");
  double lo = kInf;
  double hi = -kInf;
  for (const Wall& wall : w.walls)
  {
    lo = std::min(lo, std::min(wall.center.x, wall.center.y));
    hi = std::max(hi, std::max(wall.center.x, wall.center.y));
  }
  std::mt19937 gen(3);
  const std::vector<Pose2D> poses = probes(gen, w, lo, hi, 1500);
  EXPECT_GT(expectBitForBit(w, poses, { 3.5, 7.0 }), 0.3);
}

// Hits just within max_range of an origin at a view cell's corner (the cell's nearest point to
// them): a cell list that drops items a little too early misses them.
TEST(RayCasterView, HitsJustWithinRangeOfACellCornerAreKept)
{
  World w;
  w.name = "edge of range";
  // The world's box starts at (-7, -5): the view grid's 0.5 m cells then have a corner at
  // (0.5, 0.5), where the origins stand.
  const double range = 7.0;
  w.walls.push_back(box("far_west", -6.75 + 0.5e-7, 0.0, 0.5 + 1e-7, 10.0));  // face at x = 0.5 - (7 - 1e-7)
  for (int i = 0; i < 40; ++i)
  {
    w.walls.push_back(box("p" + std::to_string(i), 3.0 + 0.5 * (i % 8), -4.0 + 2.0 * (i / 8), 0.1, 0.1));
  }
  w.circles.push_back({ "south", { 0.5, 0.5 - range + 1e-7 - 0.2 }, 0.2 });  // nearest point 7 - 1e-7 m away
  std::vector<Pose2D> poses;
  for (const double yaw : { 0.0, 0.3, M_PI })
  {
    poses.push_back({ 0.5, 0.5, yaw });
  }
  EXPECT_GT(expectBitForBit(w, poses, { range, 3.5, range, 10.0 }), 0.1);
  const RayCaster caster(w, BeamLayout{});
  std::vector<double> r;
  caster.cast({ 0.5, 0.5, 0.0 }, range, r);
  EXPECT_NEAR(r[180], range - 1e-7, 1e-9);  // due west: the far wall
  EXPECT_NEAR(r[270], range - 1e-7, 1e-9);  // due south: the circle
}

}  // namespace
}  // namespace wallfollow_rl

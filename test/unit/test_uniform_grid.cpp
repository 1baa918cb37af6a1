// The uniform grid behind the ray caster and the contact check: an item is listed in every cell its
// box meets (so a query never misses it), cells are square and cover the bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "wallfollow_rl/uniform_grid.hpp"

namespace wallfollow_rl
{
namespace
{
std::vector<std::uint32_t> itemsOf(const UniformGrid& g, long i, long j)
{
  return { g.begin(i, j), g.end(i, j) };
}

bool listed(const UniformGrid& g, long i, long j, std::uint32_t item)
{
  const auto items = itemsOf(g, i, j);
  return std::find(items.begin(), items.end(), item) != items.end();
}

TEST(UniformGrid, CoversTheBoundsWithSquareCells)
{
  const UniformGrid g({ 0.0, 0.0, 10.0, 4.0 }, 1.0);
  EXPECT_DOUBLE_EQ(g.cell(), 1.0);
  EXPECT_GE(g.nx(), 10);
  EXPECT_GE(g.ny(), 4);
  const Box2D first = g.cellBox(0, 0);
  const Box2D last = g.cellBox(g.nx() - 1, g.ny() - 1);
  EXPECT_LT(first.x_lo, 0.0);
  EXPECT_LT(first.y_lo, 0.0);
  EXPECT_GT(last.x_hi, 10.0);
  EXPECT_GT(last.y_hi, 4.0);
  EXPECT_EQ(g.column(first.x_lo + 0.5), 0);
  EXPECT_EQ(g.row(last.y_hi - 0.5), g.ny() - 1);
  EXPECT_LT(g.column(-100.0), 0);  // off the grid, unclamped
}

TEST(UniformGrid, ABoxIsListedInEveryCellItMeets)
{
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> at(0.0, 20.0);
  std::uniform_real_distribution<double> size(0.0, 5.0);
  UniformGrid g({ 0.0, 0.0, 25.0, 25.0 }, 1.3);
  std::vector<Box2D> boxes;
  for (std::uint32_t k = 0; k < 200; ++k)
  {
    const double x = at(gen);
    const double y = at(gen);
    boxes.push_back({ x, y, x + size(gen), y + (k % 5 ? size(gen) : 0.0) });  // some of zero height
    g.add(boxes.back(), k);
  }
  g.finish();
  for (std::uint32_t k = 0; k < boxes.size(); ++k)
  {
    const Box2D& b = boxes[k];
    for (long j = 0; j < g.ny(); ++j)
    {
      for (long i = 0; i < g.nx(); ++i)
      {
        const Box2D c = g.cellBox(i, j);
        const bool meets = b.x_lo <= c.x_hi && b.x_hi >= c.x_lo && b.y_lo <= c.y_hi && b.y_hi >= c.y_lo;
        if (meets)
          ASSERT_TRUE(listed(g, i, j, k)) << "box " << k << " cell " << i << "," << j;
        // Far cells do not list it: the lists stay short.
        if (c.x_lo > b.x_hi + g.cell() || c.x_hi < b.x_lo - g.cell())
          ASSERT_FALSE(listed(g, i, j, k)) << "box " << k << " cell " << i << "," << j;
      }
    }
  }
}

TEST(UniformGrid, AHugeAreaGetsBiggerCellsNotMoreThanTheLimit)
{
  const UniformGrid g({ -1000.0, -1000.0, 1000.0, 1000.0 }, 0.1);
  EXPECT_LE(static_cast<std::size_t>(g.nx() * g.ny()), UniformGrid::kMaxCells);
  EXPECT_GT(g.cell(), 0.1);
}

}  // namespace
}  // namespace wallfollow_rl

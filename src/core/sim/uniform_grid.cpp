#include "wallfollow_rl/uniform_grid.hpp"

#include <algorithm>
#include <cmath>

namespace wallfollow_rl
{

UniformGrid::UniformGrid(const Box2D& bounds, double cell)
{
  // A margin of one cell keeps every item's box strictly inside, so rounding at the border never
  // drops one.
  const double width = std::max(bounds.x_hi - bounds.x_lo, 0.0);
  const double height = std::max(bounds.y_hi - bounds.y_lo, 0.0);
  cell_ = std::max(cell, std::sqrt((width * height) / static_cast<double>(kMaxCells)) * 1.5);
  cell_ = std::max(cell_, std::max(width, height) / 400.0);
  inverse_ = 1.0 / cell_;
  x0_ = bounds.x_lo - cell_;
  y0_ = bounds.y_lo - cell_;
  nx_ = static_cast<long>(std::ceil(width * inverse_)) + 2;
  ny_ = static_cast<long>(std::ceil(height * inverse_)) + 2;
  start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
}

long UniformGrid::column(double x) const
{
  return static_cast<long>(std::floor((x - x0_) * inverse_));
}

long UniformGrid::row(double y) const
{
  return static_cast<long>(std::floor((y - y0_) * inverse_));
}

Box2D UniformGrid::cellBox(long i, long j) const
{
  return { x0_ + static_cast<double>(i) * cell_, y0_ + static_cast<double>(j) * cell_,
           x0_ + static_cast<double>(i + 1) * cell_, y0_ + static_cast<double>(j + 1) * cell_ };
}

void UniformGrid::add(const Box2D& box, std::uint32_t item)
{
  // One cell of slack each way: a box on a cell boundary is listed on both sides.
  const long i0 = std::max(0L, column(box.x_lo) - 1);
  const long i1 = std::min(nx_ - 1, column(box.x_hi) + 1);
  const long j0 = std::max(0L, row(box.y_lo) - 1);
  const long j1 = std::min(ny_ - 1, row(box.y_hi) + 1);
  for (long j = j0; j <= j1; ++j)
  {
    for (long i = i0; i <= i1; ++i)
    {
      const Box2D c = cellBox(i, j);
      if (box.x_lo <= c.x_hi + 1e-9 && box.x_hi >= c.x_lo - 1e-9 && box.y_lo <= c.y_hi + 1e-9 &&
          box.y_hi >= c.y_lo - 1e-9)
      {
        pending_.emplace_back(static_cast<std::uint32_t>(j * nx_ + i), item);
      }
    }
  }
}

void UniformGrid::finish()
{
  std::stable_sort(pending_.begin(), pending_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::fill(start_.begin(), start_.end(), 0);
  for (const auto& p : pending_)
  {
    ++start_[p.first + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c)
  {
    start_[c] += start_[c - 1];
  }
  items_.clear();
  items_.reserve(pending_.size());
  for (const auto& p : pending_)
  {
    items_.push_back(p.second);
  }
  pending_.clear();
  pending_.shrink_to_fit();
}

}  // namespace wallfollow_rl

// A uniform grid of square cells over a world's walls: each cell lists the items (edges, circles,
// walls: whatever the owner numbers) whose axis-aligned bounding box meets it, so that a ray cast or
// a contact check visits only what lies near. Built once; read-only afterwards.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace wallfollow_rl
{

struct Box2D
{
  double x_lo = 0.0;
  double y_lo = 0.0;
  double x_hi = 0.0;
  double y_hi = 0.0;
};

class UniformGrid
{
public:
  // At most this many cells: the cell grows for a sparse world spread over a large area.
  static constexpr std::size_t kMaxCells = std::size_t{ 1 } << 18U;

  UniformGrid() = default;
  // Covers `bounds` with square cells of at least `cell` m.
  UniformGrid(const Box2D& bounds, double cell);

  // Lists `item` in every cell `box` meets (boundaries included); call finish() after the last.
  void add(const Box2D& box, std::uint32_t item);
  void finish();

  bool empty() const
  {
    return nx_ == 0;
  }
  long nx() const
  {
    return nx_;
  }
  long ny() const
  {
    return ny_;
  }
  double cell() const
  {
    return cell_;
  }
  // The cell column of x (row of y), unclamped: outside 0..nx-1 for points off the grid.
  long column(double x) const;
  long row(double y) const;
  // The cell's extent.
  Box2D cellBox(long i, long j) const;
  // The items of cell (i, j), which must be on the grid, in the order they were added.
  const std::uint32_t* begin(long i, long j) const
  {
    return items_.data() + start_[static_cast<std::size_t>(j * nx_ + i)];
  }
  const std::uint32_t* end(long i, long j) const
  {
    return items_.data() + start_[static_cast<std::size_t>(j * nx_ + i) + 1];
  }

private:
  double x0_ = 0.0;
  double y0_ = 0.0;
  double cell_ = 1.0;
  double inverse_ = 1.0;
  long nx_ = 0;
  long ny_ = 0;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pending_;  // (cell, item)
  std::vector<std::uint32_t> start_;                              // per cell, into items_ (CSR)
  std::vector<std::uint32_t> items_;
};

}  // namespace wallfollow_rl

#include "wallfollow_rl/state_space.hpp"

#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
const std::array<const char*, kRightBins> kRightNames = { "close", "tilted_close", "good", "tilted_far", "far" };
const std::array<const char*, kFrontBins> kFrontNames = { "close", "medium", "far" };
const std::array<const char*, 2> kCloseFar = { "close", "far" };

// Bins are closed above (paper: close = [0, 0.35], tilted close = (0.35, 0.45], ...), so the bin
// is the number of bounds the distance exceeds.
template <std::size_t N>
int binOf(double d, const std::array<double, N>& bounds)
{
  int b = 0;
  for (double bound : bounds)
  {
    if (d > bound)
    {
      ++b;
    }
  }
  return b;
}

template <std::size_t N>
void checkBounds(const std::array<double, N>& bounds, const char* name)
{
  for (std::size_t i = 0; i < N; ++i)
  {
    if (!(bounds[i] > 0.0) || (i > 0 && !(bounds[i] > bounds[i - 1])))
    {
      throw std::invalid_argument(std::string("state bounds '") + name + "' must be positive and strictly increasing");
    }
  }
}
}  // namespace

StateSpace::StateSpace(const StateConfig& config) : config_(config)
{
  checkBounds(config_.right_bounds, "right");
  checkBounds(config_.front_bounds, "front");
  checkBounds(std::array<double, 1>{ config_.diag_bound }, "diag");
  checkBounds(std::array<double, 1>{ config_.left_bound }, "left");
}

SectorDistances StateSpace::distances(const ScanView& scan) const
{
  SectorDistances d;
  d.right = sectorMin(scan, config_.right);
  d.front = sectorMin(scan, config_.front);
  d.diag = sectorMin(scan, config_.diag);
  d.left = sectorMin(scan, config_.left);
  return d;
}

StateComponents StateSpace::bin(const SectorDistances& d) const
{
  StateComponents c;
  c.right = binOf(d.right, config_.right_bounds);
  c.front = binOf(d.front, config_.front_bounds);
  c.diag = d.diag > config_.diag_bound ? 1 : 0;
  c.left = d.left > config_.left_bound ? 1 : 0;
  return c;
}

int StateSpace::index(const StateComponents& c)
{
  return ((c.right * kFrontBins + c.front) * kDiagBins + c.diag) * kLeftBins + c.left;
}

StateComponents StateSpace::components(int index)
{
  if (index < 0 || index >= kNumStates)
  {
    throw std::out_of_range("state index " + std::to_string(index) + " is not in [0, 60)");
  }
  StateComponents c;
  c.left = index % kLeftBins;
  index /= kLeftBins;
  c.diag = index % kDiagBins;
  index /= kDiagBins;
  c.front = index % kFrontBins;
  c.right = index / kFrontBins;
  return c;
}

std::string StateSpace::label(int index)
{
  const StateComponents c = components(index);
  return std::string("right=") + kRightNames[c.right] + " front=" + kFrontNames[c.front] +
         " diag=" + kCloseFar[c.diag] + " left=" + kCloseFar[c.left];
}

int StateSpace::fromLabel(const std::string& text)
{
  for (int s = 0; s < kNumStates; ++s)
  {
    if (label(s) == text)
    {
      return s;
    }
  }
  return -1;
}

}  // namespace wallfollow_rl

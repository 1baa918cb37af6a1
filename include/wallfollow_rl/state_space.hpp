// The paper's 60 discrete states (§II.A, SPEC §3.2): four scan sectors, each reduced to its
// minimum range and binned. Index layout and labels are shared with every other component
// (COMMON.md): index = ((right*3 + front)*2 + diag)*2 + left.
#pragma once

#include <array>
#include <string>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{

constexpr int kRightBins = 5;
constexpr int kFrontBins = 3;
constexpr int kDiagBins = 2;
constexpr int kLeftBins = 2;
constexpr int kNumStates = kRightBins * kFrontBins * kDiagBins * kLeftBins;

struct StateConfig
{
  // Sectors in degrees CCW from straight ahead (paper eq. 4).
  Sector right{ 245.0, 335.0 };
  Sector front{ -30.0, 30.0 };
  Sector diag{ -90.0, 0.0 };
  Sector left{ 45.0, 135.0 };
  // Upper bounds (inclusive) of every bin but the last, in m (paper eqs. 5-7; eq. 7 means d_left).
  std::array<double, kRightBins - 1> right_bounds{ 0.35, 0.45, 0.55, 0.75 };
  std::array<double, kFrontBins - 1> front_bounds{ 0.5, 0.75 };
  // The paper gives no bins for the right diagonal. 0.5 m = d_w: the diagonal sector overlaps
  // most of the right sector, so with the wall at d_w it reads about d_w; "far" then means the
  // wall ahead-right falls away (an outside corner), "close" that it is there or closing in.
  double diag_bound = 0.5;
  double left_bound = 0.75;
};

// The four sector minima of one scan (m), no-return readings counted as range_max.
struct SectorDistances
{
  double right = 0.0;
  double front = 0.0;
  double diag = 0.0;
  double left = 0.0;
};

// Bin of each sector: right 0..4 (close, tilted_close, good, tilted_far, far), front 0..2
// (close, medium, far), diag 0..1 and left 0..1 (close, far).
struct StateComponents
{
  int right = 0;
  int front = 0;
  int diag = 0;
  int left = 0;
};

class StateSpace
{
public:
  // Throws std::invalid_argument when the bin bounds are not strictly increasing and positive.
  explicit StateSpace(const StateConfig& config = StateConfig());

  const StateConfig& config() const
  {
    return config_;
  }

  SectorDistances distances(const ScanView& scan) const;
  StateComponents bin(const SectorDistances& d) const;
  int stateOf(const ScanView& scan) const
  {
    return index(bin(distances(scan)));
  }

  static int index(const StateComponents& c);
  // Throws std::out_of_range for an index outside [0, 60).
  static StateComponents components(int index);
  // e.g. "right=good front=far diag=close left=far".
  static std::string label(int index);
  // Index of a label as produced by label(), or -1 when it is not one.
  static int fromLabel(const std::string& label);

private:
  StateConfig config_;
};

}  // namespace wallfollow_rl

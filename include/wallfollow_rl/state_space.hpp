// The discrete states (the paper's section II.A): four scan sectors, each reduced to its minimum range and
// binned, and optionally the heading of the right wall. With the paper's bins and no heading
// these are the paper's 60 states, index = ((right*3 + front)*2 + diag)*2 + left; finer right bins
// and a heading feature (the preset's state section) extend the same layout: the right bin count
// follows right_bounds, and the heading bin is the last digit (index*heading_bins + heading).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{

constexpr int kRightBins = 5;
constexpr int kFrontBins = 3;
constexpr int kDiagBins = 2;
constexpr int kLeftBins = 2;
// The paper's state count; a StateSpace with other bins has numStates() states.
constexpr int kNumStates = kRightBins * kFrontBins * kDiagBins * kLeftBins;

struct StateConfig
{
  // Sectors in degrees CCW from straight ahead (paper eq. 4).
  Sector right{ 245.0, 335.0 };
  Sector front{ -30.0, 30.0 };
  Sector diag{ -90.0, 0.0 };
  Sector left{ 45.0, 135.0 };
  // Upper bounds (inclusive) of every bin but the last, in m (paper eqs. 5-7; eq. 7 means d_left).
  // Any number of right bounds: 4 are the paper's bins with its names (close ... far); other
  // counts name each bin by its range in cm ("right=45-50").
  std::vector<double> right_bounds{ 0.35, 0.45, 0.55, 0.75 };
  // Coarser right bins while the front is close (empty: right_bounds there too). Each must be one
  // of right_bounds; a coarse bin is stored as the fine bin that starts where it starts (with
  // right_bounds {0.35, 0.45, 0.5, 0.55, 0.75} and these {0.35, 0.45, 0.55, 0.75}, 0.52 m with the
  // front close is the state "right=45-50 front=close ..."). Finer bins pay for tracking along a
  // wall; at a dead end's end wall they split rare states and leave each too few visits to learn
  // the turn, as the heading did (heading_when_front_close).
  std::vector<double> right_bounds_front_close{};
  std::array<double, kFrontBins - 1> front_bounds{ 0.5, 0.75 };
  // 0: the front distance is the front sector's minimum (the paper's). Above 0 (m): only the
  // returns of the front sector in the lane of this width centred on the robot's heading count
  // (sectorMinInLane), what it would drive into. The sector's edge otherwise catches the wall
  // being followed whenever the robot heads a few degrees into it (0.44 m off, 10 degrees in:
  // 0.68 m, "medium"), and the free end of a wall beside the lane ("close" at 0.6 m, 34 degrees
  // left, at the mouth of a dead end).
  double front_width = 0.0;
  // The paper gives no bins for the right diagonal. 0.5 m = d_w: the diagonal sector overlaps
  // most of the right sector, so with the wall at d_w it reads about d_w; "far" then means the
  // wall ahead-right falls away (an outside corner), "close" that it is there or closing in.
  double diag_bound = 0.5;
  double left_bound = 0.75;
  // Heading of the right wall relative to the robot (off with no bounds, as in the paper): the
  // angle, in degrees, of a line fitted to the returns of heading_sector closer than
  // heading_max_range, positive when the wall ahead comes closer (the robot heads into it).
  // Bounds split it into bins; two bounds {-b, b} give away / parallel / toward, other counts
  // h0 .. hN from away to toward. Fewer than heading_min_points returns (no wall on the right)
  // count as parallel (0 degrees).
  std::vector<double> heading_bounds{};
  Sector heading_sector{ 230.0, 310.0 };
  double heading_max_range = 1.2;
  int heading_min_points = 6;
  // 0: the heading is the line fitted to all those returns. Above 0 (m): it is the PD baseline's
  // bearing instead, the direction of the nearest point of the wall segment formed by the returns
  // within heading_fit_radius of the nearest one (nearestWall), 90 degrees off the robot's right:
  // along a straight wall the same angle, but round a wall's free end (an I-turn, a block's corner)
  // the bearing of the end itself, so that circling it at a constant distance reads parallel. The
  // line through the end face and the side beyond it read "away" while the robot closed in on the
  // side (it passed stub ends 0.3 m off).
  double heading_fit_radius = 0.0;
  // false: with the front close the heading bin is always the middle one (the state says only
  // "front close", as without a heading). Whatever the wall's angle the answer there is to turn
  // away from the front; splitting those rare states three ways leaves each too few visits to
  // learn it (the U-turn's end wall).
  bool heading_when_front_close = true;
  // true: the state also holds the action being driven when the scan arrives (the last decision's),
  // as its last digit (index*kNumActions + action). With a scan-to-command latency and acceleration
  // limits the robot is still turning as that action told it to; without it two scans that look
  // alike need different answers (a hard turn ramping up or one ramping down).
  bool previous_action = false;
};

// The four sector minima of one scan (m), no-return readings counted as range_max.
struct SectorDistances
{
  double right = 0.0;
  double front = 0.0;
  double diag = 0.0;
  double left = 0.0;
  double heading = 0.0;  // degrees, 0 when the state has no heading feature
};

// Bin of each sector: right 0..4 (close, tilted_close, good, tilted_far, far), front 0..2
// (close, medium, far), diag 0..1 and left 0..1 (close, far).
struct StateComponents
{
  int right = 0;
  int front = 0;
  int diag = 0;
  int left = 0;
  int heading = 0;  // 0 when the state has no heading feature
  int previous = 0;  // the action being driven (0 when the state has no previous_action feature)
};

class StateSpace
{
public:
  // Throws std::invalid_argument when the bin bounds are not strictly increasing and positive
  // (heading bounds: strictly increasing), or a heading setting is out of range.
  explicit StateSpace(const StateConfig& config = StateConfig());

  const StateConfig& config() const
  {
    return config_;
  }

  int numStates() const
  {
    return num_states_;
  }
  int rightBins() const
  {
    return static_cast<int>(config_.right_bounds.size()) + 1;
  }
  int headingBins() const
  {
    return config_.heading_bounds.empty() ? 1 : static_cast<int>(config_.heading_bounds.size()) + 1;
  }
  bool hasHeading() const
  {
    return !config_.heading_bounds.empty();
  }
  // kNumActions with the previous_action feature, else 1.
  int previousBins() const;
  // True for the paper's 60 states (its bins, no heading), where the watched states and the hand
  // table are defined.
  bool isPaperLayout() const
  {
    return num_states_ == kNumStates && !hasHeading() && !config_.previous_action;
  }

  // The sectors a state is read from (right, front, diag, left and, with a heading, the heading
  // sector): a scan must cover each of them to be driven on (scanProblem).
  std::vector<Sector> sectors() const;

  SectorDistances distances(const ScanView& scan) const;
  // `previous_action`: the action being driven when the scan arrived (kStraight, the default, for a
  // robot standing still before its first decision); it counts only with the previous_action
  // feature. Throws std::out_of_range for an action outside [0, kNumActions).
  StateComponents bin(const SectorDistances& d, int previous_action = kStraight) const;
  int stateOf(const ScanView& scan, int previous_action = kStraight) const
  {
    return index(bin(distances(scan), previous_action));
  }

  int index(const StateComponents& c) const;
  // `state` with `previous_action` as the action being driven (the state itself without the
  // previous_action feature).
  int withPrevious(int state, int previous_action) const;
  // Throws std::out_of_range for an index outside [0, numStates()).
  StateComponents components(int index) const;
  // e.g. "right=good front=far diag=close left=far" (+ " heading=toward" with a heading, + "
  // driving=slight_left" with the previous action).
  std::string label(int index) const;
  // Index of a label as produced by label(), or -1 when it is not one.
  int fromLabel(const std::string& label) const;
  // All labels in index order.
  const std::vector<std::string>& labels() const
  {
    return labels_;
  }

private:
  std::string makeLabel(int index) const;

  StateConfig config_;
  int num_states_ = 0;
  std::vector<std::string> labels_;
};

// The paper's 60 states (default StateConfig), for what is defined only there: the watched
// states and the hand-written table.
const StateSpace& paperStateSpace();

// Angle in degrees of the line fitted (total least squares) to the returns of `sector` closer
// than max_range, in (-90, 90], positive when the line runs towards the robot's left ahead; 0
// when fewer than min_points returns qualify.
double wallHeading(const ScanView& scan, const Sector& sector, double max_range, int min_points);

// Bearing in degrees of the nearest wall point of `sector` (nearestWall with `fit_radius`), 90
// degrees off the robot's right: positive when that point lies ahead of the right (the robot heads
// towards the wall), in (-180, 180]; 0 when fewer than min_points returns qualify.
double wallBearing(const ScanView& scan, const Sector& sector, double max_range, double fit_radius, int min_points);

}  // namespace wallfollow_rl

// Minimum range over an angular sector of a laser scan, chosen by angle from the scan's own
// metadata so that any beam count and any angle_min work (docs/design.md, "State").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wallfollow_rl/pose2d.hpp"

namespace wallfollow_rl
{

// A ROS-free view of a sensor_msgs/LaserScan: angles in rad, ranges in m.
struct ScanView
{
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  const float* ranges = nullptr;
  std::size_t size = 0;
};

// A sector [from_deg, to_deg] in degrees, counter-clockwise from straight ahead. Bounds may be
// negative or above 360 (e.g. [-30, 30]); the sector always runs CCW from `from_deg` to `to_deg`.
struct Sector
{
  double from_deg = 0.0;
  double to_deg = 0.0;
};

// True when the reading is a real return: finite, above range_min (strictly, since the LDS-01
// driver reports "no return" as 0.0) and not above range_max.
bool isReturn(float range, double range_min, double range_max);

// Minimum over the beams of `scan` whose angle lies in `sector`. "No return" readings (0, NaN,
// +inf, below range_min) count as range_max, i.e. free space. A sector without any beam, or an
// empty scan, gives range_max. Throws std::invalid_argument for a scan with a non-positive
// increment or range_max.
double sectorMin(const ScanView& scan, const Sector& sector);

// sectorMin over only the returns in the lane ahead: those of `sector` at most `half_width` (m) to
// either side of the scanner's forward axis (|r sin(angle)| <= half_width). What the robot would
// drive into if it held its heading; a wall beside the lane (the wall being followed, seen at the
// sector's edge when the robot heads slightly into it, or the free end of a wall on the other
// side) does not count. range_max when no return lies in the lane. Throws as sectorMin does.
double sectorMinInLane(const ScanView& scan, const Sector& sector, double half_width);

// True when a beam at `beam_deg` (degrees CCW from ahead) lies in `sector` (bounds inclusive, with
// a small tolerance for the float angles of a real scan).
bool inSector(double beam_deg, const Sector& sector);

// Why `scan` cannot be driven on, or an empty string when it can. A scan is usable when its
// metadata is sane (angle_min and angle_increment finite, angle_increment > 0; range_max finite
// and > 0; range_min finite, >= 0 and below range_max), every one of `sectors` holds at least one
// beam, and the whole scan has at least `min_returns` real returns (isReturn). A sector with beams
// but no return is free space (the wall is out of range), but a scan with (almost) no return at
// all (all 0, NaN, inf or negative: a failing or covered sensor) is not evidence of open space.
std::string scanProblem(const ScanView& scan, const std::vector<Sector>& sectors, int min_returns);

// The default `min_returns` of every driver (the learner's and the PD follower's
// ~min_scan_returns, the in-process trainer). Small: next to a thin wall seen edge-on (rounding the
// free end of i_turn.yaml's 5 cm wall, on its line) a good scan holds only the 4-5 returns of the
// wall's end face; at 10 the robot stopped there for good (the I-turn failed for every controller).
constexpr int kDefaultMinScanReturns = 3;

// A rectangle in the scan's frame (m; x ahead, y to the left): the robot's body as the scanner
// sees it.
struct BodyBox
{
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
};

// Distance (m) from `body` to the closest real return of `scan` (isReturn), 0 for a return inside
// it, +inf for a scan without a return. Throws std::invalid_argument as sectorMin does.
double bodyClearance(const ScanView& scan, const BodyBox& body);

// Indices of the beams of `scan` that fall inside `sector` (useful to precompute once per scan
// layout).
std::vector<std::size_t> sectorBeams(const ScanView& scan, const Sector& sector);

// How a beam's angle a (rad) becomes degrees for inSector: a * (180 / pi), as the sector minima do,
// or (a * 180) / pi, as wallHeading does; the two may differ in the last bit, and a beam on a bound
// may fall on either side.
enum class DegreesOf
{
  kScaled,
  kDivided
};

// The beams of `scan` in `sector`, ascending: the beams whose angle angle_min + i * increment,
// turned into degrees as `how` says, inSector accepts. Computed once per scan layout (angle_min,
// increment, beam count) and sector on each thread and kept there, so that the loops run on every
// scan visit only their sector's beams, in the order the full sweep did: the same minima and sums,
// bit for bit. The reference is good until the thread's next call.
const std::vector<std::uint32_t>& sectorBeamIndices(const ScanView& scan, const Sector& sector,
                                                    DegreesOf how = DegreesOf::kScaled);

// Fewer returns than this near the nearest one cannot give a wall segment's direction.
constexpr std::size_t kMinSegmentPoints = 3;

// The point nearest the scanner (m, scan frame) of the wall segment through `pts` (at least two
// points): the total-least-squares line through them, clipped to their extent along it. `is_end`
// is set when that point is an end of the segment (a wall's free end seen from beyond it) rather
// than the foot of the perpendicular.
Vec2 nearestOnWallSegment(const std::vector<Vec2>& pts, bool* is_end);

// The nearest wall of `sector` as a wall follower sees it: among the returns closer than
// `max_range`, the ones within `fit_radius` of the nearest return form a segment
// (nearestOnWallSegment; with fewer than kMinSegmentPoints, the nearest return itself, an end).
// `found` is false when fewer than `min_points` returns of the sector qualify.
struct NearestWall
{
  bool found = false;
  Vec2 point;
  bool is_end = true;
  double nearest_range = 0.0;  // m, the nearest qualifying return's range
};
NearestWall nearestWall(const ScanView& scan, const Sector& sector, double max_range, double fit_radius,
                        std::size_t min_points);

}  // namespace wallfollow_rl

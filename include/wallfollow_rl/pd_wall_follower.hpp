// The classical baseline (docs/evaluation.md): a hand-tuned PD right-wall follower on the same scan and the
// same constant 0.2 m/s as the learned policies. ROS-free and stateless: one scan in, (v, w) out.
//
// How it sees the wall: the nearest return among the right-side beams, then a straight line fitted
// (total least squares) through the returns within `fit_radius` of it. The controlled point is
// the point of that wall segment nearest to the scanner: the foot of the perpendicular when it
// lies on the segment (a straight wall), otherwise the segment's end (an outside corner or the
// free end of a thin wall, which the robot then circles). d is its distance and `bearing` its
// angle from the scanner's right (-90°): positive when it lies ahead of abeam, i.e. the robot
// heads into the wall.
//
// Control law, in priority order (REP-103: w > 0 turns left):
// 1. front blocked: min range over the front sector < front_turn_distance -> w = +max_angular.
// 2. wall lost: no right return nearer than lost_distance -> arc right, w = -v / search_radius.
// 3. PD: w = w_ff - kp * (d - d_target) + kd * bearing, clamped to +-max_angular, with
//    w_ff = -v / d while circling a wall end (keeps bearing 0 on an arc of radius d) and 0 on a
//    straight wall. The bearing is the geometric derivative of the error: d' = -v sin(bearing).
//    Linearised, e'' + kd e' + v kp e = 0, so kd = 2 zeta omega and kp = omega^2 / v.
//    d_target is wall_distance, or corridor_wall_distance when the left wall is nearer than
//    corridor_left: a 180° turn at 0.2 m/s sweeps 0.34 m around its centre, so in a one-tile dead
//    end a start a few cm right of the centre line leaves the far wall a margin (worlds/u_turn.yaml
//    passed with 0.50 too; 0.47 keeps 84 % of the corridor in the band, 0.42 only 8 %).
// Always v = linear_speed.
#pragma once

#include <string>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{

struct PdWallFollowerConfig
{
  double linear_speed = 0.2;   // m/s, the learner's constant speed
  double wall_distance = 0.5;  // d_w (m)
  // omega = 1.2 rad/s, zeta = 1: kp = omega^2 / v, kd = 2 omega (tuned on the behaviour worlds).
  double kp = 7.2;                       // rad/s per m of distance error
  double kd = 2.4;                       // rad/s per rad of bearing
  double max_angular = 1.82;             // rad/s, the TurtleBot3 limit
  double front_turn_distance = 0.62;     // m: hard left below this front range
  double lost_distance = 1.0;            // m: no right return nearer -> the wall is lost
  double search_radius = 0.5;            // m: radius of the right arc that looks for a lost wall
  double fit_radius = 0.3;               // m: returns this close to the nearest one form the wall segment
  double corridor_left = 0.65;           // m: left range below this means a corridor
  double corridor_wall_distance = 0.47;  // m: target distance inside a corridor
  // Narrower than the learner's [-30, 30]: at -30° a parallel wall 0.3 m away reads 0.6 m and
  // would look like a blocked front.
  Sector front{ -20.0, 20.0 };   // deg
  Sector left{ 45.0, 135.0 };    // deg, as the learner's left sector
  Sector right{ 200.0, 330.0 };  // deg: right side, wide enough to see a wall end behind
};

enum class PdMode
{
  front_blocked,
  wall_lost,
  follow_wall,
  circle_end,
};

std::string toString(PdMode mode);

struct PdCommand
{
  double v = 0.0;  // m/s
  double w = 0.0;  // rad/s
  PdMode mode = PdMode::wall_lost;
  double distance = 0.0;  // d of the controlled wall point (m); range_max when lost
  double bearing = 0.0;   // rad, see above
  double target = 0.0;    // d_target used (m)
};

class PdWallFollower
{
public:
  // Throws std::invalid_argument for non-positive speeds, gains below 0 or bad distances.
  explicit PdWallFollower(const PdWallFollowerConfig& config = PdWallFollowerConfig());

  // Throws std::invalid_argument for a malformed scan (see sectorMin).
  PdCommand compute(const ScanView& scan) const;

  const PdWallFollowerConfig& config() const
  {
    return config_;
  }

private:
  PdWallFollowerConfig config_;
};

}  // namespace wallfollow_rl

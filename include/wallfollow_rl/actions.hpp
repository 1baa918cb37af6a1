// The five actions of the paper (the paper's section II.B), defined by their names: the paper writes "left" as a
// negative angular speed, REP-103 turns left for positive angular.z, and the names are what the
// paper means (docs/design.md, "Actions").
#pragma once

#include <array>
#include <string>

namespace wallfollow_rl
{

constexpr int kNumActions = 5;

enum Action : int
{
  kHardLeft = 0,
  kSlightLeft = 1,
  kStraight = 2,
  kSlightRight = 3,
  kHardRight = 4,
};

// The TurtleBot3's command limits (the simulator clamps cmd_vel to them): an action must lie within.
constexpr double kMaxLinearSpeed = 0.26;   // m/s
constexpr double kMaxAngularSpeed = 1.82;  // rad/s, either way

struct ActionConfig
{
  double linear_speed = 0.2;  // m/s, the same for every action (paper eq. 10)
  // rad/s of each action in index order, REP-103 (a preset's `actions` section may change them,
  // e.g. hard turns at the TurtleBot3's 1.82 rad/s limit); the paper's by default.
  std::array<double, kNumActions> angular{ 1.5707963267948966, 0.7853981633974483, 0.0, -0.7853981633974483,
                                           -1.5707963267948966 };
};

// Empty when `c` can be driven: linear speed in (0, kMaxLinearSpeed], every angular speed finite and
// within +-kMaxAngularSpeed; else why not, naming the key ("linear_speed", "actions.hard_left").
std::string actionSpeedProblem(const ActionConfig& c);

// Name of action `a` (e.g. "hard_left"); throws std::out_of_range for an invalid index.
const std::string& actionName(int a);

// All names in index order.
const std::array<std::string, kNumActions>& actionNames();

// Index of the action called `name`, or -1 when there is none.
int actionFromName(const std::string& name);

// Angular speed of action `a` in rad/s, REP-103 (positive = left).
double actionAngular(int a);

// True for the two actions at the robot's turning limit, which the intrinsic reward penalises.
bool isHardTurn(int a);

}  // namespace wallfollow_rl

// When an episode ends (the paper's section III.H; docs/design.md, "Episodes") and what it achieved (the EpisodeStats fields). Time comes in
// as scan stamps (s of simulated time); nothing here reads a clock.
#pragma once

#include <string>

namespace wallfollow_rl
{

enum class EndReason
{
  kNone,
  kCollision,
  kStuck,
  kTimeLimit,
  kShutdown,
  kUnusableScan,  // a scan that cannot be driven on (scanProblem): the robot is stopped
};

// "collision", "stuck", "time_limit", "shutdown", "unusable_scan" ("" for kNone), as in
// EpisodeStats.end_reason.
const char* endReasonName(EndReason reason);

struct EpisodeConfig
{
  bool end_on_collision = true;
  // The discrete state has not changed for this long (s): spinning in place or stuck. 30 s lets a
  // well-placed robot run 6 m along a straight wall, whose state does not change either. <= 0: off.
  double stuck_time = 30.0;
  // Simulated length limit (s); 120 s is about one lap of the paper world at 0.2 m/s. <= 0: off.
  double time_limit = 120.0;
  // Half width of the band around d_w counted as "good" in the statistics (paper: 0.45-0.55 m).
  double good_band = 0.05;
};

class EpisodeTracker
{
public:
  EpisodeTracker(const EpisodeConfig& config, double desired_distance);

  // First scan of the episode: its stamp and state.
  void begin(double stamp, int state);

  // A later scan: records the step taken to reach it (reward, commanded linear speed held since
  // the previous scan, the right distance there) and returns why the episode ends there, if it
  // does. Collision wins over stuck, stuck over the time limit.
  EndReason step(double stamp, int state, bool collision, double reward, double linear_speed, double d_right);

  int steps() const
  {
    return steps_;
  }
  double simTime() const
  {
    return last_stamp_ - start_stamp_;
  }
  double totalReward() const
  {
    return total_reward_;
  }
  double distance() const
  {
    return distance_;
  }
  // Share of steps with |d_right - d_w| <= good_band; 0 before the first step.
  double goodBandShare() const;
  // Mean |d_right - d_w| over the steps (m); 0 before the first step.
  double meanAbsError() const;

private:
  EpisodeConfig config_;
  double desired_distance_;
  double start_stamp_ = 0.0;
  double last_stamp_ = 0.0;
  double last_change_stamp_ = 0.0;
  int state_ = -1;
  int steps_ = 0;
  int good_steps_ = 0;
  double total_reward_ = 0.0;
  double distance_ = 0.0;
  double abs_error_sum_ = 0.0;
};

}  // namespace wallfollow_rl

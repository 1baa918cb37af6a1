#include "wallfollow_rl/episode_tracker.hpp"

#include <cmath>

namespace wallfollow_rl
{
namespace
{
// Stamps are sums of 0.1 s periods and carry rounding error; a limit reached "exactly" must count.
constexpr double kStampTolerance = 1e-6;
}  // namespace

const char* endReasonName(EndReason reason)
{
  switch (reason)
  {
    case EndReason::kCollision:
      return "collision";
    case EndReason::kStuck:
      return "stuck";
    case EndReason::kTimeLimit:
      return "time_limit";
    case EndReason::kShutdown:
      return "shutdown";
    case EndReason::kUnusableScan:
      return "unusable_scan";
    case EndReason::kNone:
      break;
  }
  return "";
}

EpisodeTracker::EpisodeTracker(const EpisodeConfig& config, double desired_distance)
  : config_(config), desired_distance_(desired_distance)
{}

void EpisodeTracker::begin(double stamp, int state)
{
  *this = EpisodeTracker(config_, desired_distance_);
  start_stamp_ = stamp;
  last_stamp_ = stamp;
  last_change_stamp_ = stamp;
  state_ = state;
}

EndReason EpisodeTracker::step(double stamp, int state, bool collision, double reward, double linear_speed,
                               double d_right)
{
  distance_ += std::abs(linear_speed) * (stamp - last_stamp_);
  last_stamp_ = stamp;
  ++steps_;
  total_reward_ += reward;
  const double error = std::abs(d_right - desired_distance_);
  abs_error_sum_ += error;
  if (error <= config_.good_band)
  {
    ++good_steps_;
  }
  if (state != state_)
  {
    state_ = state;
    last_change_stamp_ = stamp;
  }
  if (collision && config_.end_on_collision)
  {
    return EndReason::kCollision;
  }
  if (config_.stuck_time > 0.0 && stamp - last_change_stamp_ >= config_.stuck_time - kStampTolerance)
  {
    return EndReason::kStuck;
  }
  if (config_.time_limit > 0.0 && stamp - start_stamp_ >= config_.time_limit - kStampTolerance)
  {
    return EndReason::kTimeLimit;
  }
  return EndReason::kNone;
}

double EpisodeTracker::goodBandShare() const
{
  return steps_ > 0 ? static_cast<double>(good_steps_) / steps_ : 0.0;
}

double EpisodeTracker::meanAbsError() const
{
  return steps_ > 0 ? abs_error_sum_ / steps_ : 0.0;
}

}  // namespace wallfollow_rl

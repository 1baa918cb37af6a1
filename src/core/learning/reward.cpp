#include "wallfollow_rl/reward.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/actions.hpp"

namespace wallfollow_rl
{

Reward::Reward(const RewardConfig& config) : config_(config)
{
  const double all[] = { config.desired_distance, config.band,         config.in_band_reward,  config.sine_amplitude,
                         config.sine_offset,      config.sine_divisor, config.front_weight,    config.hard_turn_weight,
                         config.collision_reward, config.clearance,    config.clearance_weight };
  for (double v : all)
  {
    if (!std::isfinite(v))
    {
      throw std::invalid_argument("reward constants must be finite");
    }
  }
  if (!(config.band > 0.0) || config.sine_divisor == 0.0)
  {
    throw std::invalid_argument("reward band must be positive and sine_divisor non-zero");
  }
  if (config.clearance < 0.0)
  {
    throw std::invalid_argument("reward clearance must not be negative");
  }
}

double Reward::extrinsic(double d_right, double d_front) const
{
  double cost = 0.0;
  const double nearest = std::min(d_right, d_front);
  if (nearest < config_.clearance)
  {
    cost = config_.clearance_weight * (config_.clearance - nearest) / config_.clearance;
  }
  const double error = std::abs(d_right - config_.desired_distance);
  if (error < config_.band)
  {
    const double share = error / config_.band;
    return (config_.graded ? config_.in_band_reward * (1.0 - share * share) : config_.in_band_reward) - cost;
  }
  const double x = config_.mirror_close ? std::abs(d_right - config_.sine_offset) : d_right - config_.sine_offset;
  return -config_.sine_amplitude * std::sin(M_PI * x / config_.sine_divisor) + config_.front_weight * d_front - cost;
}

double Reward::intrinsic(int action) const
{
  return isHardTurn(action) ? -config_.hard_turn_weight * std::abs(actionAngular(action)) : 0.0;
}

double Reward::operator()(int action, double d_right, double d_front, bool collision) const
{
  return extrinsic(d_right, d_front) + intrinsic(action) + (collision ? config_.collision_reward : 0.0);
}

}  // namespace wallfollow_rl

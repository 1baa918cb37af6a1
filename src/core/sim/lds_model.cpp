#include "wallfollow_rl/lds_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
// The dropout generator's seed is the noise's moved by this constant: two streams from one seed.
constexpr std::uint64_t kDropoutStream = 0xD1B54A32D192ED03ULL;
}  // namespace

LdsModel::LdsModel(LdsConfig config)
  : config_(config), gauss_(config.seed), dropouts_(config.seed + kDropoutStream)
{
  setDropout(config_.dropout);
  if (!(config_.range_min >= 0.0) || !(config_.range_max > config_.range_min))
  {
    throw std::invalid_argument("LDS range limits need 0 <= range_min < range_max");
  }
  if (!(config_.accuracy_sigmas > 0.0) || !(config_.near_accuracy >= 0.0) || !(config_.far_accuracy_ratio >= 0.0))
  {
    throw std::invalid_argument("LDS accuracy figures must be >= 0 and accuracy_sigmas > 0");
  }
}

void LdsModel::reseed(std::uint64_t seed)
{
  gauss_.reseed(seed);
  dropouts_.reseed(seed + kDropoutStream);
}

void LdsModel::setDropout(double share)
{
  if (!(share >= 0.0 && share <= 1.0))
  {
    throw std::invalid_argument("LDS dropout must be a share in [0, 1]");
  }
  config_.dropout = share;
}

double LdsModel::sigma(double range) const
{
  const double accuracy = range < config_.near_limit ? config_.near_accuracy : config_.far_accuracy_ratio * range;
  return accuracy / config_.accuracy_sigmas;
}

float LdsModel::noReturnValue() const
{
  return config_.no_return == NoReturn::kZero ? 0.0F : std::numeric_limits<float>::infinity();
}

void LdsModel::measure(const std::vector<double>& distances, std::vector<float>& readings)
{
  readings.resize(distances.size());
  const float none = noReturnValue();
  for (std::size_t i = 0; i < distances.size(); ++i)
  {
    double r = distances[i];
    if (config_.noise)
    {
      // Every beam draws its deviate, hit or not, so a beam's noise does not depend on the others.
      const double z = gauss_.normal();
      if (std::isfinite(r))
      {
        r += sigma(r) * z;
      }
    }
    readings[i] = (r >= config_.range_min && r <= config_.range_max) ? static_cast<float>(r) : none;
  }
  if (config_.dropout > 0.0)
  {
    for (float& reading : readings)
    {
      if (dropouts_.uniform() < config_.dropout)
      {
        reading = none;
      }
    }
  }
}

}  // namespace wallfollow_rl

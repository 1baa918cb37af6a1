#include "wallfollow_rl/lds_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallfollow_rl
{

LdsModel::LdsModel(LdsConfig config) : config_(config), gauss_(config.seed)
{
  if (!(config_.range_min >= 0.0) || !(config_.range_max > config_.range_min))
  {
    throw std::invalid_argument("LDS range limits need 0 <= range_min < range_max");
  }
  if (!(config_.accuracy_sigmas > 0.0) || !(config_.near_accuracy >= 0.0) || !(config_.far_accuracy_ratio >= 0.0))
  {
    throw std::invalid_argument("LDS accuracy figures must be >= 0 and accuracy_sigmas > 0");
  }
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
}

}  // namespace wallfollow_rl

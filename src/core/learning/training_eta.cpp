#include "wallfollow_rl/training_eta.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wallfollow_rl
{

TrainingEta::TrainingEta(int first_episode, int total_episodes, double max_steps_per_episode)
  : first_(first_episode), total_(total_episodes), max_steps_(std::max(1.0, max_steps_per_episode))
{}

void TrainingEta::add(int episode, long steps, double wall_s)
{
  const double x = episode;
  const double y = static_cast<double>(steps);
  min_steps_ = n_ == 0.0 ? y : std::min(min_steps_, y);
  n_ += 1.0;
  sx_ += x;
  sy_ += y;
  sxx_ += x * x;
  sxy_ += x * y;
  steps_ += steps;
  wall_ = wall_s;
  last_episode_ = episode;
}

double TrainingEta::stepsPerSecond() const
{
  return wall_ > 0.0 ? static_cast<double>(steps_) / wall_ : 0.0;
}

double TrainingEta::secondsLeft() const
{
  if (n_ == 0.0 || stepsPerSecond() <= 0.0)
    return -1.0;
  const double mean_y = sy_ / n_;
  const double var_x = sxx_ - sx_ * sx_ / n_;
  const double slope = var_x > 1e-9 ? (sxy_ - sx_ * sy_ / n_) / var_x : 0.0;
  const double mean_x = sx_ / n_;
  double steps_left = 0.0;
  for (int e = std::max(last_episode_, first_ - 1) + 1; e <= total_; ++e)
  {
    const double predicted = mean_y + slope * (e - mean_x);
    steps_left += std::min(max_steps_, std::max(min_steps_, predicted));
  }
  return steps_left / stepsPerSecond();
}

std::string formatDuration(double seconds)
{
  if (!(seconds >= 0.0))
    return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
  return buf;
}

}  // namespace wallfollow_rl

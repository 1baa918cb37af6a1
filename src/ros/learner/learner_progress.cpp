// The learner's progress line (learner_progress.hpp).
#include "learner_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wallfollow_rl
{

ProgressReport::ProgressReport(const LearnerSettings& settings, int first_episode, double max_steps_per_episode)
  : settings_(settings)
  , started_wall_(ros::WallTime::now())
  , last_wall_(started_wall_)
  , eta_(first_episode, settings.episodes, max_steps_per_episode)
{}

void ProgressReport::report(const EpisodeSummary& s, int /*episodes_done*/, long total_steps, bool force)
{
  const ros::WallTime now = ros::WallTime::now();
  const double elapsed = std::max(1e-9, (now - started_wall_).toSec());
  eta_.add(s.episode, s.steps, elapsed);
  if (!force && (now - last_wall_).toSec() < settings_.progress_period)
  {
    return;
  }
  last_wall_ = now;
  char line[256];
  std::snprintf(line, sizeof(line),
                "[%s] episode %d/%d  eps %.3f  steps %d  return %.1f  end %s  %.0f steps/s  %s so far, ETA %s",
                settings_.mode.c_str(), s.episode, settings_.episodes, s.epsilon, s.steps, s.total_reward,
                endReasonName(s.end), total_steps / elapsed, formatDuration(elapsed).c_str(),
                formatDuration(eta_.secondsLeft()).c_str());
  if (isatty(fileno(stdout)))
  {
    std::printf("\r\033[K%s%s", line, force ? "\n" : "");
    std::fflush(stdout);
  }
  else
  {
    ROS_INFO_STREAM_NAMED("progress", line);
  }
}

}  // namespace wallfollow_rl

// The learner's progress line (learner_progress.hpp).
#include "learner_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wallfollow_rl
{
namespace
{
std::string formatDuration(double seconds)
{
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
  {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  }
  else
  {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", s / 60, s % 60);
  }
  return buf;
}
}  // namespace

ProgressReport::ProgressReport(const LearnerSettings& settings, int first_episode)
  : settings_(settings), first_episode_(first_episode), started_wall_(ros::WallTime::now()), last_wall_(started_wall_)
{}

void ProgressReport::report(const EpisodeSummary& s, int episodes_done, long total_steps, bool force)
{
  const ros::WallTime now = ros::WallTime::now();
  if (!force && (now - last_wall_).toSec() < settings_.progress_period)
  {
    return;
  }
  last_wall_ = now;
  const double elapsed = std::max(1e-9, (now - started_wall_).toSec());
  const int done_here = episodes_done - first_episode_ + 1;
  const double eta = elapsed / std::max(1, done_here) * (settings_.episodes - episodes_done);
  char line[256];
  std::snprintf(line, sizeof(line), "[%s] episode %d/%d  eps %.3f  steps %d  return %.1f  end %s  %.0f steps/s  ETA %s",
                settings_.mode.c_str(), s.episode, settings_.episodes, s.epsilon, s.steps, s.total_reward,
                endReasonName(s.end), total_steps / elapsed, formatDuration(eta).c_str());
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

// The time a training has left, from steps and wall time rather than from episodes: episodes grow
// longer as exploration falls (a greedy table drives until its time limit), so "episodes left x
// seconds per episode so far" runs low -- 2-3x at the start of a run. ROS-free and clock-free:
// the caller passes the wall time.
#pragma once

#include <string>
#include <vector>

namespace wallfollow_rl
{

class TrainingEta
{
public:
  // `first_episode`..`total_episodes` is what this run trains; `max_steps_per_episode` (> 0) bounds
  // an episode (its time limit in scans).
  TrainingEta(int first_episode, int total_episodes, double max_steps_per_episode);

  // A finished episode of `steps` steps, `wall_s` seconds of wall time after the run began.
  void add(int episode, long steps, double wall_s);

  // Seconds left for the episodes not yet trained: their steps, predicted by a straight line
  // through the steps per episode so far (clamped to [the smallest seen, the episode bound]),
  // at the steps per wall second so far. Negative before the first episode (unknown).
  double secondsLeft() const;
  double stepsPerSecond() const;

private:
  int first_;
  int total_;
  double max_steps_;
  int last_episode_ = 0;
  double wall_ = 0.0;
  long steps_ = 0;
  // Least squares sums over (episode, steps).
  double n_ = 0.0, sx_ = 0.0, sy_ = 0.0, sxx_ = 0.0, sxy_ = 0.0;
  double min_steps_ = 0.0;
};

// "1m05s", "2h03m".
std::string formatDuration(double seconds);

}  // namespace wallfollow_rl

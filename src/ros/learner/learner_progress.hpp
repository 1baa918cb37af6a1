// The learner's progress line: episode, ε, return, steps/s, the time so far and the time left
// (from steps and wall time: TrainingEta), every ~progress_period wall s (in place on a terminal,
// to the log otherwise).
#pragma once

#include <ros/ros.h>

#include <string>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/training_eta.hpp"

namespace wallfollow_rl
{

class ProgressReport
{
public:
  // `first_episode`: the first episode this run does (a resumed run starts later).
  // `max_steps_per_episode`: an episode's time limit in scans (bounds the prediction).
  ProgressReport(const LearnerSettings& settings, int first_episode, double max_steps_per_episode);

  // `force`: the last episode, always reported.
  void report(const EpisodeSummary& s, int episodes_done, long total_steps, bool force);

private:
  const LearnerSettings& settings_;
  ros::WallTime started_wall_;
  ros::WallTime last_wall_;
  TrainingEta eta_;
};

}  // namespace wallfollow_rl

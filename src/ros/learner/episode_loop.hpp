// Train and evaluate modes: episodes driven by scans, with the simulator's resets (or a played
// bag), the lockstep protocol (docs/design.md, "Lockstep protocol"), checkpoints and the end.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>

#include "bag_comparison.hpp"
#include "collision_tracker.hpp"
#include "learner_output.hpp"
#include "learner_setup.hpp"
#include "learner_progress.hpp"
#include "reset_client.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

namespace wallfollow_rl
{

class EpisodeLoop
{
public:
  EpisodeLoop(ros::NodeHandle nh, LearnerSetup& setup, LearnerOutput& output);

  // Collisions: subscribed before the scans.
  void subscribe(const ros::TransportHints& hints);
  // After the publishers: the comparison with a played bag (~compare_recorded) and the reset service.
  void connect();

  void handleScan(const sensor_msgs::LaserScan& msg);
  // Connecting, the reset and command watchdogs and the end of a played bag.
  void onTimer(const ros::WallTime& now, const ros::Subscriber& scan_sub);
  // A stop by signal: in training the table (and the partial episode's row) are saved.
  void stopOnSignal();

  bool done() const
  {
    return phase_ == Phase::kDone;
  }
  int exitCode() const
  {
    return exit_code_;
  }
  long totalSteps() const
  {
    return total_steps_;
  }

private:
  enum class Phase
  {
    kConnecting,    // waiting for the simulator's topics and services
    kAwaitingScan,  // reset done, waiting for the first scan stamped >= reset stamp
    kRunning,       // inside an episode
    kDone,
  };

  bool learning() const
  {
    return setup_.settings().mode_id == LearnerMode::kTrain;
  }
  // True (after a warning, with the episode set to start again) when the scan's stamp is older
  // than the last one's: the simulator was restarted under this node.
  bool simulatorRestarted(const ros::Time& stamp);
  void ignoreBefore(const ros::Time& stamp);
  void startEpisode();
  bool requestReset();
  void endEpisode();
  void finish();
  // TrainingRun::writeLastTable; false after a logged error.
  bool saveFinalTables();
  // The checkpoint selection if there is one (TrainingRun::choose); false after a logged error.
  bool select();
  // A resumed training with nothing left to train: writes what a kill left unwritten, else nothing.
  void completeFinished();
  // Lockstep: the contact waits of the run, on one line (bench/lockstep_table.py reads it).
  void reportContactWaits() const;
  void writeBagReport();

  ros::NodeHandle nh_;
  LearnerSetup& setup_;
  LearnerOutput& output_;
  const LearnerSettings& settings_;
  CollisionTracker collisions_;
  UnusableScans unusable_;
  ProgressReport progress_;
  std::unique_ptr<BagComparison> bag_;  // evaluate on a played bag with ~compare_recorded
  ResetClient reset_client_;

  Phase phase_ = Phase::kConnecting;
  int next_episode_ = 1;  // 1-based number of the episode to run next
  int episodes_done_ = 0;
  ros::Time ignore_before_;  // scans stamped earlier belong to the previous episode
  ResentScanFilter resent_;
  ros::WallTime reset_wall_;        // when the last reset was answered (watchdog)
  ros::WallTime first_reset_wall_;  // the first episode's reset: the start of the steps/s figure
  long total_steps_ = 0;
  bool have_scan_stamp_ = false;
  ros::Time last_scan_stamp_;
  int exit_code_ = 0;
};

}  // namespace wallfollow_rl

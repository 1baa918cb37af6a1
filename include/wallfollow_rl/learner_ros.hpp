// ROS adapter of the learner (docs/nodes.md): modes train, run and evaluate around wallfollow_rl::Agent.
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <fstream>
#include <memory>
#include <string>

#include "wallfollow_rl/scan_view_ros.hpp"
#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/episode_log.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/record_ledger.hpp"
#include "wallfollow_rl/recorded_actions.hpp"
#include "wallfollow_rl/reward.hpp"
#include "wallfollow_rl/start_selector.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/update_strategy.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

enum class LearnerMode
{
  kTrain,     // learn, checkpoint, save
  kRun,       // greedy from a table, scan in and cmd_vel out only (a real robot)
  kEvaluate,  // greedy with episodes and statistics (simulator resets, or a played bag)
};

// "train", "run", "evaluate"; false for any other name.
bool parseLearnerMode(const std::string& name, LearnerMode* mode);

// The node's own parameters (the learning ones go to AgentConfig).
struct LearnerSettings
{
  std::string mode = "train";  // train | run | evaluate, as given (for messages)
  LearnerMode mode_id = LearnerMode::kTrain;
  std::string preset;  // preset YAML (read here; the other parameters override it)
  std::string algorithm = "sarsa_lambda";
  int episodes = 100;         // train / evaluate (with resets)
  std::string out;            // output directory (train, evaluate)
  std::string q_table;        // run / evaluate: the table; train: optional starting table
  std::string launch_dir;     // relative out / q_table / world paths start here (user's cwd)
  bool resume = false;        // train: continue from <out>/checkpoint.yaml
  int checkpoint_every = 50;  // episodes; 0: only at the end
  int sim_seed = -1;          // metadata only; -1: same as seed
  std::string world;          // bare name (worlds_dir/<name>.yaml) or path: start names, metadata
  std::string worlds_dir;
  std::string start_selection = "cycle";
  std::string watched_states;    // YAML file; empty: none
  bool use_reset = true;         // false: evaluate a played bag, no simulator services
  double progress_period = 1.0;  // wall s between progress lines
  double reset_retry = 5.0;      // wall s without a scan after a reset before it is repeated
  double scan_timeout = 1.0;     // run: wall s without a scan before the robot is stopped
  bool lockstep = false;         // the simulator waits for every command
  // Lockstep: a scan with a return closer than contact_range (m) may follow a contact whose message
  // is still in flight (it travels on its own connection, and roscpp writes both asynchronously);
  // wait up to collision_wait (wall s) for it. The body reaches at most 0.21 m from the LDS-01
  // (+5 % noise), so a farther scan cannot follow a contact. Late messages were measured at most
  // 0.3 ms behind their scan; without the wait, runs were not repeatable.
  double contact_range = 0.28;
  double collision_wait = 0.003;
  // evaluate on a played bag (use_reset false): compare with the recorded actions on
  // recorded/transition (or recorded/cmd_vel), and end when no scan came for bag_end_timeout wall s.
  bool compare_recorded = false;
  // A recorder listens on `transition` (train, run: record:=true): nothing starts before it does.
  bool wait_for_recorder = false;
  // Train: nothing starts before something subscribes to `episode` (a monitor that must see every
  // episode, e.g. the end-to-end rostest; a short run can otherwise end before it connects).
  bool wait_for_episode_subscriber = false;
  // Wall-clock pace of the commands (Hz), 0: as fast as the simulator answers. A recorder that
  // falls behind a lockstep run loses messages (its queues hold 100), so recording launches pace.
  double max_step_rate = 0.0;
  double bag_end_timeout = 3.0;
  // A scan with fewer real returns than this (or bad metadata, or a state sector without a beam)
  // is not driven on: the robot is stopped (zero cmd_vel) with a warning, in every mode.
  int min_scan_returns = kDefaultMinScanReturns;
};

// Parameter tree (XmlRpc) as YAML, so the core parser reads the learner's private parameters.
YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value);

class LearnerRos
{
public:
  LearnerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~LearnerRos();

  // Reads and checks every parameter, loads tables and the strategy, connects topics. False (with
  // one clear error logged) on bad configuration.
  bool init();

  // Processes callbacks until the work is done (training or evaluation over) or `stop` is set by a
  // signal handler; on a stop during training it saves the table (atomically) and the partial
  // episode's row, in run mode it stops the robot. Returns the process exit code.
  int spin(const volatile std::sig_atomic_t& stop);

private:
  enum class Phase
  {
    kConnecting,    // waiting for the simulator's topics and services
    kAwaitingScan,  // reset done, waiting for the first scan stamped >= reset stamp
    kRunning,       // inside an episode
    kDone,
  };

  bool readSettings();
  // The parameters and the strategy, starting table and hyperparameters (setUpExperiment).
  ExperimentRequest experimentRequest() const;
  bool setUpTraining(const YAML::Node& root, ExperimentRequest request);
  bool setUpGreedy(const YAML::Node& root, ExperimentRequest request);
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void handleScan(const sensor_msgs::LaserScan& msg);
  // True (after a warning, with the episode set to start again) when the scan's stamp is older
  // than the last one's: the simulator was restarted under this node.
  bool simulatorRestarted(const ros::Time& stamp);
  // Zero cmd_vel: the answer to a scan that cannot be driven on.
  void publishStop();
  void collisionCallback(const Collision::ConstPtr& msg);
  bool collidedAt(const ros::Time& stamp, const ScanView& view);
  void timerCallback(const ros::WallTimerEvent& event);
  void startEpisode();
  bool requestReset();
  void endEpisode();
  void finish();
  void stopOnSignal();
  bool learningMode() const
  {
    return settings_.mode_id == LearnerMode::kTrain;
  }
  void publishCommand(int action);
  void publishTransition(const StepRecord& r, const ros::Time& stamp);
  void publishEpisode(const EpisodeSummary& s, const ros::Time& stamp);
  void reportProgress(bool force);
  QTableMetadata metadata(int episodes_done) const;
  void save(const std::string& path, int episodes_done) const;
  std::string outPath(const std::string& name) const;
  std::string resolvePath(const std::string& path) const;
  bool setUpStarts();
  // learner_ros_bag.cpp: run-mode transitions and the comparison with a recording.
  void setUpBag();
  void publishRunTransition(const ScanView& view, const ros::Time& stamp, int action);
  void compareScan(const ScanView& view, const ros::Time& stamp);
  void recordedTransitionCallback(const Transition::ConstPtr& msg);
  void recordedCommandCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void logComparison(const ActionComparison& c);
  bool bagEnded(const ros::WallTime& now) const;
  // The recorder is taken to listen once `transition` has a subscriber and `cmd_vel` one besides
  // the simulator. Any other subscriber counts too (a `rostopic echo transition` started before the
  // recorder makes the bag begin late), so tests count progress on `scan`.
  bool recorderReady() const
  {
    return !settings_.wait_for_recorder || (transition_pub_.getNumSubscribers() > 0 &&
                                            cmd_pub_.getNumSubscribers() > 1 && (!ledger_ || ledger_->listening()));
  }
  bool episodeSubscriberReady() const
  {
    return !settings_.wait_for_episode_subscriber || episode_pub_.getNumSubscribers() > 0;
  }
  void writeBagReport();

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  PrivateParams private_params_{ pnh_ };
  LearnerSettings settings_;
  std::uint64_t seed_ = 0;
  std::map<std::string, std::string> hyperparameters_;

  std::shared_ptr<UpdateStrategy> strategy_;
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<StartSelector> starts_;
  std::unique_ptr<EpisodeCsvWriter> csv_;

  ros::CallbackQueue collision_queue_;  // drained by the scan callback, so a contact precedes its scan
  ros::Subscriber scan_sub_;
  ros::Subscriber collision_sub_;
  ros::Publisher cmd_pub_;
  ros::Publisher transition_pub_;
  ros::Publisher episode_pub_;
  ros::ServiceClient reset_client_;
  ros::WallTimer timer_;
  MasterWatch master_watch_{ "learner" };

  Phase phase_ = Phase::kConnecting;
  int next_episode_ = 1;  // 1-based number of the episode to run next
  int episodes_done_ = 0;
  ros::Time ignore_before_;  // scans stamped earlier belong to the previous episode
  ResentScanFilter resent_;
  // The command answering the last scan, until the next scan arrives (lockstep watchdog).
  geometry_msgs::Twist last_cmd_;
  ros::WallTime last_cmd_wall_;
  bool cmd_outstanding_ = false;
  bool collision_pending_ = false;
  ros::Time collision_stamp_;
  ros::WallTime reset_wall_;  // when the last reset was answered (watchdog)
  ros::WallTime scan_wall_;   // when the last scan arrived (run-mode watchdog)
  ros::WallTime started_wall_;
  ros::WallTime first_reset_wall_;  // the first episode's reset: the start of the steps/s figure
  ros::WallTime last_progress_wall_;
  long total_steps_ = 0;
  long unusable_scans_ = 0;
  bool have_scan_stamp_ = false;
  ros::Time last_scan_stamp_;
  int first_episode_ = 1;
  int exit_code_ = 0;

  // Run mode: the previous scan's state and action, for its `transition`.
  std::unique_ptr<Reward> run_reward_;
  bool run_has_previous_ = false;
  int run_state_ = 0;
  int run_action_ = 0;
  int run_step_ = 0;
  ros::Time run_stamp_;
  // Evaluate on a played bag.
  std::unique_ptr<RecordedActions> recorded_;
  ros::Subscriber recorded_transition_sub_;
  ros::Subscriber recorded_cmd_sub_;
  std::ofstream comparison_csv_;
  ros::WallTime last_scan_wall_;
  bool bag_report_written_ = false;
  // Recording (wait_for_recorder): tells bag_recorder what was published (learner_ros_bag.cpp).
  std::unique_ptr<RecordLedger> ledger_;
};

}  // namespace wallfollow_rl

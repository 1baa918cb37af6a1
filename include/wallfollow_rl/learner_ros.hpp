// ROS adapter of the learner (docs/nodes.md): modes train, run and evaluate around wallfollow_rl::Agent.
// LearnerRos wires the parts together (src/ros/learner): LearnerSetup reads the parameters and sets
// up the agent, LearnerOutput publishes, EpisodeLoop runs train and evaluate episodes (with
// BagComparison on a played bag), RunController drives in run mode.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include <csignal>
#include <memory>
#include <string>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/loop_pass.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/turtlebot3_models.hpp"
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
  // Train / evaluate (with resets). Unset: in train mode the preset's training.episodes
  // (TrainingRecipe), in evaluate mode 100.
  int episodes = 100;
  bool episodes_given = false;
  std::string out;            // output directory (train, evaluate)
  std::string q_table;        // run / evaluate: the table; train: optional starting table
  std::string launch_dir;     // relative out / q_table / world paths start here (user's cwd)
  bool resume = false;        // train: continue from <out>/checkpoint.yaml
  int checkpoint_every = 50;  // episodes; 0: only at the end
  int sim_seed = -1;          // metadata only; -1: same as seed
  std::string world;          // bare name (worlds_dir/<name>.yaml) or path: start names, metadata; train: "" = the preset's training.world
  std::string worlds_dir;
  std::string start_selection = "cycle";
  std::string watched_states;    // YAML file; empty: none
  bool use_reset = true;         // false: evaluate a played bag, no simulator services
  double progress_period = 1.0;  // wall s between progress lines
  double reset_retry = 5.0;      // wall s without a scan after a reset before it is repeated
  double scan_timeout = 1.0;     // run: wall s without a scan before the robot is stopped
  bool lockstep = false;         // the simulator waits for every command
  // The TurtleBot3 driven (burger | waffle_pi): its body for contact_margin, its speed limits for
  // the actions (an action beyond them is an error).
  std::string model = kDefaultTurtleBot3Model;
  std::string marker_frame = "base_footprint";  // frame of the text marker on `step_marker`
  // Lockstep: a scan with a return within contact_margin (m) of the robot's body may follow a
  // contact whose message is still in flight (it travels on its own connection, and roscpp writes
  // both asynchronously); wait up to collision_wait (wall s) for it. A return farther from the
  // body cannot follow a contact: of 1,470 measured contacts, the scan's closest return was at
  // most 0.005 m from the body (the scan noise is 5 mm under 0.5 m); 0.015 m is three times that.
  // Late messages were measured at most 0.3 ms behind their scan; without the wait, runs were not
  // repeatable (docs/design.md, "Lockstep protocol").
  double contact_margin = 0.015;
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
  // Evaluate on a played bag: the bag file(s) being played (space separated; relative to
  // launch_dir) and the s into it the player starts at. Set, the bags are checked when the node
  // starts (an empty, truncated or unreadable bag is an error) and the scans they hold are counted:
  // a playback that ends with fewer (a bag damaged mid-file), or brings none within
  // bag_start_timeout wall s, is an error, not a report.
  std::string bag;
  double bag_start = 0.0;
  double bag_start_timeout = 30.0;
  // A scan with fewer real returns than this (or bad metadata, or a state sector without a beam)
  // is not driven on: the robot is stopped (zero cmd_vel) with a warning, in every mode.
  int min_scan_returns = kDefaultMinScanReturns;
  // Nodelets only (docs/nodes.md, "One thread"): the loop runs on the thread of this loop group, in
  // turn with the other members' loops (a simulator's in the same group answers reset on a thread
  // of its own). Empty: a thread of the nodelet's own.
  std::string loop_group;
  // Checkpoint selection (docs/state_and_reward.md), as train_fast --select-*: every select_every
  // episodes from select_from (-1: half the episodes) the table is kept in out/checkpoints/; when
  // training ends each is driven in-process on select_worlds for select_seconds, the best becomes
  // q_table.yaml and the last q_table_last.yaml. 0: no selection; unset: the preset's
  // training.select_every. Fewer than two checkpoints: none (SelectionSchedule).
  int select_every = 0;
  bool select_every_given = false;
  int select_from = -1;
  std::string select_worlds = kDefaultSelectWorlds;  // train: "" = the preset's training.select_worlds
  double select_seconds = 150.0;
  // A share of the selection starts (0..1): checkpoints at most this many starts short of the most
  // crash-free one compete on time in band (chooseCheckpoint); 0: the most crash-free wins.
  double select_margin = kDefaultSelectionMargin;
  bool select_margin_given = false;  // false: the preset's training.select_margin
  // The simulator's scan noise, scan rate and sim-to-real parameters (never its randomisation: the
  // selection judges every checkpoint under the same conditions), for the selection's in-process
  // simulators. Train: those not set as parameters are the preset's training.conditions.
  bool noise = true;
  double scan_rate = 10.0;
  double latency = 0.0;
  bool accel_limits = false;
  double dropout = 0.0;
  FixedConditions conditions_given;  // the ones of the four set as parameters
};

// Parameter tree (XmlRpc) as YAML, so the core parser reads the learner's private parameters.
YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value);

class LearnerSetup;
class LearnerOutput;
class EpisodeLoop;
class RunController;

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

  // spin() in parts, for a loop driven from outside (a nodelet's loop group): pass() until it returns
  // kDone (it waits up to `wait` for a callback when none is queued), then finish() for the exit
  // code.
  LoopPass pass(const volatile std::sig_atomic_t& stop, ros::WallDuration wait);
  int finish();
  const LearnerSettings& settings() const;  // after a successful init()

private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void timerCallback(const ros::WallTimerEvent& event);
  bool done() const;

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::CallbackQueue* queue_ = nullptr;  // what nh_'s callbacks go to; pass() polls it
  std::unique_ptr<LearnerSetup> setup_;
  std::unique_ptr<LearnerOutput> output_;
  std::unique_ptr<EpisodeLoop> episodes_;  // train, evaluate
  std::unique_ptr<RunController> run_;     // run
  ros::Subscriber scan_sub_;
  ros::WallTimer timer_;
  MasterWatch master_watch_{ "learner" };
};

}  // namespace wallfollow_rl

// The learner node's set-up (parameters, strategy, tables) and its shutdown.
#include "wallfollow_rl/learner_ros.hpp"

#include <boost/bind/bind.hpp>
#include <ros/callback_queue.h>

#include <cstdio>
#include <filesystem>

#include "wallfollow_rl/EpisodeStats.h"
#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/plugin_strategy_loader.hpp"
#include "wallfollow_rl/world.hpp"

#ifndef WALLFOLLOW_RL_VERSION
#define WALLFOLLOW_RL_VERSION "unknown"
#endif

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

LearnerRos::LearnerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

LearnerRos::~LearnerRos() = default;

bool parseLearnerMode(const std::string& name, LearnerMode* mode)
{
  if (name == "train")
  {
    *mode = LearnerMode::kTrain;
  }
  else if (name == "run")
  {
    *mode = LearnerMode::kRun;
  }
  else if (name == "evaluate")
  {
    *mode = LearnerMode::kEvaluate;
  }
  else
  {
    return false;
  }
  return true;
}

bool LearnerRos::readSettings()
{
  LearnerSettings& s = settings_;
  private_params_.get("mode", s.mode);
  private_params_.get("preset", s.preset);
  private_params_.get("algorithm", s.algorithm);
  private_params_.get("episodes", s.episodes);
  private_params_.get("out", s.out);
  private_params_.get("q_table", s.q_table);
  private_params_.get("resume", s.resume);
  private_params_.get("checkpoint_every", s.checkpoint_every);
  private_params_.get("sim_seed", s.sim_seed);
  private_params_.get("world", s.world);
  private_params_.get("worlds_dir", s.worlds_dir);
  private_params_.get("launch_dir", s.launch_dir);
  private_params_.get("scan_timeout", s.scan_timeout);
  private_params_.get("lockstep", s.lockstep);
  private_params_.get("contact_range", s.contact_range);
  private_params_.get("collision_wait", s.collision_wait);
  private_params_.get("start_selection", s.start_selection);
  private_params_.get("watched_states", s.watched_states);
  private_params_.get("use_reset", s.use_reset);
  private_params_.get("progress_period", s.progress_period);
  private_params_.get("reset_retry", s.reset_retry);
  private_params_.get("compare_recorded", s.compare_recorded);
  private_params_.get("bag_end_timeout", s.bag_end_timeout);
  private_params_.get("wait_for_recorder", s.wait_for_recorder);
  private_params_.get("max_step_rate", s.max_step_rate);
  private_params_.get("wait_for_episode_subscriber", s.wait_for_episode_subscriber);
  private_params_.get("min_scan_returns", s.min_scan_returns);
  s.out = resolvePath(s.out);
  s.q_table = resolvePath(s.q_table);
  s.watched_states = resolvePath(s.watched_states);
  const std::string ns = pnh_.getNamespace();
  if (!parseLearnerMode(s.mode, &s.mode_id))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/mode must be train, run or evaluate, got '" << s.mode << "'");
    return false;
  }
  if (s.episodes < 1 || s.checkpoint_every < 0)
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/episodes must be >= 1 and " << ns << "/checkpoint_every >= 0");
    return false;
  }
  if (s.min_scan_returns < 1)
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/min_scan_returns must be >= 1, got " << s.min_scan_returns);
    return false;
  }
  if (s.mode_id == LearnerMode::kTrain && s.out.empty())
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/out (the output directory) is required in train mode");
    return false;
  }
  if (s.mode_id != LearnerMode::kTrain && s.q_table.empty())
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/q_table is required in " << s.mode << " mode");
    return false;
  }
  StartSelector::Mode start_mode;
  if (!StartSelector::parseMode(s.start_selection, &start_mode))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/start_selection must be cycle or random, got '" << s.start_selection << "'");
    return false;
  }
  return true;
}

bool LearnerRos::init()
{
  if (!readSettings())
  {
    return false;
  }
  const std::string& preset = settings_.preset;
  YAML::Node root;
  try
  {
    // The preset file is read here with yaml-cpp, not loaded by `rosparam load` (which evaluates
    // `!radians` tags as Python); the private parameters override it.
    root = preset.empty() ? YAML::Node(YAML::NodeType::Map) : loadYamlFile(resolvePath(preset));
    XmlRpc::XmlRpcValue tree;
    if (ros::param::get(pnh_.getNamespace(), tree))
    {
      overlayYaml(root, xmlRpcToYaml(tree));
    }
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  const bool ok = settings_.mode_id == LearnerMode::kTrain ? setUpTraining(root, experimentRequest())
                                                           : setUpGreedy(root, experimentRequest());
  if (!ok)
  {
    return false;
  }

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (settings_.mode_id != LearnerMode::kRun)
  {
    ros::SubscribeOptions options = ros::SubscribeOptions::create<Collision>(
        "collision", 100, boost::bind(&LearnerRos::collisionCallback, this, boost::placeholders::_1), ros::VoidPtr(),
        &collision_queue_);
    options.transport_hints = hints;
    collision_sub_ = nh_.subscribe(options);
  }
  // A played bag does not wait for a busy evaluator: room for a few seconds of scans.
  scan_sub_ = nh_.subscribe("scan", settings_.compare_recorded ? 1000 : 10, &LearnerRos::scanCallback, this, hints);
  // Recording: unbounded queues (0), a recorder that falls behind delays, never loses (docs/rosbag.md).
  const std::uint32_t queue = settings_.wait_for_recorder ? 0 : 10;
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", queue);
  transition_pub_ = nh_.advertise<wallfollow_rl::Transition>("transition", settings_.wait_for_recorder ? 0 : 100);
  setUpBag();
  if (settings_.mode_id == LearnerMode::kRun)
  {
    ROS_INFO_STREAM_NAMED(kLog, "run: driving greedily from " << settings_.q_table);
    phase_ = Phase::kRunning;
    scan_wall_ = ros::WallTime::now();
    timer_ = nh_.createWallTimer(ros::WallDuration(0.25), &LearnerRos::timerCallback, this);
    return true;
  }
  episode_pub_ = nh_.advertise<wallfollow_rl::EpisodeStats>("episode", settings_.wait_for_recorder ? 0 : 100);
  if (settings_.use_reset)
  {
    // Persistent: one connection for every episode's reset instead of a master look-up and a
    // connection each (requestReset makes a new one if the simulator went away).
    reset_client_ = nh_.serviceClient<wallfollow_rl::Reset>("reset", true);
    phase_ = Phase::kConnecting;
  }
  else
  {
    phase_ = Phase::kAwaitingScan;
  }
  started_wall_ = ros::WallTime::now();
  last_progress_wall_ = started_wall_;
  timer_ = nh_.createWallTimer(ros::WallDuration(0.1), &LearnerRos::timerCallback, this);
  return true;
}

ExperimentRequest LearnerRos::experimentRequest() const
{
  const std::string& preset = settings_.preset;
  ExperimentRequest request;
  request.algorithm = settings_.algorithm;
  request.source =
      "parameters under " + pnh_.getNamespace() + (preset.empty() ? std::string() : " (preset " + preset + ")");
  // The node's own parameters (every one readSettings reads) besides the learning settings.
  request.also_allowed = private_params_.known();
  return request;
}

bool LearnerRos::setUpTraining(const YAML::Node& root, ExperimentRequest request)
{
  const std::string checkpoint = outPath("checkpoint.yaml");
  request.table = settings_.resume ? checkpoint : settings_.q_table;
  request.table_use = settings_.resume ? TableUse::kResume : TableUse::kStart;
  AgentConfig config;
  try
  {
    const std::unique_ptr<StrategyLoader> loader = makeStrategyLoader();
    if (loader->origin() != "pluginlib")
    {
      ROS_WARN_STREAM_NAMED(kLog, "update strategies: " << loader->origin());
    }
    const Experiment experiment = setUpExperiment(root, request, loader.get());
    config = experiment.config;
    seed_ = config.seed;
    strategy_ = experiment.strategy;
    WatchedStates watched =
        settings_.watched_states.empty() ? WatchedStates() : WatchedStates::load(settings_.watched_states);
    agent_ = std::make_unique<Agent>(config, strategy_, watched);
    hyperparameters_ = experiment.hyperparameters;
    std::filesystem::create_directories(settings_.out);
    if (experiment.start)
    {
      agent_->setTable(*experiment.start);
    }
    if (settings_.resume)
    {
      episodes_done_ = experiment.start->metadata.episodes_done;
      ROS_INFO_STREAM_NAMED(kLog, "resuming from " << checkpoint << " after episode " << episodes_done_);
    }
    else if (!settings_.q_table.empty())
    {
      ROS_INFO_STREAM_NAMED(kLog, "training starts from the table " << settings_.q_table);
    }
    next_episode_ = episodes_done_ + 1;
    first_episode_ = next_episode_;
    if (settings_.resume)
    {
      const int dropped = keepEpisodesThrough(outPath("episodes.csv"), episodes_done_);
      if (dropped > 0)
      {
        ROS_INFO_STREAM_NAMED(kLog, outPath("episodes.csv")
                                        << ": dropped " << dropped << " rows of episodes after the checkpoint's "
                                        << episodes_done_ << " (they run again)");
      }
    }
    csv_ = std::make_unique<EpisodeCsvWriter>(outPath("episodes.csv"), settings_.resume);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  if (!setUpStarts())
  {
    return false;
  }
  ROS_INFO_STREAM_NAMED(kLog, "train: " << settings_.algorithm << ", " << settings_.episodes << " episodes, decision "
                                        << decisionModeName(config.decision) << ", discount "
                                        << discountModeName(config.discount) << ", alpha " << strategy_->alpha()
                                        << ", gamma " << strategy_->gamma() << ", seed " << seed_ << ", out "
                                        << settings_.out);
  return true;
}

bool LearnerRos::setUpGreedy(const YAML::Node& root, ExperimentRequest request)
{
  request.table = settings_.q_table;
  request.learns = false;
  try
  {
    WatchedStates watched;
    if (settings_.mode_id == LearnerMode::kEvaluate && !settings_.watched_states.empty())
    {
      watched = WatchedStates::load(settings_.watched_states);
    }
    // Drive the table with the discretiser it was trained with, whatever the preset says.
    const Experiment experiment = setUpExperiment(root, request, nullptr);
    seed_ = experiment.config.seed;
    if (experiment.settings_from_table)
    {
      ROS_INFO_STREAM_NAMED(
          kLog, "using the state discretisation stored in " << settings_.q_table << " (it differs from the preset's)");
    }
    agent_ = std::make_unique<Agent>(experiment.config, nullptr, watched);
    agent_->setTable(*experiment.start);
    if (settings_.mode_id == LearnerMode::kEvaluate)
    {
      if (!settings_.out.empty())
      {
        std::filesystem::create_directories(settings_.out);
        csv_ = std::make_unique<EpisodeCsvWriter>(outPath("episodes.csv"), false);
      }
    }
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  return true;
}

int LearnerRos::spin(const volatile std::sig_atomic_t& stop)
{
  // The global queue in a node; the nodelet's own queue in a nodelet manager (LoopNodelet).
  ros::CallbackQueue* queue = dynamic_cast<ros::CallbackQueue*>(nh_.getCallbackQueue());
  if (!queue)
  {
    queue = ros::getGlobalCallbackQueue();
  }
  while (ros::ok() && !stop && phase_ != Phase::kDone)
  {
    queue->callAvailable(ros::WallDuration(0.05));
  }
  if (phase_ != Phase::kDone)
  {
    stopOnSignal();
  }
  // Recording: leave only once the bag holds everything this node published.
  constexpr double kRecordFinishTimeout = 8.0;  // wall s, below roslaunch's 15 s before SIGTERM
  if (ledger_ &&
      !ledger_->finish(static_cast<std::uint64_t>(settings_.mode_id == LearnerMode::kRun ? run_step_ : total_steps_),
                       kRecordFinishTimeout))
  {
    exit_code_ = 1;
  }
  return exit_code_;
}

void LearnerRos::stopOnSignal()
{
  if (settings_.mode_id == LearnerMode::kRun)
  {
    // A real robot must not keep the last command after the node is gone.
    cmd_pub_.publish(geometry_msgs::Twist());
    return;
  }
  if (!learningMode())
  {
    writeBagReport();
    return;
  }
  if (phase_ == Phase::kRunning)
  {
    agent_->abortEpisode(EndReason::kShutdown);
    if (csv_)
    {
      csv_->write(agent_->summary());
    }
  }
  phase_ = Phase::kDone;
  try
  {
    save(outPath("q_table.yaml"), episodes_done_);
    save(outPath("checkpoint.yaml"), episodes_done_);
    std::fprintf(stderr, "\n[learner] interrupted after %d finished episodes; table saved to %s\n", episodes_done_,
                 outPath("q_table.yaml").c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "\n[learner] %s\n", e.what());
    exit_code_ = 1;
  }
}

QTableMetadata LearnerRos::metadata(int episodes_done) const
{
  QTableMetadata md;
  md.algorithm = settings_.algorithm;
  md.package_version = WALLFOLLOW_RL_VERSION;
  md.world = settings_.world;
  md.episodes_done = episodes_done;
  md.episodes_total = settings_.episodes;
  md.seed = seed_;
  md.sim_seed = settings_.sim_seed < 0 ? seed_ : static_cast<std::uint64_t>(settings_.sim_seed);
  md.hyperparameters = hyperparameters_;
  return md;
}

void LearnerRos::save(const std::string& path, int episodes_done) const
{
  saveQTable(path, agent_->tableFile(metadata(episodes_done)));
}

bool LearnerRos::setUpStarts()
{
  if (!settings_.use_reset || settings_.world.empty())
  {
    // Without the world's start names the simulator draws the start (Reset.random).
    return true;
  }
  const std::string path = resolveWorldPath(settings_.world, settings_.worlds_dir, settings_.launch_dir);
  try
  {
    StartSelector::Mode mode = StartSelector::Mode::kCycle;
    StartSelector::parseMode(settings_.start_selection, &mode);
    std::vector<std::string> names;
    for (const Start& start : loadWorld(path).starts)
    {
      names.push_back(start.name);
    }
    starts_ = std::make_unique<StartSelector>(names, mode, seed_);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  return true;
}

std::string LearnerRos::resolvePath(const std::string& path) const
{
  if (path.empty() || path[0] == '/' || settings_.launch_dir.empty())
  {
    return path;
  }
  return (std::filesystem::path(settings_.launch_dir) / path).string();
}

std::string LearnerRos::outPath(const std::string& name) const
{
  return (std::filesystem::path(settings_.out) / name).string();
}

}  // namespace wallfollow_rl

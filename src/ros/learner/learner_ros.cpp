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

LearnerRos::LearnerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh)
{
}

LearnerRos::~LearnerRos() = default;

bool LearnerRos::readSettings()
{
  LearnerSettings& s = settings_;
  pnh_.param("mode", s.mode, s.mode);
  pnh_.param("algorithm", s.algorithm, s.algorithm);
  pnh_.param("episodes", s.episodes, s.episodes);
  pnh_.param("out", s.out, s.out);
  pnh_.param("q_table", s.q_table, s.q_table);
  pnh_.param("resume", s.resume, s.resume);
  pnh_.param("checkpoint_every", s.checkpoint_every, s.checkpoint_every);
  pnh_.param("sim_seed", s.sim_seed, s.sim_seed);
  pnh_.param("world", s.world, s.world);
  pnh_.param("worlds_dir", s.worlds_dir, s.worlds_dir);
  pnh_.param("launch_dir", s.launch_dir, s.launch_dir);
  pnh_.param("scan_timeout", s.scan_timeout, s.scan_timeout);
  pnh_.param("lockstep", s.lockstep, s.lockstep);
  pnh_.param("contact_range", s.contact_range, s.contact_range);
  pnh_.param("collision_wait", s.collision_wait, s.collision_wait);
  pnh_.param("start_selection", s.start_selection, s.start_selection);
  pnh_.param("watched_states", s.watched_states, s.watched_states);
  pnh_.param("use_reset", s.use_reset, s.use_reset);
  pnh_.param("progress_period", s.progress_period, s.progress_period);
  pnh_.param("reset_retry", s.reset_retry, s.reset_retry);
  pnh_.param("compare_recorded", s.compare_recorded, s.compare_recorded);
  pnh_.param("bag_end_timeout", s.bag_end_timeout, s.bag_end_timeout);
  pnh_.param("wait_for_recorder", s.wait_for_recorder, s.wait_for_recorder);
  pnh_.param("max_step_rate", s.max_step_rate, s.max_step_rate);
  pnh_.param("wait_for_episode_subscriber", s.wait_for_episode_subscriber, s.wait_for_episode_subscriber);
  pnh_.param("min_scan_returns", s.min_scan_returns, s.min_scan_returns);
  s.out = resolvePath(s.out);
  s.q_table = resolvePath(s.q_table);
  s.watched_states = resolvePath(s.watched_states);
  const std::string ns = pnh_.getNamespace();
  if (s.mode != "train" && s.mode != "run" && s.mode != "evaluate")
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
  if (s.mode == "train" && s.out.empty())
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/out (the output directory) is required in train mode");
    return false;
  }
  if (s.mode != "train" && s.q_table.empty())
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
  std::string preset;
  pnh_.param("preset", preset, preset);
  const std::string source =
      "parameters under " + pnh_.getNamespace() + (preset.empty() ? std::string() : " (preset " + preset + ")");
  AgentConfig config;
  try
  {
    XmlRpc::XmlRpcValue tree;
    YAML::Node root;
    if (ros::param::get(pnh_.getNamespace(), tree))
    {
      root = xmlRpcToYaml(tree);
    }
    const std::set<std::string> node_keys = { "mode",           "algorithm",   "episodes",   "out",
                                              "q_table",        "resume",      "checkpoint_every", "sim_seed",
                                              "world",          "worlds_dir",  "launch_dir",       "start_selection",
                                              "watched_states", "use_reset",   "progress_period",  "reset_retry",
                                              "scan_timeout",   "lockstep",    "contact_range",    "collision_wait",
                                              "preset",         "compare_recorded", "bag_end_timeout", "wait_for_recorder", "max_step_rate",
                                              "wait_for_episode_subscriber", "min_scan_returns" };
    config = agentConfigFromYaml(root, source, node_keys);
    config.strategy.extra = strategyExtraFromYaml(root, settings_.algorithm, source);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  seed_ = config.seed;

  const bool ok = settings_.mode == "train" ? setUpTraining(config) : setUpGreedy(config);
  if (!ok)
  {
    return false;
  }

  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (settings_.mode != "run")
  {
    ros::SubscribeOptions options = ros::SubscribeOptions::create<Collision>(
        "collision", 100, boost::bind(&LearnerRos::collisionCallback, this, boost::placeholders::_1), ros::VoidPtr(), &collision_queue_);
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
  if (settings_.mode == "run")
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

bool LearnerRos::setUpTraining(AgentConfig config)
{
  try
  {
    loader_ = std::make_unique<pluginlib::ClassLoader<UpdateStrategy>>("wallfollow_rl", "wallfollow_rl::UpdateStrategy");
    strategy_ = loader_->createSharedInstance(settings_.algorithm);
  }
  catch (const pluginlib::PluginlibException& e)
  {
    std::string known;
    for (const std::string& c : loader_ ? loader_->getDeclaredClasses() : std::vector<std::string>())
    {
      known += " " + c;
    }
    ROS_ERROR_STREAM_NAMED(kLog, "cannot load update strategy '" << settings_.algorithm << "' (known:" << known
                                                                 << "): " << e.what());
    return false;
  }
  try
  {
    strategy_->initialize(settings_.algorithm, config.strategy);
    WatchedStates watched =
        settings_.watched_states.empty() ? WatchedStates() : WatchedStates::load(settings_.watched_states);
    agent_ = std::make_unique<Agent>(config, strategy_, watched);
    hyperparameters_ = describeAgentConfig(config);
    for (const auto& kv : strategy_->describe())
    {
      hyperparameters_[kv.first] = kv.second;
    }
    std::filesystem::create_directories(settings_.out);
    const std::string checkpoint = outPath("checkpoint.yaml");
    if (settings_.resume)
    {
      const QTableFile file = loadQTable(checkpoint);
      if (file.metadata.algorithm != settings_.algorithm)
      {
        throw std::runtime_error("Q-table file '" + checkpoint + "': metadata.algorithm is '" +
                                 file.metadata.algorithm + "', this run trains '" + settings_.algorithm + "'");
      }
      // The checkpoint's settings rule: continuing it with others would change what its values mean.
      checkTableFits(file.metadata.hyperparameters, config, strategy_->describe(), TableUse::kResume, checkpoint);
      agent_->setTable(file);
      episodes_done_ = file.metadata.episodes_done;
      ROS_INFO_STREAM_NAMED(kLog, "resuming from " << checkpoint << " after episode " << episodes_done_);
    }
    else if (!settings_.q_table.empty())
    {
      const QTableFile file = loadQTable(settings_.q_table);
      checkTableFits(file.metadata.hyperparameters, config, strategy_->describe(), TableUse::kStart, settings_.q_table);
      agent_->setTable(file);
      ROS_INFO_STREAM_NAMED(kLog, "training starts from the table " << settings_.q_table);
    }
    next_episode_ = episodes_done_ + 1;
    first_episode_ = next_episode_;
    if (settings_.resume)
    {
      const int dropped = keepEpisodesThrough(outPath("episodes.csv"), episodes_done_);
      if (dropped > 0)
      {
        ROS_INFO_STREAM_NAMED(kLog, outPath("episodes.csv") << ": dropped " << dropped
                                                            << " rows of episodes after the checkpoint's "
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

bool LearnerRos::setUpGreedy(const AgentConfig& config)
{
  try
  {
    WatchedStates watched;
    if (settings_.mode == "evaluate" && !settings_.watched_states.empty())
    {
      watched = WatchedStates::load(settings_.watched_states);
    }
    const QTableFile table = loadQTable(settings_.q_table);
    // Drive the table with the discretiser it was trained with, whatever the preset says.
    AgentConfig greedy = config;
    greedy.state = stateConfigFromMetadata(table.metadata.hyperparameters, config.state, settings_.q_table);
    greedy.action = actionConfigFromMetadata(table.metadata.hyperparameters, config.action, settings_.q_table);
    if (describeAgentConfig(greedy) != describeAgentConfig(config))
    {
      ROS_INFO_STREAM_NAMED(kLog, "using the state discretisation stored in " << settings_.q_table
                                                                             << " (it differs from the preset's)");
    }
    agent_ = std::make_unique<Agent>(greedy, nullptr, watched);
    agent_->setTable(table);
    if (settings_.mode == "evaluate")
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
  ros::CallbackQueue* queue = ros::getGlobalCallbackQueue();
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
  if (ledger_ && !ledger_->finish(static_cast<std::uint64_t>(settings_.mode == "run" ? run_step_ : total_steps_),
                                  kRecordFinishTimeout))
  {
    exit_code_ = 1;
  }
  return exit_code_;
}

void LearnerRos::stopOnSignal()
{
  if (settings_.mode == "run")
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

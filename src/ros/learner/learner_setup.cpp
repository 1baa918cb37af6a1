// The learner node's set-up: parameters, preset, strategy, tables, episode log and starts.
#include "learner_setup.hpp"

#include <filesystem>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/parallel_for.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/plugin_strategy_loader.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/world_list.hpp"

#ifndef WALLFOLLOW_RL_VERSION
#define WALLFOLLOW_RL_VERSION "unknown"
#endif

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

LearnerSetup::LearnerSetup(ros::NodeHandle pnh) : pnh_(pnh) {}

LearnerSetup::~LearnerSetup() = default;

bool LearnerSetup::init()
{
  if (!readLearnerSettings(private_params_, pnh_.getNamespace(), &settings_))
  {
    return false;
  }
  const std::string& preset = settings_.preset;
  YAML::Node root;
  try
  {
    // The preset file is read here with yaml-cpp, not loaded by `rosparam load` (which evaluates
    // `!radians` tags as Python); the private parameters override it.
    root = preset.empty() ? YAML::Node(YAML::NodeType::Map)
                          : loadYamlFile(resolveLaunchPath(settings_.launch_dir, preset));
    XmlRpc::XmlRpcValue tree;
    if (ros::param::get(pnh_.getNamespace(), tree))
    {
      overlayYaml(root, xmlRpcToYaml(tree));
    }
    if (settings_.mode_id == LearnerMode::kTrain)
    {
      applyRecipe(trainingRecipeFromYaml(root, experimentRequest().source));
    }
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  if (settings_.select_from > settings_.episodes)
  {
    ROS_ERROR_STREAM_NAMED(kLog, pnh_.resolveName("select_from") << " must be between -1 and the episodes ("
                                                                 << settings_.episodes << "), got "
                                                                 << settings_.select_from);
    return false;
  }
  return settings_.mode_id == LearnerMode::kTrain ? setUpTraining(root, experimentRequest())
                                                  : setUpGreedy(root, experimentRequest());
}

void LearnerSetup::applyRecipe(const TrainingRecipe& recipe)
{
  TrainingAsk ask;
  if (settings_.episodes_given)
  {
    ask.episodes = settings_.episodes;
  }
  if (settings_.select_every_given)
  {
    ask.select_every = settings_.select_every;
  }
  if (settings_.select_margin_given)
  {
    ask.select_margin = settings_.select_margin;
  }
  // Empty: the preset's training world and selection worlds (train.launch leaves them empty). A
  // learner without a preset file keeps no world (it takes the starts the simulator gives).
  ask.world = settings_.world;
  ask.world_defaults_to_paper = !settings_.preset.empty();
  ask.select_worlds = settings_.select_worlds;
  ask.select_from = settings_.select_from;
  ask.out = settings_.out;
  ask.no_randomise = true;  // the simulator draws the conditions (its ~randomise_*, the preset's)
  ask.conditions = settings_.conditions_given;
  std::vector<std::string> notes;
  plan_ = resolveTrainingPlan(recipe, ask, &notes);
  plan_.select_seconds = settings_.select_seconds;
  for (const std::string& note : notes)
  {
    ROS_INFO_STREAM_NAMED(kLog, note);
  }
  // The rest of the node reads the settings.
  settings_.world = plan_.world;
  settings_.select_worlds = plan_.select_worlds;
  settings_.episodes = plan_.episodes;
  settings_.select_every = plan_.select_every;
  settings_.select_margin = plan_.select_margin;
  const EpisodeConditions held = plan_.conditions.over();
  settings_.scan_rate = held.scan_rate;
  settings_.latency = held.latency;
  settings_.accel_limits = held.accel_limits;
  settings_.dropout = held.dropout;
}

ExperimentRequest LearnerSetup::experimentRequest() const
{
  const std::string& preset = settings_.preset;
  ExperimentRequest request;
  request.algorithm = settings_.algorithm;
  request.source =
      "parameters under " + pnh_.getNamespace() + (preset.empty() ? std::string() : " (preset " + preset + ")");
  // The node's own parameters (every one readLearnerSettings reads) besides the learning settings.
  request.also_allowed = private_params_.known();
  return request;
}

bool LearnerSetup::setUpTraining(const YAML::Node& root, ExperimentRequest request)
{
  const std::string checkpoint = outPath("checkpoint.yaml");
  try
  {
    // Before anything in the folder is read or written: a second training into it is refused.
    lock_ = OutputLock::acquire(settings_.out, "learner " + pnh_.getNamespace());
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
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
    stored_ = experiment.metadata(WALLFOLLOW_RL_VERSION).config;
    std::filesystem::create_directories(settings_.out);
    if (experiment.start)
    {
      agent_->setTable(*experiment.start);
    }
    if (settings_.resume)
    {
      episodes_done_ = experiment.start->metadata.episodes_done;
      checkResume(experiment.start->metadata, checkpoint);
      ROS_INFO_STREAM_NAMED(kLog, "resuming from " << checkpoint << " after episode " << episodes_done_);
    }
    else if (!settings_.q_table.empty())
    {
      ROS_INFO_STREAM_NAMED(kLog, "training starts from the table " << settings_.q_table);
    }
    TrainingOutput output;
    output.out = settings_.out;
    output.worlds_dir = settings_.worlds_dir;
    output.select_worlds_name = pnh_.resolveName("select_worlds");
    output.checkpoint_every = settings_.checkpoint_every;
    output.resumable = true;
    output.resume = settings_.resume;
    // The selection's starts on every core: the simulator waits for the learner meanwhile.
    output.select_threads = defaultThreads();
    // The selection judges every checkpoint under the simulator's fixed conditions, never its
    // randomisation.
    InProcessConfig judge = inProcessConfig(simSeed(), settings_.noise, settings_.scan_rate);
    setRealism(judge, settings_.latency, settings_.accel_limits, settings_.dropout);
    training_ = std::make_unique<TrainingRun>(plan_, output, *agent_, metadata(episodes_done_), judge, episodes_done_,
                                              [](const std::string& line) { ROS_INFO_STREAM_NAMED(kLog, line); });
    if (settings_.resume && training_->trained())
    {
      // Nothing trains: episodes.csv and every table stay as they are (EpisodeLoop::completeFinished).
      return true;
    }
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

bool LearnerSetup::setUpGreedy(const YAML::Node& root, ExperimentRequest request)
{
  request.table = settings_.q_table;
  request.learns = false;
  // No strategy is made, but the preset's strategy sections are known keys.
  const std::set<std::string> sections = strategySectionNames(makeStrategyLoader()->names());
  request.also_allowed.insert(sections.begin(), sections.end());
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

bool LearnerSetup::setUpStarts()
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

void LearnerSetup::checkResume(const QTableMetadata& stored, const std::string& checkpoint) const
{
  if (stored.seed != seed_)
  {
    throw std::runtime_error(checkpoint + ": the run was trained with seed " + std::to_string(stored.seed) +
                             ", this run asks for " + std::to_string(seed_) + " (resume with the same seed)");
  }
  if (stored.episodes_done > settings_.episodes)
  {
    throw std::runtime_error(checkpoint + " is after episode " + std::to_string(stored.episodes_done) +
                             ", this run trains " + std::to_string(settings_.episodes) + " episodes");
  }
}

QTableMetadata LearnerSetup::metadata(int episodes_done) const
{
  QTableMetadata md;
  md.algorithm = settings_.algorithm;
  md.package_version = WALLFOLLOW_RL_VERSION;
  md.world = settings_.world;
  md.episodes_done = episodes_done;
  md.episodes_total = settings_.episodes;
  md.seed = seed_;
  md.sim_seed = settings_.sim_seed < 0 ? seed_ : static_cast<std::uint64_t>(settings_.sim_seed);
  md.config = stored_;
  md.config.recipe.episodes = settings_.episodes;
  md.config.recipe.select_every = settings_.select_every;
  md.config.recipe.select_margin = settings_.select_margin;
  md.config.recipe.world = settings_.world;
  md.config.recipe.select_worlds = settings_.select_worlds;
  md.config.recipe.conditions = plan_.conditions;
  md.config.recipe.select_robust_to = plan_.select_robust_to;
  // A held condition is not drawn (resolveConditions: the simulator holds it).
  md.config.recipe.randomise = plan_.conditions.undrawn(md.config.recipe.randomise);
  md.config.scan_rate = settings_.scan_rate;
  md.config.model = settings_.model;
  return md;
}

std::string LearnerSetup::outPath(const std::string& name) const
{
  return (std::filesystem::path(settings_.out) / name).string();
}

}  // namespace wallfollow_rl

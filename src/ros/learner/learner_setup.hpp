// The learner's set-up: its parameters, the preset, the strategy, the agent and its tables, the
// episode log and the start names. Everything the other parts of the node read once.
#pragma once

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/episode_log.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/output_lock.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/start_selector.hpp"
#include "wallfollow_rl/training_run.hpp"
#include "wallfollow_rl/update_strategy.hpp"

namespace wallfollow_rl
{

// Reads and checks the node's own parameters into `s` (paths resolved against ~launch_dir). False
// after one logged error naming the parameter.
bool readLearnerSettings(PrivateParams& params, const std::string& ns, LearnerSettings* s);

// `path` relative to `launch_dir` (the user's cwd) unless it is absolute or empty.
std::string resolveLaunchPath(const std::string& launch_dir, const std::string& path);

class LearnerSetup
{
public:
  explicit LearnerSetup(ros::NodeHandle pnh);
  ~LearnerSetup();

  // Reads the parameters and the preset and sets up the agent (with its starting table), the episode
  // log and the starts. False (with one clear error logged) on bad configuration.
  bool init();

  const LearnerSettings& settings() const
  {
    return settings_;
  }
  Agent& agent()
  {
    return *agent_;
  }
  const Agent& agent() const
  {
    return *agent_;
  }
  // Evaluate mode's episode log; null without ~out (and in the other modes).
  EpisodeCsvWriter* csv()
  {
    return csv_.get();
  }
  // Train mode: the run the episodes are handed to (its log, checkpoints, selection, tables).
  TrainingRun& training()
  {
    return *training_;
  }
  // Null when the simulator draws the starts (no world, or a played bag).
  StartSelector* starts()
  {
    return starts_.get();
  }
  // The episodes a resumed training begins after (0 otherwise).
  int episodesDone() const
  {
    return episodes_done_;
  }
  std::string outPath(const std::string& name) const;
  // The simulator seed of the run (~sim_seed, or the seed).
  std::uint64_t simSeed() const
  {
    return settings_.sim_seed < 0 ? seed_ : static_cast<std::uint64_t>(settings_.sim_seed);
  }

private:
  // The parameters and the strategy, starting table and hyperparameters (setUpExperiment).
  ExperimentRequest experimentRequest() const;
  // Train mode: the preset's training recipe where the parameters leave it (resolveTrainingPlan),
  // kept in plan_ and written back into the settings.
  void applyRecipe(const TrainingRecipe& recipe);
  bool setUpTraining(const YAML::Node& root, ExperimentRequest request);
  bool setUpGreedy(const YAML::Node& root, ExperimentRequest request);
  bool setUpStarts();
  QTableMetadata metadata(int episodes_done) const;
  // Throws when the checkpoint `stored` cannot be continued by this run (another seed, more
  // episodes done than this run trains).
  void checkResume(const QTableMetadata& stored, const std::string& checkpoint) const;

  ros::NodeHandle pnh_;
  PrivateParams private_params_{ pnh_ };
  LearnerSettings settings_;
  std::uint64_t seed_ = 0;
  TableConfig stored_;  // what its tables store; metadata() adds the recipe, scan rate and model it runs with
  std::shared_ptr<UpdateStrategy> strategy_;
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<StartSelector> starts_;
  std::unique_ptr<EpisodeCsvWriter> csv_;
  int episodes_done_ = 0;
  TrainingPlan plan_;  // train: the recipe resolved (applyRecipe)
  std::unique_ptr<TrainingRun> training_;
  std::unique_ptr<OutputLock> lock_;  // train: held until the node ends
};

}  // namespace wallfollow_rl

// The set-up every learning run shares (the learner node, train_fast, learn_from_bag): parameters
// -> AgentConfig -> update strategy -> starting table (checked against the run) -> the
// configuration its tables store. ROS-free: the strategy comes from the StrategyLoader given.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/strategy_loader.hpp"

namespace wallfollow_rl
{

struct ExperimentRequest
{
  std::string algorithm;                  // the strategy's name; its parameters are root[algorithm]
  std::string source;                     // names the parameters in errors (a preset path, a namespace)
  std::set<std::string> also_allowed;     // top-level keys besides AgentConfig's (agentConfigFromYaml)
  std::optional<std::uint64_t> seed;      // replaces the parameters' seed
  std::string state_from;                 // take the discretiser from this table's metadata
  std::string table;                      // the starting table (a path); empty: a fresh one
  TableUse table_use = TableUse::kStart;  // kResume: `table` is a checkpoint this run continues
  // False: the run only drives `table` greedily, with the discretiser and actions it was trained
  // with (its stored configuration); nothing is checked. True: the table's stored settings rule
  // (checkTableFits), and a conflict is an error.
  bool learns = true;
  double initial_q = 0.0;  // every value of a fresh table
};

struct Experiment
{
  std::string algorithm;
  AgentConfig config;
  std::shared_ptr<UpdateStrategy> strategy;  // initialised; null without a loader
  std::optional<QTableFile> start;           // the table to begin with; none: zeros
  // The table's discretiser or actions were taken over the parameters' (learns false only).
  bool settings_from_table = false;
  // The parameters' training recipe (their `training` map); a driver's own flags may change it.
  TrainingRecipe recipe;
  // `config` with the strategy's parameters (withStrategyParameters): what its tables store.
  AgentConfig stored;

  // A table's metadata: algorithm, package version, seed and configuration (`stored`, `recipe`,
  // the default scan rate and robot); the caller adds the world, the episodes and the simulator
  // seed, and sets the recipe, scan rate and model it ran with.
  QTableMetadata metadata(const std::string& package_version) const;
};

// The preset file `path` with command-line overrides "a.b=value" applied (applyYamlOverride).
YAML::Node presetTree(const std::string& path, const std::vector<std::string>& overrides);

// Sets up a run from a parameter tree (a preset, or the learner's private parameters). Without a
// loader there is no strategy (a greedy run). Throws std::runtime_error or std::invalid_argument
// naming the parameter, table or strategy at fault.
Experiment setUpExperiment(const YAML::Node& root, const ExperimentRequest& request, StrategyLoader* loader);

}  // namespace wallfollow_rl

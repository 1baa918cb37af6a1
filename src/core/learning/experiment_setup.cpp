#include "wallfollow_rl/experiment_setup.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
// A stored setting that is NaN or infinite (alone or in a list) means a table nothing can trust.
void checkStoredFinite(const std::map<std::string, std::string>& stored, const std::string& source)
{
  for (const auto& kv : stored)
  {
    std::string text = kv.second;
    for (char& c : text)
    {
      c = (c == '[' || c == ']' || c == ',') ? ' ' : c;
    }
    std::istringstream words(text);
    for (std::string word; words >> word;)
    {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end != word.c_str() && *end == '\0' && !std::isfinite(v))
      {
        throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters." + kv.first +
                          " is not a finite number: '" + kv.second + "'");
      }
    }
  }
}

// The starting table of `request`, checked against the run (learns) or adopted (greedy).
void setUpStartTable(const ExperimentRequest& request, Experiment& ex)
{
  if (request.table.empty())
  {
    if (request.initial_q != 0.0)
    {
      QTableFile initial;
      initial.table = QTable(StateSpace(ex.config.state).numStates());
      initial.table.fill(request.initial_q);
      ex.start = initial;
    }
    return;
  }
  QTableFile file = loadQTable(request.table);
  const std::map<std::string, std::string>& stored = file.metadata.hyperparameters;
  checkStoredFinite(stored, request.table);
  if (request.table_use == TableUse::kResume && file.metadata.algorithm != request.algorithm)
  {
    throw std::runtime_error("Q-table file '" + request.table + "': metadata.algorithm is '" + file.metadata.algorithm +
                             "', this run trains '" + request.algorithm + "'");
  }
  if (request.learns)
  {
    // The table's settings rule: learning on with others would change what its values mean.
    checkTableFits(stored, ex.config, ex.strategy ? ex.strategy->describe() : std::map<std::string, std::string>(),
                   request.table_use, request.table);
  }
  else
  {
    // A table is driven with the discretiser it was trained with (see stateConfigFromMetadata).
    AgentConfig driven = ex.config;
    driven.state = stateConfigFromMetadata(stored, ex.config.state, request.table);
    driven.action = actionConfigFromMetadata(stored, ex.config.action, request.table);
    ex.settings_from_table = describeAgentConfig(driven) != describeAgentConfig(ex.config);
    ex.config = driven;
  }
  ex.start = std::move(file);
}
}  // namespace

QTableMetadata Experiment::metadata(const std::string& package_version) const
{
  QTableMetadata md;
  md.algorithm = algorithm;
  md.package_version = package_version;
  md.seed = config.seed;
  md.hyperparameters = hyperparameters;
  return md;
}

YAML::Node presetTree(const std::string& path, const std::vector<std::string>& overrides)
{
  YAML::Node root = loadYamlFile(path);
  for (const std::string& o : overrides)
  {
    applyYamlOverride(root, o);
  }
  return root;
}

Experiment setUpExperiment(const YAML::Node& root, const ExperimentRequest& request, StrategyLoader* loader)
{
  Experiment ex;
  ex.algorithm = request.algorithm;
  // The sections of every strategy the loader knows (a preset may carry several) and of this run's.
  std::set<std::string> allowed = request.also_allowed;
  const std::set<std::string> strategies =
      strategySectionNames(loader ? loader->names() : std::vector<std::string>{ request.algorithm });
  allowed.insert(strategies.begin(), strategies.end());
  allowed.insert(request.algorithm.substr(0, request.algorithm.find('/')));
  ex.config = agentConfigFromYaml(root, request.source, allowed);
  ex.config.strategy.extra = strategyExtraFromYaml(root, request.algorithm, request.source);
  if (request.seed)
  {
    ex.config.seed = *request.seed;
  }
  if (!request.state_from.empty())
  {
    ex.config.state = stateConfigFromMetadata(loadQTable(request.state_from).metadata.hyperparameters, ex.config.state,
                                              request.state_from);
  }
  if (loader)
  {
    ex.strategy = loader->create(request.algorithm);
    ex.strategy->initialize(request.algorithm, ex.config.strategy);
  }
  setUpStartTable(request, ex);
  ex.hyperparameters = describeAgentConfig(ex.config);
  if (ex.strategy)
  {
    for (const auto& kv : ex.strategy->describe())
    {
      ex.hyperparameters[kv.first] = kv.second;
    }
  }
  return ex;
}

}  // namespace wallfollow_rl

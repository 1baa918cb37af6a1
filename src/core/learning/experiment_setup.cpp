#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/q_table_file.hpp"

#include <stdexcept>

#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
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
  const TableConfig& stored = file.metadata.config;
  if (request.table_use == TableUse::kResume && file.metadata.algorithm != request.algorithm)
  {
    throw std::runtime_error("Q-table file '" + request.table + "': metadata.algorithm is '" + file.metadata.algorithm +
                             "', this run trains '" + request.algorithm + "'");
  }
  if (request.learns)
  {
    // The table's settings rule: learning on with others would change what its values mean.
    checkTableFits(stored, ex.stored, request.table_use, request.table);
  }
  else
  {
    // A table is driven with the discretiser and the actions it was trained with: another
    // discretiser would silently map scans to other states.
    AgentConfig driven = ex.config;
    driven.state = stored.agent.state;
    driven.action = stored.agent.action;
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
  md.config.agent = stored;
  md.config.recipe = recipe;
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
    ex.config.state = loadQTable(request.state_from).metadata.config.agent.state;
  }
  if (loader)
  {
    ex.strategy = loader->create(request.algorithm);
    ex.strategy->initialize(request.algorithm, ex.config.strategy);
  }
  ex.recipe = trainingRecipeFromYaml(root, request.source);
  ex.stored = withStrategyParameters(ex.config, ex.algorithm,
                                     ex.strategy ? ex.strategy->describe() : std::map<std::string, std::string>());
  setUpStartTable(request, ex);
  // A greedy run adopts the table's settings; its tables store what it drove.
  ex.stored = withStrategyParameters(ex.config, ex.algorithm,
                                     ex.strategy ? ex.strategy->describe() : std::map<std::string, std::string>());
  return ex;
}

}  // namespace wallfollow_rl

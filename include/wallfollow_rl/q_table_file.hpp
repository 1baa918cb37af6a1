// A Q-table's YAML file (docs/design.md, "Q-table files"): its values, what run wrote it, and
// (format 2) the whole configuration it was trained with. Format-1 files are read through one
// migration, migrateFormatOne.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{

// The format the package writes.
constexpr int kQTableFormatVersion = 2;

// Everything a table was trained with: a format-2 file's `config` map, which reads like a preset
// with every key given, plus the robot and the scan rate.
struct TableConfig
{
  // Settings, sections and the strategy's parameters (agent.strategy.extra: every parameter the
  // strategy used, given or its own default).
  AgentConfig agent;
  TrainingRecipe recipe;      // the `training` section the run followed
  double scan_rate = 10.0;    // Hz of the scans (and decisions) it learned at
  std::string model = "waffle_pi";  // the TurtleBot3 it was trained for (turtlebot3_models.hpp)
};

struct QTableMetadata
{
  std::string algorithm;  // plugin name, or "hand_written"
  std::string package_version;
  std::string world;
  int episodes_done = 0;       // finished episodes (a resume continues at episodes_done + 1)
  int episodes_total = 0;      // length of the epsilon schedule
  std::uint64_t seed = 0;      // learner seed (config.agent.seed)
  std::uint64_t sim_seed = 0;  // simulator seed of the run
  // How the table was chosen among the run's checkpoints ("" for the run's last table).
  std::string selection;
  // Free text: how a table that was not trained was made (the hand-written rule).
  std::string note;
  TableConfig config;
  // The format the file was read from (1: migrated by migrateFormatOne); written as format 2.
  int format_version = kQTableFormatVersion;
};

struct QTableFile
{
  QTable table;  // the values the policy acts on
  QTableMetadata metadata;
  // Further tables a strategy needs to resume (Double Q-learning: "q_a", "q_b").
  std::map<std::string, QTable> extra_tables;
};

// The one migration of a format-1 file: its flattened `metadata.hyperparameters`
// ("state.right_bounds": "[0.35, 0.45]", "reward.collision_reward": "-100", "sarsa_lambda.lambda":
// "0.9") over format 1's defaults for a key it did not store (kFormatOneDefaults in
// table_format_one.cpp, listed in docs/design.md): no heading, front-close bounds, front lane or
// heading fit radius; the paper's 60 states when no state key is stored; the paper's action
// speeds; the reward neither graded nor with a clearance term. The strategy's parameters are the
// `ALGORITHM.key` entries; a format-1 file stored neither recipe, scan rate nor robot, so those
// are the defaults of that time (2000 episodes, no selection; 10 Hz; waffle_pi). Throws
// ConfigError naming `source` and the key for a value that does not read.
TableConfig migrateFormatOne(const std::map<std::string, std::string>& hyperparameters, const std::string& algorithm,
                             const std::string& source);

// The configuration `agent` of a run of `algorithm` as its tables store it: the strategy's
// parameters (its describe(): "alpha", "gamma", "ALGORITHM.key") join agent.strategy.extra.
AgentConfig withStrategyParameters(AgentConfig agent, const std::string& algorithm,
                                   const std::map<std::string, std::string>& strategy_described);

// The state space a table was trained with; throws QTableError naming `source` when invalid.
StateSpace tableStateSpace(const QTableMetadata& metadata, const std::string& source);

// Serialisation to and from text; `source` names the file in error messages.
std::string qTableToYaml(const QTableFile& file);
QTableFile qTableFromYaml(const std::string& text, const std::string& source);

// Atomic (writeFileAtomically).
void saveQTable(const std::string& path, const QTableFile& file);
QTableFile loadQTable(const std::string& path);

// How a stored table is used by a run that learns on it.
enum class TableUse
{
  kStart,   // the starting table of a new training run: its Q-values need its states and actions
  kResume,  // a checkpoint the run continues: it must go on exactly as the run that wrote it
};

// Why a table trained with `stored` cannot be used as `use` by a run configured as `requested`
// (withStrategyParameters: with its strategy's parameters), one entry per setting:
// "state.right_bounds: the table has [0.35, 0.45], this run asks for [0.3, 0.5]". kStart compares
// the state space and the actions; kResume every setting of the agent and the strategy (not the
// recipe, scan rate or robot: a resumed run may train longer or elsewhere; nor the seed, which the
// run checks against metadata.seed). Empty when the table
// fits. Throws std::runtime_error naming `source` when the stored state space is invalid.
std::vector<std::string> tableConflicts(const TableConfig& stored, const AgentConfig& requested, TableUse use,
                                        const std::string& source);

// Throws std::runtime_error naming `source` and every conflict of tableConflicts, with what to do.
void checkTableFits(const TableConfig& stored, const AgentConfig& requested, TableUse use, const std::string& source);

}  // namespace wallfollow_rl

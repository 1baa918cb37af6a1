// The table of action values (a row of five per state: the paper's 60 states by default, or as
// many as the preset's state space has) and its YAML file.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{

class QTable
{
public:
  explicit QTable(int num_states = kNumStates) : rows_(static_cast<std::size_t>(num_states))
  {
    fill(0.0);
  }
  int numStates() const
  {
    return static_cast<int>(rows_.size());
  }

  // Unchecked access: indices come from StateSpace and the action enum.
  double& at(int s, int a)
  {
    return rows_[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)];
  }
  double at(int s, int a) const
  {
    return rows_[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)];
  }
  const ActionValues& row(int s) const
  {
    return rows_[static_cast<std::size_t>(s)];
  }
  ActionValues& row(int s)
  {
    return rows_[static_cast<std::size_t>(s)];
  }
  void fill(double v)
  {
    for (ActionValues& r : rows_)
    {
      r.fill(v);
    }
  }
  bool allFinite() const;
  bool operator==(const QTable& other) const
  {
    return rows_ == other.rows_;
  }

private:
  std::vector<ActionValues> rows_;
};

struct QTableMetadata
{
  std::string algorithm;  // plugin name, or "hand_written"
  std::string package_version;
  std::string world;
  int episodes_done = 0;       // finished episodes (a resume continues at episodes_done + 1)
  int episodes_total = 0;      // length of the epsilon schedule
  std::uint64_t seed = 0;      // learner seed
  std::uint64_t sim_seed = 0;  // simulator seed of the run
  // How the table was chosen among the run's checkpoints ("" for the run's last table).
  std::string selection;
  // Every hyperparameter of the run, flattened ("reward.collision_reward": "-100").
  std::map<std::string, std::string> hyperparameters;
};

struct QTableFile
{
  QTable table;  // the values the policy acts on
  QTableMetadata metadata;
  // Further tables a strategy needs to resume (Double Q-learning: "q_a", "q_b").
  std::map<std::string, QTable> extra_tables;
};

// A Q-table file that cannot be read or written; the message names the file and what is wrong.
using QTableError = ConfigError;

// The state space a table's metadata declares (its hyperparameters' state.* keys over the
// paper's defaults); throws QTableError naming `source` when they are invalid.
StateSpace tableStateSpace(const QTableMetadata& metadata, const std::string& source);

// Serialisation to and from text; `source` names the file in error messages.
std::string qTableToYaml(const QTableFile& file);
QTableFile qTableFromYaml(const std::string& text, const std::string& source);

// Atomic: a temporary file in the same directory, fsync, rename, fsync of the directory, so a
// crash or Ctrl-C leaves either the old or the new file, never half of one.
void saveQTable(const std::string& path, const QTableFile& file);
QTableFile loadQTable(const std::string& path);

// Shortest decimal text that reads back to exactly `v` (tables round-trip bit for bit).
std::string formatDouble(double v);

// Atomic write of any text file (used for the Q-table; exposed for tests and tools).
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace wallfollow_rl

// The table of action values: a row of five per state (the paper's 60 states by default, or as
// many as the preset's state space has). Its file: q_table_file.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/text_file.hpp"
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

// A Q-table file that cannot be read or written; the message names the file and what is wrong.
using QTableError = ConfigError;

}  // namespace wallfollow_rl

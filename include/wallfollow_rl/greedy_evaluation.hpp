// The greedy evaluation of a run (train_fast --eval): a controller -- the trained table, the PD
// baseline or the hand-written table -- driven from every start of every world, each in a fresh
// simulator as a fresh ROS evaluation run, one line per start and a summary.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

struct GreedyEvaluation
{
  std::string controller = "table";  // table | pd | pd_actions | hand
  double seconds = 0.0;              // simulated seconds from each start
  std::string start;                 // only this start of each world; empty: every start
  std::string trajectory;            // every step to this CSV (plot_trajectory.py); empty: none
  std::string package_version;       // of the hand-written table
  int threads = 1;                   // starts driven side by side; the output is the same for any
};

// Drives the evaluation's controller (the greedy `table` with `config`'s state space and actions)
// from the starts of `worlds` under `conditions` and prints a line per start, a summary line and,
// last, the "greedy: N of M starts ..." line the scripts read, to `out`. Throws
// std::invalid_argument when no world has the start asked for, std::runtime_error when the
// trajectory cannot be written.
void evaluateGreedy(const GreedyEvaluation& how, const AgentConfig& config, const QTable& table,
                    const std::vector<std::pair<std::string, World>>& worlds, const InProcessConfig& conditions,
                    std::FILE* out);

}  // namespace wallfollow_rl

// The hand-written baseline policy (docs/design.md, "Baselines") as an ordinary Q-table: the chosen action of each
// state has 1.0, the others 0.0, so greedy driving from it needs nothing special.
#pragma once

#include "wallfollow_rl/q_table_file.hpp"

namespace wallfollow_rl
{

// front close -> hard_left; else right close / tilted close -> slight_left; good -> straight;
// tilted far -> slight_right; far -> hard_right.
int handWrittenAction(int state);

// The table, metadata algorithm "hand_written", episodes_done 0.
QTableFile handWrittenTable(const std::string& package_version);

}  // namespace wallfollow_rl

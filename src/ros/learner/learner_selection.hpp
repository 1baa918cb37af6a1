// The learner's checkpoint selection (~select_every): the same choice as train_fast --select-every
// for the same run, so that train.launch and train_fast give the same chosen table.
#pragma once

#include <string>

#include "learner_setup.hpp"
#include "wallfollow_rl/checkpoint_selection.hpp"

namespace wallfollow_rl
{

class LearnerSelection
{
public:
  explicit LearnerSelection(LearnerSetup& setup);

  bool enabled() const
  {
    return schedule_.every > 0;
  }
  // Whether the table after `episode` is a checkpoint of the selection.
  bool due(int episode) const;
  // Keeps the table after `episode` in out/checkpoints/ (throws when it cannot be written).
  void keep(int episode) const;
  // Drives every kept checkpoint in-process on the selection worlds (in episode order, as they
  // were kept), writes selection.csv and the best as q_table.yaml (the last table, q_table_last.yaml,
  // is written before: EpisodeLoop::saveFinalTables). False, with the reason logged, when a checkpoint or a world cannot be read.
  bool choose() const;

private:
  std::string checkpointPath(int episode) const;

  LearnerSetup& setup_;
  SelectionSchedule schedule_;
};

}  // namespace wallfollow_rl

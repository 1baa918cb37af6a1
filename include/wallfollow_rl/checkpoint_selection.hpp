// Checkpoint selection: while a table trains, its greedy policy is driven from every start of a
// set of selection worlds every so many episodes, and the best of these checkpoints is kept. A
// table's greedy behaviour swings from one checkpoint to the next (a seed that has learned the
// U-turn at episode 1400 may have lost it at 2000); selection on worlds that neither training nor
// the final evaluation uses turns that spread into a choice, as early stopping does on a
// validation set. The checks run in their own simulators: the training is exactly what it is
// without them.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/greedy_runs.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// The order of checkpoints: more starts driven without a collision; then more time in the band;
// then (a tie) the earlier one is kept.
bool betterCheckpoint(const SuiteFigures& a, const SuiteFigures& b);

// One scored candidate: a checkpoint, or a table made of the run's checkpoints.
struct CheckpointScore
{
  int episode = 0;            // a checkpoint's episode; a combination's: the last checkpoint's
  std::string kind = "checkpoint";  // "checkpoint", "mean" or "vote" (combineCheckpoints)
  SuiteFigures figures;
  std::optional<SuiteFigures> robust;  // as judged under the second judge's conditions, if it was
};

// Tables made of a run's checkpoints (`tables` not empty, all of one state space), which the
// selection judges beside them. A table's greedy action swings from one checkpoint to the next in
// the states whose values are close; these settle it:
// - "mean": every value the mean of the checkpoints' values;
// - "vote": the mean values, with each state's greedy action the one most checkpoints take there
//   (a state a checkpoint never updated, all values 0, gives no vote; a tie goes to the larger mean
//   value), its value raised to one above the state's best mean value where that is another action.
// Both keep the last table's metadata and no extra tables (they are chosen tables, not resumable).
QTableFile combineCheckpoints(const std::vector<QTableFile>& tables, const std::string& kind);

// The index of the chosen checkpoint of `scores` (not empty). With `margin` 0 the best by
// betterCheckpoint. With a margin (a share of the starts, 0..1) every checkpoint that drives at most
// floor(margin * starts) fewer starts without a collision than the most crash-free one competes,
// and the most time in band wins among them (a tie: the earlier one): a checkpoint one crash short
// of the safest one but keeping three times its time in band is the better table. Throws
// std::invalid_argument for an empty list or a margin outside [0, 1].
std::size_t chooseCheckpoint(const std::vector<CheckpointScore>& scores, double margin);

// The indices of the candidates that compete in chooseCheckpoint: those at most floor(margin *
// starts) starts short of the most crash-free one (with margin 0 the most crash-free alone).
std::vector<std::size_t> withinMargin(const std::vector<CheckpointScore>& scores, double margin);

// With a second judge: among the candidates within the margin that it judged (`robust` set), the one
// with the most starts crash-free there, then the most time in band as first judged, then the
// earlier. Throws std::invalid_argument when none within the margin was judged so.
std::size_t chooseRobust(const std::vector<CheckpointScore>& scores, double margin);

// When the checkpoints are taken: every `every` episodes from `from` on (from < 0: half of
// `total`), and after the last of `total`; train_fast and the learner node share it so that they
// score the same checkpoints. Fewer than two such checkpoints leave nothing to choose from (a short
// run of a preset whose recipe selects, e.g. 20 episodes every 100): the schedule is then off,
// `every` 0, and the run keeps its last table as without selection (`asked` keeps the value).
struct SelectionSchedule
{
  SelectionSchedule(int every, int from, int total)
    : every(every), from(from < 0 ? total / 2 : from), total(total), asked(every), checkpoints(count(every, this->from, total))
  {
    if (checkpoints < 2)
    {
      this->every = 0;
    }
  }
  bool due(int episode) const
  {
    return every > 0 && episode >= from && (episode % every == 0 || episode == total);
  }
  // How many checkpoints every `every` episodes from `from` on and after the last of `total` are.
  static int count(int every, int from, int total)
  {
    if (every <= 0 || from > total || total < 1)
    {
      return 0;
    }
    const int first = std::max(from, 1);
    return total / every - (first - 1) / every + (total % every != 0 ? 1 : 0);
  }

  // Why a schedule asked for is off (every 0 though asked > 0): "checkpoint selection off: 20
  // episodes hold 1 checkpoint(s) of every 100 from episode 10, ...".
  std::string offNote() const
  {
    return "checkpoint selection off: " + std::to_string(total) + " episodes hold " + std::to_string(checkpoints) +
           " checkpoint(s) of every " + std::to_string(asked) + " from episode " + std::to_string(from) +
           ", nothing to choose from; q_table.yaml is the last table";
  }

  int every;
  int from;
  int total;
  int asked;        // the `every` asked for
  int checkpoints;  // how many the schedule asked for takes
};

// Where a run keeps the checkpoint after `episode`, relative to its output directory
// ("checkpoints/q_table_001500.yaml"): train_fast and the learner node write the same files.
std::string checkpointFileName(int episode);

// selection.csv: its header and one candidate's row (its kind last).
const char* selectionCsvHeader();
std::string selectionCsvRow(const CheckpointScore& score);

// The metadata.selection line of a chosen table: its episode (or that it is the mean or the vote of
// the checkpoints), how many checkpoints it was chosen from (every `every` episodes from `from`, and
// their mean and vote), on which worlds (`worlds`, as given), its score and, with a margin > 0, the
// rule it won by; with a second judge (`robust`, what it judged under, e.g. "100 ms latency and the
// acceleration limits"), the rule and the chosen one's starts crash-free there.
std::string selectionNote(const CheckpointScore& best, std::size_t checkpoints, int every, int from, double seconds,
                          const std::string& worlds, double margin = 0.0, const std::string& robust = "");

class CheckpointSelector
{
public:
  // Greedy runs of `seconds` from every start of `worlds`, in simulators with `config`, with the
  // state space and actions of `agent_config`; the best is chosen by chooseCheckpoint with
  // `margin`. Throws std::invalid_argument without a world or a start, for seconds <= 0 or a
  // margin outside [0, 1]. The starts of a drive run on up to `threads` threads (parallelFor); the
  // scores, and so the choice, are the same for any count.
  CheckpointSelector(std::vector<World> worlds, const InProcessConfig& config, const AgentConfig& agent_config,
                     double seconds, double margin = 0.0, int threads = 1);

  // Scores `file` (the table after `episode`) and keeps it.
  const CheckpointScore& score(int episode, const QTableFile& file);
  // Scores the mean and the vote of the checkpoints scored so far (combineCheckpoints, after the
  // last checkpoint; at least two) and keeps them as candidates: a tie keeps the checkpoint. Returns
  // their scores.
  std::vector<CheckpointScore> scoreCombinations();
  // The second judge (TrainingRecipe::select_robust_to), after the last candidate: drives every
  // candidate within the margin again in simulators with `robust` (the selection's configuration
  // with the second judge's conditions) and makes chooseRobust's choice the best. Returns the
  // indices it drove.
  std::vector<std::size_t> judgeRobustness(const InProcessConfig& robust);

  bool hasBest() const
  {
    return !tables_.empty();
  }
  // The best table so far and its score; only with hasBest().
  const QTableFile& bestTable() const
  {
    return tables_[best_];
  }
  const CheckpointScore& bestScore() const
  {
    return scores_[best_];
  }
  const std::vector<CheckpointScore>& scores() const
  {
    return scores_;
  }
  int startCount() const;
  const std::vector<World>& worlds() const
  {
    return worlds_;
  }

private:
  // Greedy runs of `file` from every start of the worlds in simulators with `config`.
  SuiteFigures drive(const QTableFile& file, const InProcessConfig& config);

  std::vector<World> worlds_;
  InProcessConfig config_;
  double seconds_;
  double margin_;
  int threads_;
  std::shared_ptr<Agent> greedy_;
  std::vector<CheckpointScore> scores_;
  std::vector<QTableFile> tables_;  // one per score (a 180-state table is 7 KB)
  std::size_t best_ = 0;
};

}  // namespace wallfollow_rl

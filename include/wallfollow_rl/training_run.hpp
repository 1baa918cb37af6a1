// One training run, whoever drives it: the recipe (the preset's `training` section under what the
// driver was told), the episodes and their log, checkpoints, checkpoint selection, lap checks and
// the final tables. train_fast and the learner node (and its nodelet) are drivers of it: each makes
// the episodes its own way -- the in-process simulator (InProcessEpisodes, a StepSource) or the
// scan/cmd_vel lockstep over ROS topics -- and hands every finished episode to episodeEnded(), so
// every rule about what a run keeps and writes lives here once (docs/design.md, "Code layout").
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/checkpoint_selection.hpp"
#include "wallfollow_rl/episode_log.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/sim_randomisation.hpp"
#include "wallfollow_rl/start_selector.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// What a driver was told (train_fast's flags, the learner's private parameters); whatever is unset
// is the preset's recipe.
struct TrainingAsk
{
  std::optional<int> episodes;
  std::optional<int> select_every;
  std::optional<double> select_margin;
  std::string world;          // empty: the recipe's training world
  std::string select_worlds;  // empty: the recipe's, else kDefaultSelectWorlds
  int select_from = -1;       // -1: half the episodes
  // Without a world of its own or the recipe's: paper, or none (a learner without a preset takes
  // the starts the simulator gives).
  bool world_defaults_to_paper = true;
  // Where the tables go; empty: nowhere, and a selection the recipe asks for is off (a note naming
  // `out_name`, the driver's flag or parameter, says so).
  std::string out;
  std::string out_name = "out";
  // The conditions drawn at every training episode's reset: those given here, the recipe's for the
  // rest unless `no_randomise`, except the ones held (by `conditions` or the recipe's conditions).
  SimRandomisation randomise;
  bool no_randomise = false;
  // The conditions the driver holds for the whole run (train_fast's --latency, --accel-limits,
  // --dropout, --scan-rate; the parameters a user set): each wins over the recipe's conditions.
  FixedConditions conditions;
};

// The recipe resolved: what the run does.
struct TrainingPlan
{
  int episodes = kDefaultTrainingEpisodes;
  std::string world;  // the training world (list); may be empty (see TrainingAsk)
  SimRandomisation randomise;
  // Held for the whole run (training episodes, selection, lap checks): the driver's, else the
  // recipe's training.conditions; `no_randomise` leaves them (they are no draws).
  FixedConditions conditions;
  std::string select_worlds = kDefaultSelectWorlds;
  int select_every = 0;  // 0: no selection (also when the schedule holds fewer than two checkpoints)
  int select_from = -1;
  double select_seconds = 150.0;
  double select_margin = kDefaultSelectionMargin;
  FixedConditions select_robust_to;  // the recipe's (TrainingRecipe::select_robust_to)

  SelectionSchedule schedule() const
  {
    return SelectionSchedule(select_every, select_from, episodes);
  }
};

// The one place the command line meets the preset's training section. `notes` gets the lines the
// user is told (a selection turned off, and why; a condition of the preset's training.conditions
// that the driver holds at another value). A select_from beyond the episodes is left for
// the driver to reject, naming its own flag or parameter.
TrainingPlan resolveTrainingPlan(const TrainingRecipe& recipe, const TrainingAsk& ask,
                                 std::vector<std::string>* notes);

// "100 ms latency and the acceleration limits": the conditions set in `c`, in words.
std::string describeConditions(const FixedConditions& c);

// Its conditions alone: `plan->conditions` (the driver's over the recipe's, a note for each held at
// another value than the preset's) and `plan->randomise` (the driver's draws; the recipe's for the
// rest unless no_randomise, never of a held condition). For the simulator node, which holds and
// draws a training's conditions while the learner resolves the rest.
void resolveConditions(const TrainingRecipe& recipe, const TrainingAsk& ask, TrainingPlan* plan,
                       std::vector<std::string>* notes);

// Makes episodes: one call, one finished episode of the agent the source drives.
class StepSource
{
public:
  virtual ~StepSource() = default;
  // Runs episode `episode` (1-based) of `episodes` and returns its summary.
  virtual const EpisodeSummary& runEpisode(int episode, int episodes) = 0;
};

// The in-process source: one simulator per training world, all driving the same agent, episode e
// on world (e - 1) mod N from that world's start selector (as InProcessTrainer::train with one).
class InProcessEpisodes : public StepSource
{
public:
  InProcessEpisodes(const std::vector<World>& worlds, const InProcessConfig& config,
                    const std::shared_ptr<Agent>& agent, StartSelector::Mode mode, std::uint64_t seed);
  const EpisodeSummary& runEpisode(int episode, int episodes) override;

private:
  std::vector<std::unique_ptr<InProcessTrainer>> trainers_;
  std::vector<StartSelector> starts_;
};

// Where and how a run keeps what it learns.
struct TrainingOutput
{
  std::string out;           // the output folder; empty: nothing is written (no selection then)
  std::string worlds_dir;    // where the bare names of the selection worlds are
  // What the driver calls the selection worlds (a flag, a parameter): errors reading them name it.
  std::string select_worlds_name = "select_worlds";
  int checkpoint_every = 0;  // out/checkpoint.yaml every N episodes; 0: none
  // out/checkpoint.yaml also at the end and at a stop (the learner node's resume).
  bool resumable = false;
  // This run continues out/checkpoint.yaml: episodes.csv keeps its rows through the checkpoint's
  // episode (the later ones run again) and is appended to.
  bool resume = false;
  // Threads that drive the selection's starts side by side (CheckpointSelector); the choice is the
  // same for any count.
  int select_threads = 1;
};

class TrainingRun
{
public:
  using Log = std::function<void(const std::string& line)>;

  // `agent` is the learner (it must outlive the run); `metadata` every table's (episodes_done is
  // set per table); `judge` the conditions of the selection's and the lap checks' simulators (no
  // randomisation: every checkpoint is judged alike); `episodes_done` the episodes a resumed run
  // begins after. A resumed run with nothing left to train opens no file. The selection worlds are
  // read now (a bad one fails here, not after the training). `log` gets the lines worth telling.
  // Throws on a file that cannot be read or written.
  TrainingRun(TrainingPlan plan, TrainingOutput output, Agent& agent, QTableMetadata metadata,
              const InProcessConfig& judge, int episodes_done, Log log);
  ~TrainingRun();

  const TrainingPlan& plan() const
  {
    return plan_;
  }
  bool selects() const
  {
    return schedule_.every > 0;
  }
  int episodesDone() const
  {
    return episodes_done_;
  }
  int nextEpisode() const
  {
    return episodes_done_ + 1;
  }
  bool trained() const
  {
    return episodes_done_ >= plan_.episodes;
  }

  // Every lap_check_every episodes (and after the last) the greedy table drives from `start` of
  // `world` (empty: its first) for `seconds`: out/lap_checks.csv and lapReport(). Throws for a
  // world without a lap or a start it does not have.
  void checkLaps(const World& world, int every, const std::string& start, double seconds);

  // After each finished episode: its row in episodes.csv, the checkpoint, the selection's copy of
  // the table, the lap check, and the table remembered as of this episode.
  void episodeEnded(const EpisodeSummary& s);
  // Every episode left, from `source`; `after` (may be empty) sees each after episodeEnded.
  void train(StepSource& source, const std::function<void(const EpisodeSummary&)>& after);

  // The end of the training: checkpoint.yaml (resumable), and the last table as q_table.yaml or,
  // with a selection, as q_table_last.yaml (q_table.yaml removed until choose() writes the choice).
  void writeLastTable();
  // With a selection: every kept checkpoint driven on the selection worlds (selection.csv), the best
  // written as q_table.yaml with its metadata.selection note. Returns the run's final table (the
  // last one without a selection). Throws "checkpoint selection: ..." when a checkpoint is missing.
  QTableFile choose();
  // Whether q_table.yaml already is this run's final table (a resumed run with nothing to train).
  bool finalTableWritten() const;

  // A stop mid-episode: `aborted`'s row, and the table of the last finished episode as q_table.yaml
  // (and checkpoint.yaml, resumable), so its resume runs the interrupted episode again.
  void stopDuring(const EpisodeSummary* aborted);
  std::string lapReport() const;
  std::string outPath(const std::string& name) const;

private:
  class LapChecks;
  QTableMetadata metadataAt(int episodes_done) const;
  void save(const std::string& name, int episodes_done) const;

  TrainingPlan plan_;
  TrainingOutput output_;
  SelectionSchedule schedule_;
  Agent& agent_;
  QTableMetadata metadata_;
  InProcessConfig judge_;
  int episodes_done_;
  Log log_;
  std::vector<World> select_worlds_;
  std::unique_ptr<EpisodeCsvWriter> csv_;
  QTableFile finished_;  // the table as of the end of episodes_done_
  std::unique_ptr<LapChecks> laps_;
};

}  // namespace wallfollow_rl

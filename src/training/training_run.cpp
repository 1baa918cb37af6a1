// One training run, whoever drives it (training_run.hpp).
#include "wallfollow_rl/training_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "wallfollow_rl/greedy_runs.hpp"
#include "wallfollow_rl/training_eta.hpp"
#include "wallfollow_rl/world_evaluation.hpp"
#include "wallfollow_rl/world_list.hpp"

namespace wallfollow_rl
{
namespace
{
std::string conditionText(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}
std::string conditionText(bool v)
{
  return v ? "true" : "false";
}

// The driver's held conditions over the preset's, with a note for each that the driver holds at
// another value than the preset.
FixedConditions heldConditions(const FixedConditions& preset, const FixedConditions& told,
                               std::vector<std::string>* notes)
{
  FixedConditions held = preset;
  const auto hold = [notes](const char* name, const auto& mine, auto& out) {
    if (!mine)
      return;
    if (out && *out != *mine)
      notes->push_back(std::string(name) + " " + conditionText(*mine) + " as told, not the preset's training.conditions." +
                       name + " " + conditionText(*out));
    out = mine;
  };
  hold("latency", told.latency, held.latency);
  hold("accel_limits", told.accel_limits, held.accel_limits);
  hold("dropout", told.dropout, held.dropout);
  hold("scan_rate", told.scan_rate, held.scan_rate);
  return held;
}
}  // namespace

void resolveConditions(const TrainingRecipe& recipe, const TrainingAsk& ask, TrainingPlan* plan,
                       std::vector<std::string>* notes)
{
  plan->conditions = heldConditions(recipe.conditions, ask.conditions, notes);
  plan->randomise = ask.randomise;
  // Each condition the driver draws itself is drawn so; the rest as the preset says, except those
  // held (by the driver or the preset).
  if (!ask.no_randomise)
  {
    plan->randomise.fillUnsetFrom(plan->conditions.undrawn(recipe.randomise));
  }
}

namespace
{
using CsvFile = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// A selection score file at `path`, its header written.
CsvFile selectionCsv(const std::string& path)
{
  CsvFile csv(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!csv)
    throw std::runtime_error("cannot write " + path);
  std::fputs(selectionCsvHeader(), csv.get());
  return csv;
}
}  // namespace

std::string describeConditions(const FixedConditions& c)
{
  std::vector<std::string> parts;
  char text[64];
  if (c.latency)
  {
    std::snprintf(text, sizeof(text), "%.0f ms latency", 1000.0 * *c.latency);
    parts.emplace_back(text);
  }
  if (c.accel_limits)
    parts.emplace_back(*c.accel_limits ? "the acceleration limits" : "no acceleration limits");
  if (c.dropout)
  {
    std::snprintf(text, sizeof(text), "%.0f %% of the beams dropped", 100.0 * *c.dropout);
    parts.emplace_back(text);
  }
  if (c.scan_rate)
  {
    std::snprintf(text, sizeof(text), "%g Hz scans", *c.scan_rate);
    parts.emplace_back(text);
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i)
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return out;
}

TrainingPlan resolveTrainingPlan(const TrainingRecipe& recipe, const TrainingAsk& ask,
                                 std::vector<std::string>* notes)
{
  TrainingPlan plan;
  plan.episodes = ask.episodes ? *ask.episodes : recipe.episodes;
  plan.world = ask.world;
  // An evaluation only (0 episodes) is of paper.yaml unless told, whatever the preset trains on.
  if (plan.world.empty() && ask.world_defaults_to_paper)
    plan.world = recipe.world.empty() || plan.episodes == 0 ? "paper" : recipe.world;
  plan.select_worlds = !ask.select_worlds.empty() ? ask.select_worlds
                                                  : recipe.select_worlds.empty() ? kDefaultSelectWorlds
                                                                                 : recipe.select_worlds;
  plan.select_margin = ask.select_margin ? *ask.select_margin : recipe.select_margin;
  plan.select_robust_to = recipe.select_robust_to;
  plan.select_from = ask.select_from;
  resolveConditions(recipe, ask, &plan, notes);
  plan.select_every = ask.select_every ? *ask.select_every : recipe.select_every;
  if (!ask.select_every && plan.select_every > 0 && ask.out.empty() && plan.episodes > 0)
  {
    notes->push_back("the preset's checkpoint selection (select_every " + std::to_string(plan.select_every) +
                     ") is off without " + ask.out_name);
    plan.select_every = 0;
  }
  const SelectionSchedule schedule = plan.schedule();
  if (plan.episodes > 0 && schedule.asked > 0 && schedule.every == 0 && plan.select_from <= plan.episodes)
  {
    notes->push_back(schedule.offNote());
    plan.select_every = 0;
  }
  return plan;
}

InProcessEpisodes::InProcessEpisodes(const std::vector<World>& worlds, const InProcessConfig& config,
                                     const std::shared_ptr<Agent>& agent, StartSelector::Mode mode,
                                     std::uint64_t seed)
{
  for (const World& world : worlds)
  {
    trainers_.push_back(std::make_unique<InProcessTrainer>(world, config, agent));
    std::vector<std::string> names;
    for (const Start& s : world.starts)
      names.push_back(s.name);
    starts_.emplace_back(names, mode, seed);
  }
}

const EpisodeSummary& InProcessEpisodes::runEpisode(int episode, int episodes)
{
  const auto n = static_cast<int>(trainers_.size());
  const auto w = static_cast<std::size_t>((episode - 1) % n);
  return trainers_[w]->runEpisode(starts_[w].startFor((episode - 1) / n + 1), episode, episodes);
}

// The greedy table from one start of a world in a simulator of its own, so training sees exactly
// what it would without the checks; out/lap_checks.csv gets a row per check.
class TrainingRun::LapChecks
{
public:
  LapChecks(const World& world, int every, const std::string& start, double seconds, const AgentConfig& config,
            const InProcessConfig& judge, const std::string& csv_path)
    : world_(world), every_(every), start_(start.empty() ? world.starts.front().name : start), seconds_(seconds)
  {
    if (world.lap.empty())
      throw std::invalid_argument("lap checks: world '" + world.name + "' has no lap");
    if (!world.findStart(start_))
      throw std::invalid_argument("lap checks: world '" + world.name + "' has no start '" + start_ + "'");
    checker_ = std::make_unique<InProcessTrainer>(world, judge, greedyAgent(config, seconds));
    if (!csv_path.empty())
    {
      csv_.reset(std::fopen(csv_path.c_str(), "w"));
      if (!csv_)
        throw std::runtime_error("cannot write '" + csv_path + "'");
      std::fprintf(csv_.get(), "episode,start,laps,end_reason,sim_time\n");
    }
  }

  void after(int episode, int episodes, const QTable& table)
  {
    if (episode % every_ != 0 && episode != episodes)
      return;
    QTableFile file;
    file.table = table;
    checker_->agent().setTable(file);
    Evaluation evaluation = evaluationOf(world_);
    const EpisodeSummary& r = checker_->runEpisode(start_, 1, 1, [&](const SimWorld& sim, const StepResult& step) {
      addGreedyStep(evaluation, sim, step);
    });
    const std::size_t laps = evaluation.metrics().laps_before_collision;
    if (laps > 0 && first_clean_lap_ < 0)
      first_clean_lap_ = episode;
    if (csv_)
    {
      std::fprintf(csv_.get(), "%d,%s,%zu,%s,%.1f\n", episode, start_.c_str(), laps, endReasonName(r.end),
                   r.sim_time);
      std::fflush(csv_.get());
    }
  }

  std::string report() const
  {
    char how[160];
    std::snprintf(how, sizeof(how), "(greedy from %s for %.0f s, checked every %d episodes)", start_.c_str(),
                  seconds_, every_);
    return "first clean lap: " +
           (first_clean_lap_ > 0 ? "episode " + std::to_string(first_clean_lap_) : std::string("none")) + " " + how;
  }

private:
  World world_;
  int every_;
  std::string start_;
  double seconds_;
  std::unique_ptr<InProcessTrainer> checker_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_{ nullptr, &std::fclose };
  int first_clean_lap_ = -1;
};

TrainingRun::TrainingRun(TrainingPlan plan, TrainingOutput output, Agent& agent, QTableMetadata metadata,
                         const InProcessConfig& judge, int episodes_done, Log log)
  : plan_(std::move(plan)),
    output_(std::move(output)),
    schedule_(plan_.schedule()),
    agent_(agent),
    metadata_(std::move(metadata)),
    judge_(judge),
    episodes_done_(episodes_done),
    log_(std::move(log))
{
  metadata_.episodes_total = plan_.episodes;
  finished_ = agent_.tableFile(metadataAt(episodes_done_));
  if (output_.out.empty())
  {
    schedule_.every = 0;
    return;
  }
  if (selects())
  {
    try
    {
      for (auto& w : loadWorldList(plan_.select_worlds, output_.worlds_dir))
        select_worlds_.push_back(std::move(w.second));
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error(output_.select_worlds_name + ": " + e.what());
    }
  }
  if (output_.resume && trained())
  {
    return;  // nothing trains: episodes.csv and every table stay as they are
  }
  std::filesystem::create_directories(output_.out);
  const std::string episodes_csv = outPath("episodes.csv");
  if (output_.resume)
  {
    const int dropped = keepEpisodesThrough(episodes_csv, episodes_done_);
    if (dropped > 0)
    {
      log_(episodes_csv + ": dropped " + std::to_string(dropped) + " rows of episodes after the checkpoint's " +
           std::to_string(episodes_done_) + " (they run again)");
    }
  }
  csv_ = std::make_unique<EpisodeCsvWriter>(episodes_csv, output_.resume);
}

TrainingRun::~TrainingRun() = default;

void TrainingRun::checkLaps(const World& world, int every, const std::string& start, double seconds)
{
  laps_ = std::make_unique<LapChecks>(world, every, start, seconds, agent_.config(), judge_,
                                      output_.out.empty() ? std::string() : outPath("lap_checks.csv"));
}

std::string TrainingRun::outPath(const std::string& name) const
{
  return (std::filesystem::path(output_.out) / name).string();
}

QTableMetadata TrainingRun::metadataAt(int episodes_done) const
{
  QTableMetadata md = metadata_;
  md.episodes_done = episodes_done;
  return md;
}

void TrainingRun::save(const std::string& name, int episodes_done) const
{
  saveQTable(outPath(name), agent_.tableFile(metadataAt(episodes_done)));
}

void TrainingRun::episodeEnded(const EpisodeSummary& s)
{
  episodes_done_ = s.episode;
  if (csv_)
    csv_->write(s);
  if (output_.checkpoint_every > 0 && episodes_done_ % output_.checkpoint_every == 0)
    save("checkpoint.yaml", episodes_done_);
  if (schedule_.due(episodes_done_))
  {
    std::filesystem::create_directories(outPath("checkpoints"));
    save(checkpointFileName(episodes_done_), episodes_done_);
  }
  if (laps_)
    laps_->after(episodes_done_, plan_.episodes, agent_.table());
  if (output_.resumable)
    finished_ = agent_.tableFile(metadataAt(episodes_done_));
}

void TrainingRun::train(StepSource& source, const std::function<void(const EpisodeSummary&)>& after)
{
  while (!trained())
  {
    const EpisodeSummary& s = source.runEpisode(nextEpisode(), plan_.episodes);
    episodeEnded(s);
    if (after)
      after(s);
  }
}

void TrainingRun::writeLastTable()
{
  if (output_.out.empty())
    return;
  if (output_.resumable)
    save("checkpoint.yaml", episodes_done_);
  if (selects())
  {
    // q_table.yaml names the chosen table only: until the choice is written there is none, so a
    // run killed during the selection is completed by its resume.
    save("q_table_last.yaml", episodes_done_);
    std::filesystem::remove(outPath("q_table.yaml"));
  }
  else
  {
    save("q_table.yaml", episodes_done_);
  }
}

QTableFile TrainingRun::choose()
{
  if (!selects())
    return agent_.tableFile(metadataAt(episodes_done_));
  try
  {
    CheckpointSelector selector(select_worlds_, judge_, agent_.config(), plan_.select_seconds, plan_.select_margin,
                                output_.select_threads);
    const CsvFile csv = selectionCsv(outPath("selection.csv"));
    const int count = SelectionSchedule::count(schedule_.every, schedule_.from, plan_.episodes);
    int k = 0;
    const auto started = std::chrono::steady_clock::now();
    for (int episode = schedule_.from; episode <= plan_.episodes; ++episode)
    {
      if (!schedule_.due(episode))
        continue;
      ++k;
      const std::string path = outPath(checkpointFileName(episode));
      if (!std::filesystem::exists(path))
        throw std::runtime_error(path + " is missing (was part of this run trained without selection?)");
      const CheckpointScore& c = selector.score(episode, loadQTable(path));
      const SuiteFigures& f = c.figures;
      std::fputs(selectionCsvRow(c).c_str(), csv.get());
      std::fflush(csv.get());
      // Every drive costs about the same (the same starts for the same seconds): the time left is
      // linear in the drives left. Those are the checkpoints to come, the mean and the vote and, with
      // a second judge, the candidates within the margin, as many as are within it so far.
      const double so_far = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::size_t left = static_cast<std::size_t>(count + 2 - k);
      if (plan_.select_robust_to.any())
        left += withinMargin(selector.scores(), plan_.select_margin).size();
      std::ostringstream line;
      line << "selection: checkpoint " << k << " of " << count << " (episode " << episode << "): " << f.crash_free
           << " of " << f.starts << " starts crash-free, " << 100.0 * f.band << " % in band; "
           << formatDuration(so_far) << " so far, ETA " << formatDuration(so_far / k * static_cast<double>(left));
      log_(line.str());
    }
    // The checkpoints' mean and vote (combineCheckpoints) compete with them.
    if (selector.scores().size() >= 2)
    {
      for (const CheckpointScore& c : selector.scoreCombinations())
      {
        std::fputs(selectionCsvRow(c).c_str(), csv.get());
        std::fflush(csv.get());
        std::ostringstream line;
        line << "selection: the " << c.kind << " of the " << count << " checkpoints: " << c.figures.crash_free << " of "
             << c.figures.starts << " starts crash-free, " << 100.0 * c.figures.band << " % in band";
        log_(line.str());
      }
    }
    // The second judge: the candidates within the margin again, under its conditions.
    std::string robust_label;
    if (plan_.select_robust_to.any())
    {
      robust_label = describeConditions(plan_.select_robust_to);
      const FixedConditions& c = plan_.select_robust_to;
      InProcessConfig robust = judge_;
      setRealism(robust, c.latency.value_or(judge_.sim.latency), c.accel_limits.value_or(judge_.sim.accel_limits),
                 c.dropout.value_or(judge_.sim.lds.dropout));
      const CsvFile rcsv = selectionCsv(outPath("selection_robust.csv"));
      const std::size_t candidates = withinMargin(selector.scores(), plan_.select_margin).size();
      const double so_far = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::ostringstream intro;
      intro << "selection: " << candidates << (candidates == 1 ? " candidate" : " candidates")
            << " within the margin driven again with " << robust_label << "; " << formatDuration(so_far)
            << " so far, ETA "
            << formatDuration(so_far / static_cast<double>(selector.scores().size()) * static_cast<double>(candidates));
      log_(intro.str());
      for (const std::size_t i : selector.judgeRobustness(robust))
      {
        CheckpointScore row = selector.scores()[i];
        row.figures = *row.robust;
        std::fputs(selectionCsvRow(row).c_str(), rcsv.get());
        std::ostringstream line;
        line << "selection: with " << robust_label << ", the " << row.kind
             << (row.kind == "checkpoint" ? " of episode " + std::to_string(row.episode) : std::string()) << ": "
             << row.figures.crash_free << " of " << row.figures.starts << " starts crash-free, "
             << 100.0 * row.figures.band << " % in band";
        log_(line.str());
      }
    }
    QTableFile best = selector.bestTable();
    best.metadata.selection = selectionNote(selector.bestScore(), static_cast<std::size_t>(count), schedule_.every,
                                            schedule_.from, plan_.select_seconds, plan_.select_worlds,
                                            plan_.select_margin, robust_label);
    saveQTable(outPath("q_table.yaml"), best);
    return best;
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(std::string("checkpoint selection: ") + e.what());
  }
}

bool TrainingRun::finalTableWritten() const
{
  const std::string path = outPath("q_table.yaml");
  if (!std::filesystem::exists(path))
    return false;
  try
  {
    // A q_table.yaml of an earlier stop (Ctrl-C) is not the end of the run. A chosen table is of
    // the episode of its checkpoint, often not the last: its selection note marks it.
    const QTableMetadata md = loadQTable(path).metadata;
    return selects() ? !md.selection.empty() : md.episodes_done == episodes_done_;
  }
  catch (const std::exception&)
  {
    return false;
  }
}

void TrainingRun::stopDuring(const EpisodeSummary* aborted)
{
  if (aborted && csv_)
    csv_->write(*aborted);
  if (output_.out.empty())
    return;
  // Labelled with the last finished episode, so without the interrupted one's updates: its resume
  // runs that episode again from the table as it was.
  saveQTable(outPath("q_table.yaml"), finished_);
  if (output_.resumable)
    saveQTable(outPath("checkpoint.yaml"), finished_);
}

std::string TrainingRun::lapReport() const
{
  return laps_ ? laps_->report() : std::string();
}

}  // namespace wallfollow_rl

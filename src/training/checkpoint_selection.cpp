#include "wallfollow_rl/checkpoint_selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "wallfollow_rl/parallel_for.hpp"

namespace wallfollow_rl
{

bool betterCheckpoint(const SuiteFigures& a, const SuiteFigures& b)
{
  if (a.crash_free != b.crash_free)
    return a.crash_free > b.crash_free;
  return a.band > b.band;
}

std::size_t chooseCheckpoint(const std::vector<CheckpointScore>& scores, double margin)
{
  if (scores.empty())
    throw std::invalid_argument("no checkpoint to choose from");
  std::size_t best = scores.size();  // withinMargin rejects a margin outside [0, 1]
  for (const std::size_t i : withinMargin(scores, margin))
    if (best == scores.size() || scores[i].figures.band > scores[best].figures.band)
      best = i;
  return best;
}

std::vector<std::size_t> withinMargin(const std::vector<CheckpointScore>& scores, double margin)
{
  if (!(margin >= 0.0 && margin <= 1.0))
    throw std::invalid_argument("the checkpoint selection margin must be between 0 and 1");
  int most_crash_free = 0;
  for (const CheckpointScore& s : scores)
    most_crash_free = std::max(most_crash_free, s.figures.crash_free);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < scores.size(); ++i)
  {
    const SuiteFigures& f = scores[i].figures;
    // The share of the starts, rounded down, so that a margin of 0 admits only the most crash-free.
    const int allowed = static_cast<int>(std::floor(margin * f.starts + 1e-9));
    if (f.crash_free >= most_crash_free - allowed)
      out.push_back(i);
  }
  return out;
}

std::size_t chooseRobust(const std::vector<CheckpointScore>& scores, double margin)
{
  std::size_t best = scores.size();
  for (const std::size_t i : withinMargin(scores, margin))
  {
    if (!scores[i].robust)
      continue;
    if (best == scores.size())
    {
      best = i;
      continue;
    }
    const SuiteFigures& r = *scores[i].robust;
    const SuiteFigures& b = *scores[best].robust;
    if (r.crash_free > b.crash_free ||
        (r.crash_free == b.crash_free && scores[i].figures.band > scores[best].figures.band))
      best = i;
  }
  if (best == scores.size())
    throw std::invalid_argument("no candidate within the margin was judged under the second judge's conditions");
  return best;
}

QTableFile combineCheckpoints(const std::vector<QTableFile>& tables, const std::string& kind)
{
  if (tables.empty())
    throw std::invalid_argument("no checkpoint to combine");
  if (kind != "mean" && kind != "vote")
    throw std::invalid_argument("unknown combination of checkpoints: " + kind);
  const int states = tables.front().table.numStates();
  for (const QTableFile& t : tables)
    if (t.table.numStates() != states)
      throw std::invalid_argument("checkpoints of different state spaces cannot be combined");
  QTableFile out;
  out.metadata = tables.back().metadata;
  out.table = QTable(states);
  const double n = static_cast<double>(tables.size());
  for (int s = 0; s < states; ++s)
  {
    ActionValues& mean = out.table.row(s);
    for (const QTableFile& t : tables)
      for (int a = 0; a < kNumActions; ++a)
        mean[static_cast<std::size_t>(a)] += t.table.at(s, a) / n;
    if (kind != "vote")
      continue;
    std::array<int, kNumActions> votes{};
    for (const QTableFile& t : tables)
    {
      const ActionValues& q = t.table.row(s);
      if (std::any_of(q.begin(), q.end(), [](double v) { return v != 0.0; }))
        ++votes[static_cast<std::size_t>(greedyAction(q))];
    }
    int chosen = greedyAction(mean);
    for (int a = 0; a < kNumActions; ++a)
    {
      const auto i = static_cast<std::size_t>(a), c = static_cast<std::size_t>(chosen);
      if (votes[i] > votes[c] || (votes[i] == votes[c] && mean[i] > mean[c]))
        chosen = a;
    }
    if (chosen != greedyAction(mean))
      mean[static_cast<std::size_t>(chosen)] = *std::max_element(mean.begin(), mean.end()) + 1.0;
  }
  return out;
}

std::string checkpointFileName(int episode)
{
  char name[64];
  std::snprintf(name, sizeof(name), "checkpoints/q_table_%06d.yaml", episode);
  return name;
}

const char* selectionCsvHeader()
{
  return "episode,starts,crash_free,band,mean_abs_error,laps,table\n";
}

std::string selectionCsvRow(const CheckpointScore& score)
{
  const SuiteFigures& f = score.figures;
  char row[160];
  std::snprintf(row, sizeof(row), "%d,%d,%d,%.4f,%.4f,%zu,%s\n", score.episode, f.starts, f.crash_free, f.band,
                f.error, f.laps, score.kind.c_str());
  return row;
}

std::string selectionNote(const CheckpointScore& best, std::size_t checkpoints, int every, int from, double seconds,
                          const std::string& worlds, double margin, const std::string& robust)
{
  char text[256];
  const std::string what = best.kind == "checkpoint" ? "episode " + std::to_string(best.episode) :
                                                      "the " + best.kind + " of the checkpoints";
  std::snprintf(text, sizeof(text),
                "%s, best of %zu checkpoints (every %d episodes from %d) and their mean and vote driven greedily for "
                "%.0f s from the %d starts of ",
                what.c_str(), checkpoints, every, from, seconds, best.figures.starts);
  char score[96];
  std::snprintf(score, sizeof(score), ": %d crash-free, %.1f %% in band", best.figures.crash_free,
                100.0 * best.figures.band);
  std::string note = text + worlds + score;
  if (!robust.empty() && best.robust)
  {
    char rule[128];
    std::snprintf(rule, sizeof(rule), " (of those within %.0f %% of the starts of the safest, the most crash-free with ",
                  100.0 * margin);
    note += rule + robust + ": " + std::to_string(best.robust->crash_free) + ")";
  }
  else if (margin > 0.0)
  {
    char rule[96];
    std::snprintf(rule, sizeof(rule), " (the most in band of those within %.0f %% of the starts of the safest)",
                  100.0 * margin);
    note += rule;
  }
  return note;
}

CheckpointSelector::CheckpointSelector(std::vector<World> worlds, const InProcessConfig& config,
                                       const AgentConfig& agent_config, double seconds, double margin,
                                       int threads)
  : worlds_(std::move(worlds)), config_(config), seconds_(seconds), margin_(margin), threads_(threads)
{
  if (!(margin_ >= 0.0 && margin_ <= 1.0))
    throw std::invalid_argument("the checkpoint selection margin must be between 0 and 1");
  if (worlds_.empty())
    throw std::invalid_argument("checkpoint selection needs at least one world");
  if (!(seconds_ > 0.0))
    throw std::invalid_argument("checkpoint selection needs runs of more than 0 s");
  if (startCount() == 0)
    throw std::invalid_argument("the checkpoint selection worlds have no start");
  greedy_ = greedyAgent(agent_config, seconds_);
}

int CheckpointSelector::startCount() const
{
  int n = 0;
  for (const World& w : worlds_)
    n += static_cast<int>(w.starts.size());
  return n;
}

SuiteFigures CheckpointSelector::drive(const QTableFile& file, const InProcessConfig& config)
{
  greedy_->setTable(file);
  const InProcessTrainer::Controller controller = greedyTableController(*greedy_);
  // Every start drives in simulators of its own and reads the table and the controller only, so the
  // starts can run side by side; summarize adds the outcomes up in the starts' order.
  std::vector<std::pair<const World*, const Start*>> starts;
  for (const World& w : worlds_)
    for (const Start& s : w.starts)
      starts.emplace_back(&w, &s);
  std::vector<StartOutcome> outcomes(starts.size());
  parallelFor(starts.size(), threads_, [&](std::size_t i) {
    outcomes[i] = driveFromStart(*starts[i].first, starts[i].second->name, config, greedy_, seconds_, controller);
  });
  return summarize(outcomes);
}

const CheckpointScore& CheckpointSelector::score(int episode, const QTableFile& file)
{
  CheckpointScore score;
  score.episode = episode;
  score.figures = drive(file, config_);
  scores_.push_back(score);
  tables_.push_back(file);
  best_ = chooseCheckpoint(scores_, margin_);
  return scores_.back();
}

std::vector<std::size_t> CheckpointSelector::judgeRobustness(const InProcessConfig& robust)
{
  const std::vector<std::size_t> candidates = withinMargin(scores_, margin_);
  for (const std::size_t i : candidates)
    scores_[i].robust = drive(tables_[i], robust);
  best_ = chooseRobust(scores_, margin_);
  return candidates;
}

std::vector<CheckpointScore> CheckpointSelector::scoreCombinations()
{
  const bool combined =
      std::any_of(scores_.begin(), scores_.end(), [](const CheckpointScore& c) { return c.kind != "checkpoint"; });
  if (combined || scores_.size() < 2)
    throw std::logic_error("the checkpoints are combined once, after at least two are scored");
  const std::vector<QTableFile> checkpoints(tables_.begin(), tables_.end());
  std::vector<CheckpointScore> out;
  for (const char* kind : { "mean", "vote" })
  {
    const int episode = scores_.back().episode;
    score(episode, combineCheckpoints(checkpoints, kind));
    scores_.back().kind = kind;
    out.push_back(scores_.back());
  }
  return out;
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/recorded_actions.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{
namespace
{
// Scans kept for late transitions; a transition arrives one scan after the scan it answers.
constexpr std::size_t kMaxPending = 50;
}  // namespace

int nearestAction(double angular_z)
{
  int best = 0;
  for (int a = 1; a < kNumActions; ++a)
  {
    if (std::abs(actionAngular(a) - angular_z) < std::abs(actionAngular(best) - angular_z))
    {
      best = a;
    }
  }
  return best;
}

std::vector<ActionComparison> RecordedActions::addScan(double stamp, int state, int greedy)
{
  ++scans_;
  if (state >= 0 && state < kNumStates)
  {
    ++visits_[static_cast<std::size_t>(state)];
  }
  pending_.push_back(Pending{ stamp, state, greedy, false });
  while (pending_.size() > kMaxPending)
  {
    pending_.pop_front();
  }
  std::vector<ActionComparison> out;
  while (!waiting_.empty() && waiting_.front().next_stamp <= stamp)
  {
    match(waiting_.front(), &out);
    waiting_.pop_front();
  }
  return out;
}

ActionComparison RecordedActions::count(Pending& p, int recorded_state, int recorded_action, bool check_state)
{
  p.compared = true;
  ActionComparison c{ p.stamp, p.state, p.greedy, recorded_action, !check_state || recorded_state == p.state };
  if (!c.state_matches)
  {
    ++state_mismatches_;
    return c;
  }
  ++compared_;
  ++recorded_per_action_[static_cast<std::size_t>(recorded_action)];
  if (recorded_action == p.greedy)
  {
    ++agreed_;
    ++agreed_per_action_[static_cast<std::size_t>(recorded_action)];
  }
  return c;
}

void RecordedActions::match(const Waiting& w, std::vector<ActionComparison>* out)
{
  for (auto it = pending_.rbegin(); it != pending_.rend(); ++it)
  {
    if (it->stamp < w.next_stamp)
    {
      if (!it->compared)
      {
        out->push_back(count(*it, w.state, w.action, true));
      }
      return;
    }
  }
}

std::vector<ActionComparison> RecordedActions::addTransition(double next_stamp, int recorded_state, int recorded_action)
{
  seen_transitions_ = true;
  std::vector<ActionComparison> out;
  const Waiting w{ next_stamp, recorded_state, recorded_action };
  if (!pending_.empty() && pending_.back().stamp >= next_stamp)
  {
    match(w, &out);
    return out;
  }
  // Transitions arrive in stamp order (one topic); keep the queue bounded.
  waiting_.push_back(w);
  while (waiting_.size() > kMaxPending)
  {
    waiting_.pop_front();
  }
  return out;
}

std::optional<ActionComparison> RecordedActions::addCommand(int recorded_action)
{
  if (seen_transitions_ || pending_.empty() || pending_.back().compared)
  {
    return std::nullopt;
  }
  return count(pending_.back(), pending_.back().state, recorded_action, false);
}

double RecordedActions::agreement() const
{
  return compared_ > 0 ? static_cast<double>(agreed_) / compared_ : std::numeric_limits<double>::quiet_NaN();
}

std::string RecordedActions::reportYaml(const std::string& q_table) const
{
  std::ostringstream y;
  y << "q_table: \"" << q_table << "\"\n"
    << "source: " << source() << "\n"
    << "scans: " << scans_ << "\n"
    << "compared: " << compared_ << "\n"
    << "agreed: " << agreed_ << "\n"
    << "agreement: " << (compared_ > 0 ? formatDouble(agreement()) : std::string(".nan")) << "\n"
    << "state_mismatches: " << state_mismatches_ << "\n"
    << "agreement_per_recorded_action:\n";
  for (int a = 0; a < kNumActions; ++a)
  {
    const int n = recorded_per_action_[static_cast<std::size_t>(a)];
    y << "  " << actionName(a) << ": {recorded: " << n
      << ", agreed: " << agreed_per_action_[static_cast<std::size_t>(a)] << "}\n";
  }
  y << "state_visits:  # scans per state, visited states only\n";
  for (int s = 0; s < kNumStates; ++s)
  {
    if (visits_[static_cast<std::size_t>(s)] > 0)
    {
      y << "  \"" << paperStateSpace().label(s) << "\": " << visits_[static_cast<std::size_t>(s)] << "\n";
    }
  }
  return y.str();
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/watched_states.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "wallfollow_rl/text_file.hpp"

namespace wallfollow_rl
{
namespace
{
[[noreturn]] void fail(const std::string& source, const std::string& what)
{
  throw std::runtime_error("watched-states file '" + source + "': " + what);
}
}  // namespace

WatchedStates WatchedStates::fromYaml(const std::string& text, const std::string& source)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    fail(source, std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap() || root.size() == 0)
  {
    fail(source, "the top level must be a map from action name to a list of state labels");
  }
  WatchedStates w;
  for (const auto& kv : root)
  {
    const std::string name = kv.first.as<std::string>();
    const int action = actionFromName(name);
    if (action < 0)
    {
      fail(source, "'" + name + "' is not an action name");
    }
    if (!kv.second.IsSequence() || kv.second.size() == 0)
    {
      fail(source, "'" + name + "' must be a non-empty list of state labels");
    }
    for (std::size_t i = 0; i < kv.second.size(); ++i)
    {
      const std::string field = name + "[" + std::to_string(i) + "]";
      const YAML::Node item = kv.second[i];
      const std::string label = item.IsScalar() ? item.Scalar() : std::string();
      const int state = paperStateSpace().fromLabel(label);
      if (state < 0)
      {
        fail(source, "'" + field + "' is not a state label: '" + label + "'");
      }
      if (w.correct_[static_cast<std::size_t>(state)] >= 0)
      {
        fail(source, "'" + field + "': state '" + label + "' is listed twice");
      }
      w.correct_[static_cast<std::size_t>(state)] = action;
    }
  }
  return w;
}

WatchedStates WatchedStates::load(const std::string& path)
{
  std::string text;
  const std::string problem = readTextFile(path, 1U << 20U, "watched-states", &text);
  if (!problem.empty())
  {
    fail(path, problem);
  }
  return fromYaml(text, path);
}

std::vector<int> WatchedStates::statesOf(int action) const
{
  std::vector<int> states;
  for (int s = 0; s < kNumStates; ++s)
  {
    if (correct_[static_cast<std::size_t>(s)] == action)
    {
      states.push_back(s);
    }
  }
  return states;
}

void WatchedTally::reset()
{
  visits_.fill(0);
  correct_.fill(0);
}

void WatchedTally::observe(const WatchedStates& watched, int state, const ActionValues& q)
{
  const int correct = watched.correctAction(state);
  if (correct < 0)
  {
    return;
  }
  ++visits_[static_cast<std::size_t>(correct)];
  for (int a = 0; a < kNumActions; ++a)
  {
    if (a != correct && !(q[static_cast<std::size_t>(correct)] > q[static_cast<std::size_t>(a)]))
    {
      return;
    }
  }
  ++correct_[static_cast<std::size_t>(correct)];
}

double WatchedTally::ratio(int action) const
{
  const unsigned v = visits_[static_cast<std::size_t>(action)];
  return v == 0 ? std::numeric_limits<double>::quiet_NaN()
                : static_cast<double>(correct_[static_cast<std::size_t>(action)]) / v;
}

}  // namespace wallfollow_rl

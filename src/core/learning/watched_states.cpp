#include "wallfollow_rl/watched_states.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
YamlReader reader(const std::string& source)
{
  return YamlReader(source, "watched-states", "watched-states file '" + source + "': ", 1U << 20U);
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& field,
                       const std::string& what)
{
  reader(source).fail(at, field, what);
}
}  // namespace

WatchedStates WatchedStates::fromYaml(const std::string& text, const std::string& source)
{
  const YAML::Node root = reader(source).parse(text);
  if (!root.IsMap() || root.size() == 0)
  {
    fail(source, root, "", "the top level must be a map from action name to a list of state labels");
  }
  YamlMap m(reader(source), root);
  WatchedStates w;
  for (const std::string& name : actionNames())
  {
    const YAML::Node list = m.node(name);
    if (!list.IsDefined())
    {
      continue;
    }
    if (!list.IsSequence() || list.size() == 0)
    {
      m.fail(name, "must be a non-empty list of state labels");
    }
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const std::string field = name + "[" + std::to_string(i) + "]";
      const YAML::Node item = list[i];
      const std::string label = item.IsScalar() ? item.Scalar() : std::string();
      const int state = paperStateSpace().fromLabel(label);
      if (state < 0)
      {
        fail(source, item, field, "'" + field + "' is not a state label: '" + label + "'");
      }
      if (w.correct_[static_cast<std::size_t>(state)] >= 0)
      {
        fail(source, item, field, "'" + field + "': state '" + label + "' is listed twice");
      }
      w.correct_[static_cast<std::size_t>(state)] = actionFromName(name);
    }
  }
  // Its keys are the action names: anything else is an unknown key.
  m.finish("an action name: hard_left, slight_left, straight, slight_right or hard_right");
  return w;
}

WatchedStates WatchedStates::load(const std::string& path)
{
  return fromYaml(reader(path).readText(), path);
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

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

#include "config_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include <sstream>

namespace wallfollow_rl
{
namespace
{
// Presets as files (loadYamlFile) and as text or parameter trees: their errors read
// "learner configuration 'SOURCE': [line N: ]what" (parameter trees have no lines).
YamlReader reader(const std::string& source)
{
  return YamlReader(source, "preset", "learner configuration '" + source + "': ", 1U << 20U);
}

// Reads the settings of config_fields.hpp from a map; an absent key keeps the value it has.
class ConfigReadVisit
{
public:
  explicit ConfigReadVisit(YamlMap map) : map_(std::move(map))
  {
  }
  void number(const std::string& key, double& v)
  {
    v = map_.number(key, v);
  }
  void integer(const std::string& key, int& v)
  {
    v = static_cast<int>(map_.integer(key, v, Range::between(-1e6, 1e6)));
  }
  void boolean(const std::string& key, bool& v)
  {
    v = map_.boolean(key, v);
  }
  void seed(const std::string& key, std::uint64_t& v)
  {
    v = static_cast<std::uint64_t>(map_.integer(key, static_cast<long long>(v), Range::atLeast(0)));
  }
  void list(const std::string& key, std::vector<double>& v, std::size_t min_size)
  {
    v = map_.numberList(key, 0, v, Range::any(), min_size);
  }
  template <std::size_t N>
  void array(const std::string& key, std::array<double, N>& v)
  {
    const std::vector<double> got = map_.numberList(key, N, std::vector<double>(v.begin(), v.end()));
    std::copy(got.begin(), got.end(), v.begin());
  }
  void sector(const std::string& key, Sector& s)
  {
    const std::vector<double> got = map_.numberList(key, 2, { s.from_deg, s.to_deg });
    s = Sector{ got[0], got[1] };
  }
  template <typename T>
  void choice(const std::string& key, T& v, const std::vector<std::pair<std::string, T>>& options)
  {
    v = map_.choice(key, options, v);
  }
  template <typename Body>
  void section(const std::string& key, Body body)
  {
    ConfigReadVisit sub(map_.subMap(key));
    body(sub);
    sub.map_.finish();
  }
  YamlMap& map()
  {
    return map_;
  }

private:
  YamlMap map_;
};

// training.randomise: {latency: [MIN, MAX], dropout: [MIN, MAX], scan_rate: [MIN, MAX], accel_limits: P}.
SimRandomisation randomisationFrom(YamlMap m)
{
  SimRandomisation r;
  if (m.has("accel_limits"))
  {
    r.accel_limits = m.number("accel_limits");
  }
  for (const auto& [key, range] : { std::make_pair("latency", &r.latency), std::make_pair("dropout", &r.dropout),
                                    std::make_pair("scan_rate", &r.scan_rate) })
  {
    if (!m.has(key))
    {
      m.node(key);
      continue;
    }
    const std::vector<double> v = m.numberList(key, 2);
    if (!(v[0] <= v[1]))
    {
      m.fail(key, "needs MIN <= MAX");
    }
    *range = ValueRange{ v[0], v[1] };
  }
  m.finish("latency, dropout, scan_rate, accel_limits");
  const std::string problem = r.problem();
  if (!problem.empty())
  {
    m.reader().fail(m.node(), "training.randomise", "'training.randomise': " + problem);
  }
  return r;
}

// training.conditions: {latency: S, accel_limits: BOOL, dropout: P, scan_rate: HZ}, each optional.
FixedConditions conditionsFrom(YamlMap m)
{
  FixedConditions c;
  if (m.has("latency"))
  {
    c.latency = m.number("latency", Range::between(0.0, kMaxLatency));
  }
  if (m.has("accel_limits"))
  {
    c.accel_limits = m.boolean("accel_limits");
  }
  if (m.has("dropout"))
  {
    c.dropout = m.number("dropout", Range::between(0.0, 1.0));
  }
  if (m.has("scan_rate"))
  {
    c.scan_rate = m.number("scan_rate", Range::aboveUpTo(0.0, kMaxScanRate));
  }
  m.finish("latency, accel_limits, dropout, scan_rate");
  return c;
}

// root["a"]["b"] for "a/b" (a strategy named "my_pkg/td_zero" has a nested parameter namespace);
// an undefined node when any part is missing.
YAML::Node lookupPath(const YAML::Node& node, const std::string& path)
{
  if (!node || !node.IsMap())
  {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  const std::size_t slash = path.find('/');
  const YAML::Node child = node[path.substr(0, slash)];
  return slash == std::string::npos ? child : lookupPath(child, path.substr(slash + 1));
}
}  // namespace

const char* decisionModeName(DecisionMode mode)
{
  return mode == DecisionMode::kEveryStep ? "every_step" : "on_state_change";
}

const char* discountModeName(DiscountMode mode)
{
  return mode == DiscountMode::kPerScan ? "per_scan" : "per_decision";
}

TrainingRecipe trainingRecipeFrom(YamlMap training)
{
  TrainingRecipe r;
  r.episodes = static_cast<int>(training.integer("episodes", r.episodes, Range::atLeast(1)));
  r.select_every = static_cast<int>(training.integer("select_every", r.select_every, Range::atLeast(0)));
  r.select_margin = training.number("select_margin", r.select_margin, Range::between(0.0, 1.0));
  for (std::string* value : { &r.world, &r.select_worlds })
  {
    const std::string key = value == &r.world ? "world" : "select_worlds";
    *value = training.string(key, *value);
    // A table's recipe may name none: the tool's default was trained on.
    if (training.has(key) && value->empty() && !training.isComplete())
    {
      training.fail(key, "must be a world name, path or list");
    }
  }
  if (training.has("randomise"))
  {
    r.randomise = randomisationFrom(training.subMap("randomise"));
  }
  else
  {
    training.node("randomise");
  }
  // Optional in a table too: one trained with none held stores none (and reads as it was written).
  if (training.has("conditions"))
  {
    r.conditions = conditionsFrom(training.subMap("conditions"));
  }
  if (training.has("select_robust_to"))
  {
    YamlMap robust = training.subMap("select_robust_to");
    if (robust.has("scan_rate"))
    {
      robust.fail("scan_rate", "is not a condition the selection can judge under (latency, accel_limits, dropout)");
    }
    r.select_robust_to = conditionsFrom(robust);
  }
  training.finish("episodes, select_every, select_margin, world, select_worlds, randomise, conditions, "
                  "select_robust_to");
  return r;
}

TrainingRecipe trainingRecipeFromYaml(const YAML::Node& root, const std::string& source)
{
  if (!root || !root.IsMap())
  {
    return TrainingRecipe();
  }
  return trainingRecipeFrom(YamlMap(reader(source), root).subMap("training"));
}

AgentConfig agentConfigFrom(YamlMap top, const std::set<std::string>& also_allowed)
{
  AgentConfig c;
  ConfigReadVisit visit(std::move(top));
  visitAgentConfig(visit, c);
  YamlMap& m = visit.map();
  const std::string speeds = actionSpeedProblem(c.action);
  if (!speeds.empty())
  {
    const bool linear = speeds.rfind("'linear_speed'", 0) == 0;
    const std::string key = linear ? "linear_speed" : speeds.substr(1, speeds.find('\'', 1) - 1);
    if (linear)
    {
      m.reader().fail(m.node()["linear_speed"], key, speeds);
    }
    m.reader().fail(m.node()["actions"][key.substr(key.find('.') + 1)], key, speeds);
  }
  // `training` is the recipe (trainingRecipeFromYaml); a strategy's section comes in `also_allowed`.
  m.node("training");
  for (const std::string& key : also_allowed)
  {
    m.node(key);
  }
  // A misspelt section (`rewards:`) would otherwise leave every value in it at its default.
  m.finish("a setting, or a section state, actions, reward, exploration, episode, training or an update "
           "strategy's name");
  return c;
}

AgentConfig agentConfigFromYaml(const YAML::Node& root, const std::string& source,
                                const std::set<std::string>& also_allowed)
{
  return agentConfigFrom(YamlMap(reader(source), root), also_allowed);
}

std::set<std::string> strategySectionNames(const std::vector<std::string>& names)
{
  std::set<std::string> sections;
  for (const std::string& name : names)
  {
    sections.insert(name.substr(0, name.find('/')));
  }
  return sections;
}

std::map<std::string, double> strategyExtraFromYaml(const YAML::Node& root, const std::string& algorithm,
                                                    const std::string& source)
{
  std::map<std::string, double> extra;
  const YAML::Node section = lookupPath(root, algorithm);
  if (!section || section.IsNull() || (section.IsMap() && section.size() == 0))
  {
    return extra;
  }
  if (!section.IsMap())
  {
    reader(source).fail(section, algorithm, "'" + algorithm + "' must be a map of the strategy's parameters");
  }
  YamlMap m(reader(source), section, algorithm);
  for (const std::string& key : m.keys())
  {
    // A strategy's parameter is a number or a switch (true 1, false 0); the strategy says which it reads.
    bool on = false;
    const YAML::Node n = m.node(key);
    extra[key] = n.IsScalar() && YAML::convert<bool>::decode(n, on) ? (on ? 1.0 : 0.0) : m.number(key);
  }
  return extra;
}

namespace
{
// A preset is data: a tag such as ROS's `!radians` / `!degrees` (which `rosparam load` evaluates as
// Python) means nothing here, and yaml-cpp would silently read the bare number.
void rejectTags(const YAML::Node& node, const std::string& path)
{
  const std::string& tag = node.Tag();
  if (tag.size() > 1 && tag[0] == '!')
  {
    reader(path).fail(
        node, "",
        "the tag " + tag + " is not supported (write the plain value, angles in degrees where the key says so)");
  }
  if (node.IsMap())
  {
    for (const auto& kv : node)
    {
      rejectTags(kv.first, path);
      rejectTags(kv.second, path);
    }
  }
  else if (node.IsSequence())
  {
    for (const auto& item : node)
    {
      rejectTags(item, path);
    }
  }
}
}  // namespace

void overlayYaml(YAML::Node base, const YAML::Node& overlay)
{
  if (!overlay.IsMap())
  {
    return;
  }
  for (const auto& kv : overlay)
  {
    const std::string key = kv.first.as<std::string>();
    YAML::Node target = base[key];
    if (target.IsMap() && kv.second.IsMap())
    {
      overlayYaml(target, kv.second);
    }
    else
    {
      base[key] = kv.second;
    }
  }
}

YAML::Node loadYamlFile(const std::string& path)
{
  const YAML::Node root = reader(path).load();
  rejectTags(root, path);
  return root;
}

}  // namespace wallfollow_rl

namespace wallfollow_rl
{

void applyYamlOverride(YAML::Node root, const std::string& assignment)
{
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
  {
    throw std::invalid_argument("--set expects KEY=VALUE, got '" + assignment + "'");
  }
  std::vector<std::string> keys;
  const std::string key_path = assignment.substr(0, eq);
  std::stringstream path(key_path);
  for (std::string k; std::getline(path, k, '.');)
  {
    keys.push_back(k);
  }
  if (key_path.back() == '.' || std::find(keys.begin(), keys.end(), std::string()) != keys.end())
  {
    // ".gamma" or "a..b" would set a key named "" that nothing reads.
    throw std::invalid_argument("--set '" + assignment + "': the key '" + key_path + "' has an empty part");
  }
  // Each map is entered through a copy of the handle, which still refers to the same tree.
  std::vector<YAML::Node> chain{ root };
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
  {
    chain.push_back(chain.back()[keys[i]]);
  }
  chain.back()[keys.back()] = YAML::Load(assignment.substr(eq + 1));
}

}  // namespace wallfollow_rl

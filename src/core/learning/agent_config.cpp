#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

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

[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& field,
                       const std::string& what)
{
  reader(source).fail(at, field, what);
}

// The value of `node` among the named options, in the order given; anything else is an error
// that lists them ("'decision' must be every_step or on_state_change, got 'x'").
template <typename T>
T choice(const YAML::Node& node, const std::string& key, const std::vector<std::pair<std::string, T>>& options,
         const std::string& source)
{
  const std::string value = node.IsScalar() ? node.Scalar() : std::string();
  std::string names;
  for (std::size_t i = 0; i < options.size(); ++i)
  {
    if (options[i].first == value)
    {
      return options[i].second;
    }
    names += (i == 0 ? "" : (i + 1 == options.size() ? " or " : ", ")) + options[i].first;
  }
  fail(source, node, key, "'" + key + "' must be " + names + ", got '" + value + "'");
}

double number(const YAML::Node& n, const std::string& field, const std::string& source)
{
  if (!n.IsScalar())
  {
    fail(source, n, field, "'" + field + "' must be a number");
  }
  try
  {
    return n.as<double>();
  }
  catch (const YAML::Exception&)
  {
    bool b = false;
    if (YAML::convert<bool>::decode(n, b))
    {
      return b ? 1.0 : 0.0;
    }
    fail(source, n, field, "'" + field + "' must be a number, got '" + n.Scalar() + "'");
  }
}

bool boolean(const YAML::Node& n, const std::string& field, const std::string& source)
{
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
  {
    fail(source, n, field, "'" + field + "' must be true or false");
  }
  return b;
}

// Reads the keys of one section map into doubles, rejecting unknown keys.
class Section
{
public:
  Section(const YAML::Node& root, const std::string& name, const std::string& source)
    : node_(root[name]), name_(name), source_(source)
  {
    if (node_ && !node_.IsMap())
    {
      fail(source_, node_, name_, "'" + name_ + "' must be a map");
    }
  }
  void read(const std::string& key, double& value)
  {
    known_.insert(key);
    if (node_ && node_[key])
    {
      value = number(node_[key], name_ + "." + key, source_);
    }
  }
  void readInt(const std::string& key, int& value)
  {
    double v = value;
    read(key, v);
    if (v != std::floor(v) || std::abs(v) > 1e6)
    {
      fail(source_, node_ ? node_[key] : node_, name_ + "." + key, "'" + name_ + "." + key + "' must be an integer");
    }
    value = static_cast<int>(v);
  }
  void readBool(const std::string& key, bool& value)
  {
    known_.insert(key);
    if (node_ && node_[key])
    {
      value = boolean(node_[key], name_ + "." + key, source_);
    }
  }
  template <std::size_t N>
  void readList(const std::string& key, std::array<double, N>& values)
  {
    known_.insert(key);
    if (!node_ || !node_[key])
    {
      return;
    }
    const YAML::Node list = node_[key];
    const std::string field = name_ + "." + key;
    if (!list.IsSequence() || list.size() != N)
    {
      fail(source_, list, field, "'" + field + "' must be a list of " + std::to_string(N) + " numbers");
    }
    for (std::size_t i = 0; i < N; ++i)
    {
      values[i] = number(list[i], field + "[" + std::to_string(i) + "]", source_);
    }
  }
  // A list of any length of at least `min_size`.
  void readVector(const std::string& key, std::vector<double>& values, std::size_t min_size)
  {
    known_.insert(key);
    if (!node_ || !node_[key])
    {
      return;
    }
    const YAML::Node list = node_[key];
    const std::string field = name_ + "." + key;
    if (!list.IsSequence() || list.size() < min_size)
    {
      fail(source_, list, field, "'" + field + "' must be a list of at least " + std::to_string(min_size) + " numbers");
    }
    values.assign(list.size(), 0.0);
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      values[i] = number(list[i], field + "[" + std::to_string(i) + "]", source_);
    }
  }
  void readSector(const std::string& key, Sector& sector)
  {
    std::array<double, 2> v{ sector.from_deg, sector.to_deg };
    readList(key, v);
    sector = Sector{ v[0], v[1] };
  }
  void finish() const
  {
    if (!node_)
    {
      return;
    }
    for (const auto& kv : node_)
    {
      const std::string key = kv.first.as<std::string>();
      if (known_.count(key) == 0)
      {
        fail(source_, kv.first, name_ + "." + key, "unknown key '" + name_ + "." + key + "'");
      }
    }
  }

private:
  YAML::Node node_;
  std::string name_;
  std::string source_;
  std::set<std::string> known_;
};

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

namespace
{
// training.randomise: {latency: [MIN, MAX], dropout: [MIN, MAX], scan_rate: [MIN, MAX], accel_limits: P}.
SimRandomisation randomisationFromYaml(const YAML::Node& node, const std::string& source)
{
  SimRandomisation r;
  if (!node.IsMap())
    fail(source, node, "training.randomise", "'training.randomise' must be a map (latency, dropout, scan_rate, accel_limits)");
  for (const auto& kv : node)
  {
    const std::string key = kv.first.as<std::string>();
    const std::string field = "training.randomise." + key;
    if (key == "accel_limits")
    {
      r.accel_limits = number(kv.second, field, source);
      continue;
    }
    std::optional<ValueRange>* range = key == "latency" ? &r.latency
                                       : key == "dropout" ? &r.dropout
                                       : key == "scan_rate" ? &r.scan_rate : nullptr;
    if (range == nullptr)
      fail(source, kv.first, field, "unknown key '" + field + "' (latency, dropout, scan_rate, accel_limits)");
    if (!kv.second.IsSequence() || kv.second.size() != 2)
      fail(source, kv.second, field, "'" + field + "' must be a list [MIN, MAX]");
    const ValueRange value{ number(kv.second[0], field + "[0]", source), number(kv.second[1], field + "[1]", source) };
    if (!(value.min <= value.max))
      fail(source, kv.second, field, "'" + field + "' needs MIN <= MAX");
    *range = value;
  }
  const std::string problem = r.problem();
  if (!problem.empty())
    fail(source, node, "training.randomise", "'training.randomise': " + problem);
  return r;
}
}  // namespace

TrainingRecipe trainingRecipeFromYaml(const YAML::Node& root, const std::string& source)
{
  TrainingRecipe r;
  if (!root || !root.IsMap() || !root["training"])
  {
    return r;
  }
  const YAML::Node training = root["training"];
  if (!training.IsMap())
  {
    fail(source, training, "training", "'training' must be a map (episodes, select_every, select_margin)");
  }
  auto integer = [&source](const YAML::Node& n, const std::string& field, int least) {
    const double v = number(n, field, source);
    if (!(v >= least) || v != std::floor(v) || v > 1e9)
    {
      fail(source, n, field, "'" + field + "' must be an integer >= " + std::to_string(least));
    }
    return static_cast<int>(v);
  };
  for (const auto& kv : training)
  {
    const std::string key = kv.first.as<std::string>();
    if (key == "episodes")
    {
      r.episodes = integer(kv.second, "training.episodes", 1);
    }
    else if (key == "select_every")
    {
      r.select_every = integer(kv.second, "training.select_every", 0);
    }
    else if (key == "select_margin")
    {
      r.select_margin = number(kv.second, "training.select_margin", source);
      if (!(r.select_margin >= 0.0 && r.select_margin <= 1.0))
      {
        fail(source, kv.second, "training.select_margin", "'training.select_margin' must be between 0 and 1");
      }
    }
    else if (key == "world" || key == "select_worlds")
    {
      if (!kv.second.IsScalar() || kv.second.as<std::string>().empty())
        fail(source, kv.second, "training." + key, "'training." + key + "' must be a world name, path or list");
      (key == "world" ? r.world : r.select_worlds) = kv.second.as<std::string>();
    }
    else if (key == "randomise")
    {
      r.randomise = randomisationFromYaml(kv.second, source);
    }
    else
    {
      fail(source, kv.first, "training." + key,
           "unknown key 'training." + key + "' (episodes, select_every, select_margin, world, select_worlds, randomise)");
    }
  }
  return r;
}

AgentConfig agentConfigFromYaml(const YAML::Node& root, const std::string& source,
                                const std::set<std::string>& also_allowed)
{
  AgentConfig c;
  if (!root || root.IsNull())
  {
    return c;
  }
  if (!root.IsMap())
  {
    fail(source, root, "", "the top level must be a map");
  }
  const std::set<std::string> scalars = { "decision", "discount", "alpha", "gamma", "linear_speed", "seed" };
  // `training` is the recipe (trainingRecipeFromYaml); a strategy's section comes in `also_allowed`.
  const std::set<std::string> sections = { "state", "reward", "exploration", "episode", "actions", "training" };
  for (const auto& kv : root)
  {
    const std::string key = kv.first.as<std::string>();
    if (scalars.count(key) == 0 && sections.count(key) == 0 && also_allowed.count(key) == 0)
    {
      // A misspelt section (`rewards:`) would otherwise leave every value in it at its default.
      fail(source, kv.first, key,
           "unknown key '" + key + "'" +
               (kv.second.IsMap() ? " (a section must be state, actions, reward, exploration, episode, training or "
                                    "an update strategy's name)"
                                  : std::string()));
    }
  }
  if (root["decision"])
  {
    c.decision = choice<DecisionMode>(
        root["decision"], "decision",
        { { "every_step", DecisionMode::kEveryStep }, { "on_state_change", DecisionMode::kOnStateChange } }, source);
  }
  if (root["discount"])
  {
    c.discount = choice<DiscountMode>(
        root["discount"], "discount",
        { { "per_scan", DiscountMode::kPerScan }, { "per_decision", DiscountMode::kPerDecision } }, source);
  }
  if (root["alpha"])
  {
    c.strategy.alpha = number(root["alpha"], "alpha", source);
  }
  if (root["gamma"])
  {
    c.strategy.gamma = number(root["gamma"], "gamma", source);
  }
  if (root["linear_speed"])
  {
    c.action.linear_speed = number(root["linear_speed"], "linear_speed", source);
  }
  if (root["seed"])
  {
    const double seed = number(root["seed"], "seed", source);
    if (seed < 0.0 || seed != static_cast<double>(static_cast<std::uint64_t>(seed)))
    {
      fail(source, root["seed"], "seed", "'seed' must be a non-negative integer");
    }
    c.seed = static_cast<std::uint64_t>(seed);
  }

  Section state(root, "state", source);
  state.readSector("right_sector", c.state.right);
  state.readSector("front_sector", c.state.front);
  state.readSector("diag_sector", c.state.diag);
  state.readSector("left_sector", c.state.left);
  state.readVector("right_bounds", c.state.right_bounds, 1);
  state.readVector("right_bounds_front_close", c.state.right_bounds_front_close, 0);
  state.readList("front_bounds", c.state.front_bounds);
  state.read("front_width", c.state.front_width);
  state.read("diag_bound", c.state.diag_bound);
  state.read("left_bound", c.state.left_bound);
  state.readVector("heading_bounds", c.state.heading_bounds, 0);
  state.readSector("heading_sector", c.state.heading_sector);
  state.read("heading_max_range", c.state.heading_max_range);
  state.readInt("heading_min_points", c.state.heading_min_points);
  state.read("heading_fit_radius", c.state.heading_fit_radius);
  state.readBool("heading_when_front_close", c.state.heading_when_front_close);
  state.readBool("previous_action", c.state.previous_action);
  state.finish();

  Section actions(root, "actions", source);
  for (int a = 0; a < kNumActions; ++a)
  {
    actions.read(actionName(a), c.action.angular[static_cast<std::size_t>(a)]);
  }
  actions.finish();
  const std::string speeds = actionSpeedProblem(c.action);
  if (!speeds.empty())
  {
    const bool linear = speeds.rfind("'linear_speed'", 0) == 0;
    const std::string key = linear ? "linear_speed" : speeds.substr(1, speeds.find('\'', 1) - 1);
    const YAML::Node at = linear ? root["linear_speed"] : root["actions"][key.substr(key.find('.') + 1)];
    fail(source, at, key, speeds);
  }

  Section reward(root, "reward", source);
  RewardConfig& r = c.reward;
  reward.read("desired_distance", r.desired_distance);
  reward.read("band", r.band);
  reward.read("in_band_reward", r.in_band_reward);
  reward.read("sine_amplitude", r.sine_amplitude);
  reward.read("sine_offset", r.sine_offset);
  reward.read("sine_divisor", r.sine_divisor);
  reward.read("front_weight", r.front_weight);
  reward.readBool("mirror_close", r.mirror_close);
  reward.readBool("graded", r.graded);
  reward.read("clearance", r.clearance);
  reward.read("clearance_weight", r.clearance_weight);
  reward.read("hard_turn_weight", r.hard_turn_weight);
  reward.read("collision_reward", r.collision_reward);
  reward.finish();

  Section exploration(root, "exploration", source);
  exploration.read("epsilon_start", c.exploration.epsilon_start);
  exploration.read("epsilon_end", c.exploration.epsilon_end);
  exploration.read("temperature", c.exploration.temperature);
  exploration.finish();

  Section episode(root, "episode", source);
  episode.readBool("end_on_collision", c.episode.end_on_collision);
  episode.read("stuck_time", c.episode.stuck_time);
  episode.read("time_limit", c.episode.time_limit);
  episode.read("good_band", c.episode.good_band);
  episode.finish();
  return c;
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
    fail(source, section, algorithm, "'" + algorithm + "' must be a map of the strategy's parameters");
  }
  for (const auto& kv : section)
  {
    const std::string key = kv.first.as<std::string>();
    extra[key] = number(kv.second, algorithm + "." + key, source);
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

std::map<std::string, std::string> describeAgentConfig(const AgentConfig& c)
{
  std::map<std::string, std::string> m;
  const auto list = [](const double* v, std::size_t n) {
    std::string s = "[";
    for (std::size_t i = 0; i < n; ++i)
    {
      s += (i ? ", " : "") + formatDouble(v[i]);
    }
    return s + "]";
  };
  const auto sector = [&](const Sector& s) {
    const double v[2] = { s.from_deg, s.to_deg };
    return list(v, 2);
  };
  m["decision"] = decisionModeName(c.decision);
  m["discount"] = discountModeName(c.discount);
  m["alpha"] = formatDouble(c.strategy.alpha);
  m["gamma"] = formatDouble(c.strategy.gamma);
  m["linear_speed"] = formatDouble(c.action.linear_speed);
  for (int a = 0; a < kNumActions; ++a)
  {
    // Only a changed speed, so that tables of the paper's actions keep their metadata.
    if (c.action.angular[static_cast<std::size_t>(a)] != ActionConfig().angular[static_cast<std::size_t>(a)])
    {
      m["actions." + actionName(a)] = formatDouble(c.action.angular[static_cast<std::size_t>(a)]);
    }
  }
  m["state.right_sector"] = sector(c.state.right);
  m["state.front_sector"] = sector(c.state.front);
  m["state.diag_sector"] = sector(c.state.diag);
  m["state.left_sector"] = sector(c.state.left);
  m["state.right_bounds"] = list(c.state.right_bounds.data(), c.state.right_bounds.size());
  if (!c.state.right_bounds_front_close.empty())
  {
    // Only when set, so that tables without it keep their metadata.
    m["state.right_bounds_front_close"] =
        list(c.state.right_bounds_front_close.data(), c.state.right_bounds_front_close.size());
  }
  m["state.front_bounds"] = list(c.state.front_bounds.data(), c.state.front_bounds.size());
  if (c.state.front_width > 0.0)
  {
    // Only when set, so that the tables trained before it keep their metadata.
    m["state.front_width"] = formatDouble(c.state.front_width);
  }
  m["state.diag_bound"] = formatDouble(c.state.diag_bound);
  m["state.left_bound"] = formatDouble(c.state.left_bound);
  if (!c.state.heading_bounds.empty())
  {
    // Only with a heading feature, so that tables without one keep their metadata.
    m["state.heading_bounds"] = list(c.state.heading_bounds.data(), c.state.heading_bounds.size());
    m["state.heading_sector"] = sector(c.state.heading_sector);
    m["state.heading_max_range"] = formatDouble(c.state.heading_max_range);
    m["state.heading_min_points"] = std::to_string(c.state.heading_min_points);
    m["state.heading_when_front_close"] = c.state.heading_when_front_close ? "true" : "false";
    if (c.state.heading_fit_radius > 0.0)
    {
      // Only when set, so that the heading tables trained before it keep their metadata.
      m["state.heading_fit_radius"] = formatDouble(c.state.heading_fit_radius);
    }
  }
  if (c.state.previous_action)
  {
    m["state.previous_action"] = "true";  // only when set, so that the tables before it keep their metadata
  }
  const RewardConfig& r = c.reward;
  m["reward.desired_distance"] = formatDouble(r.desired_distance);
  m["reward.band"] = formatDouble(r.band);
  m["reward.in_band_reward"] = formatDouble(r.in_band_reward);
  m["reward.sine_amplitude"] = formatDouble(r.sine_amplitude);
  m["reward.sine_offset"] = formatDouble(r.sine_offset);
  m["reward.sine_divisor"] = formatDouble(r.sine_divisor);
  m["reward.front_weight"] = formatDouble(r.front_weight);
  m["reward.mirror_close"] = r.mirror_close ? "true" : "false";
  if (r.graded || r.clearance > 0.0)
  {
    // Only when used, so that tables trained without them keep their metadata.
    m["reward.graded"] = r.graded ? "true" : "false";
    m["reward.clearance"] = formatDouble(r.clearance);
    m["reward.clearance_weight"] = formatDouble(r.clearance_weight);
  }
  m["reward.hard_turn_weight"] = formatDouble(r.hard_turn_weight);
  m["reward.collision_reward"] = formatDouble(r.collision_reward);
  m["exploration.epsilon_start"] = formatDouble(c.exploration.epsilon_start);
  m["exploration.epsilon_end"] = formatDouble(c.exploration.epsilon_end);
  m["exploration.temperature"] = formatDouble(c.exploration.temperature);
  m["episode.end_on_collision"] = c.episode.end_on_collision ? "true" : "false";
  m["episode.stuck_time"] = formatDouble(c.episode.stuck_time);
  m["episode.time_limit"] = formatDouble(c.episode.time_limit);
  m["episode.good_band"] = formatDouble(c.episode.good_band);
  for (const auto& kv : c.strategy.extra)
  {
    m["strategy." + kv.first] = formatDouble(kv.second);
  }
  return m;
}

}  // namespace wallfollow_rl

namespace wallfollow_rl
{

ActionConfig actionConfigFromMetadata(const std::map<std::string, std::string>& hyperparameters,
                                      const ActionConfig& fallback, const std::string& source)
{
  ActionConfig c = fallback;
  c.angular = ActionConfig().angular;  // absent keys: the paper's speeds (only changed ones are stored)
  for (int a = 0; a < kNumActions; ++a)
  {
    const auto it = hyperparameters.find("actions." + actionName(a));
    if (it == hyperparameters.end())
    {
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v))
    {
      throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters.actions." + actionName(a) +
                        ": not a number: '" + it->second + "'");
    }
    c.angular[static_cast<std::size_t>(a)] = v;
  }
  // The table's linear speed rules where it is driven, as its turns do (stored by every table).
  const auto linear = hyperparameters.find("linear_speed");
  if (linear != hyperparameters.end())
  {
    char* end = nullptr;
    const double v = std::strtod(linear->second.c_str(), &end);
    if (linear->second.empty() || *end != '\0' || !std::isfinite(v))
    {
      throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters.linear_speed: not a number: '" +
                        linear->second + "'");
    }
    c.linear_speed = v;
  }
  const std::string problem = actionSpeedProblem(c);
  if (!problem.empty())
  {
    throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters: " + problem);
  }
  return c;
}

StateConfig stateConfigFromMetadata(const std::map<std::string, std::string>& hyperparameters,
                                    const StateConfig& fallback, const std::string& source)
{
  AgentConfig base;
  // A table that stores no state key at all (the hand-written one) has the paper's 60 states, not
  // the sectors and bins of the preset that loads it (the default preset's front bounds differ).
  const bool stores_state = std::any_of(hyperparameters.begin(), hyperparameters.end(),
                                        [](const auto& kv) { return kv.first.rfind("state.", 0) == 0; });
  base.state = stores_state ? fallback : StateConfig();
  if (hyperparameters.count("state.heading_bounds") == 0)
  {
    // Heading keys are written only for a table with a heading: their absence means none, not
    // the fallback's (a hand-written table stores no state keys at all and has the 60 states).
    base.state.heading_bounds.clear();
  }
  if (hyperparameters.count("state.right_bounds_front_close") == 0)
  {
    base.state.right_bounds_front_close.clear();  // written only when set: absent means none
  }
  if (hyperparameters.count("state.front_width") == 0)
  {
    base.state.front_width = 0.0;  // written only when set: absent means the sector's minimum
  }
  if (hyperparameters.count("state.previous_action") == 0)
  {
    base.state.previous_action = false;  // written only when set: absent means none
  }
  if (hyperparameters.count("state.heading_fit_radius") == 0)
  {
    base.state.heading_fit_radius = 0.0;  // written only when set: absent means the line fit
  }
  std::map<std::string, std::string> merged = describeAgentConfig(base);
  for (const auto& kv : hyperparameters)
  {
    if (kv.first.rfind("state.", 0) == 0)
    {
      merged[kv.first] = kv.second;
    }
  }
  YAML::Node root;
  for (const auto& kv : merged)
  {
    if (kv.first.rfind("state.", 0) != 0)
    {
      continue;
    }
    try
    {
      root["state"][kv.first.substr(6)] = YAML::Load(kv.second);
    }
    catch (const YAML::Exception& e)
    {
      throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters." + kv.first + ": not YAML: '" +
                        kv.second + "'");
    }
  }
  return agentConfigFromYaml(root, source + " (metadata.hyperparameters)").state;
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

std::vector<std::string> tableConflicts(const std::map<std::string, std::string>& stored, const AgentConfig& requested,
                                        const std::map<std::string, std::string>& strategy_described, TableUse use,
                                        const std::string& source)
{
  AgentConfig table = requested;
  table.state = stateConfigFromMetadata(stored, requested.state, source);
  table.action = actionConfigFromMetadata(stored, requested.action, source);
  try
  {
    StateSpace check(table.state);
  }
  catch (const std::invalid_argument& e)
  {
    throw ConfigError("Q-table file '" + source + "': the stored state space is invalid: " + e.what());
  }
  std::map<std::string, std::string> want = describeAgentConfig(requested);
  for (const auto& kv : strategy_described)
  {
    want[kv.first] = kv.second;
  }
  std::map<std::string, std::string> have = use == TableUse::kResume ? stored : describeAgentConfig(table);
  if (use == TableUse::kStart)
  {
    const auto defines_the_table = [](const std::string& key) {
      return key.rfind("state.", 0) == 0 || key.rfind("actions.", 0) == 0 || key == "linear_speed";
    };
    for (auto* m : { &have, &want })
    {
      for (auto it = m->begin(); it != m->end();)
      {
        it = defines_the_table(it->first) ? std::next(it) : m->erase(it);
      }
    }
  }
  std::set<std::string> keys;
  for (const auto* m : { &have, &want })
  {
    for (const auto& kv : *m)
    {
      keys.insert(kv.first);
    }
  }
  const auto value = [](const std::map<std::string, std::string>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string("none") : it->second;
  };
  std::vector<std::string> conflicts;
  for (const std::string& key : keys)
  {
    if (value(have, key) != value(want, key))
    {
      conflicts.push_back(key + ": the table has " + value(have, key) + ", this run asks for " + value(want, key));
    }
  }
  return conflicts;
}

void checkTableFits(const std::map<std::string, std::string>& stored, const AgentConfig& requested,
                    const std::map<std::string, std::string>& strategy_described, TableUse use,
                    const std::string& source)
{
  const std::vector<std::string> conflicts = tableConflicts(stored, requested, strategy_described, use, source);
  if (conflicts.empty())
  {
    return;
  }
  std::string what = "Q-table file '" + source + "': " +
                     (use == TableUse::kResume
                          ? std::string("the checkpoint was trained with other settings than this run's; resume "
                                        "with the preset and parameters it was started with, or train afresh:")
                          : std::string("the table was trained with another state space or other actions than this "
                                        "run's; use the preset it was trained with:"));
  for (const std::string& c : conflicts)
  {
    what += "\n  " + c;
  }
  throw std::runtime_error(what);
}

}  // namespace wallfollow_rl

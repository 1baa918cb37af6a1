// A table's configuration: written from the config (format 2's `config` map), read back and
// flattened to compare a table with a run (q_table_file.hpp). Format 1: table_format_one.cpp.
#include <algorithm>
#include <cstdlib>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/turtlebot3_models.hpp"

#include "config_fields.hpp"
#include "table_config.hpp"

namespace wallfollow_rl
{
namespace
{
std::string listText(const double* v, std::size_t n)
{
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i)
  {
    s += (i ? ", " : "") + formatDouble(v[i]);
  }
  return s + "]";
}

// Flattens the settings of config_fields.hpp: "state.right_bounds" -> "[0.35, 0.45]".
class DescribeVisit
{
public:
  DescribeVisit(std::map<std::string, std::string>& out, std::string prefix) : out_(out), prefix_(std::move(prefix))
  {
  }
  void number(const std::string& key, double v)
  {
    out_[prefix_ + key] = formatDouble(v);
  }
  void integer(const std::string& key, int v)
  {
    out_[prefix_ + key] = std::to_string(v);
  }
  void seed(const std::string& key, std::uint64_t v)
  {
    out_[prefix_ + key] = std::to_string(v);
  }
  void boolean(const std::string& key, bool v)
  {
    out_[prefix_ + key] = v ? "true" : "false";
  }
  void list(const std::string& key, const std::vector<double>& v, std::size_t /*min_size*/)
  {
    out_[prefix_ + key] = listText(v.data(), v.size());
  }
  template <std::size_t N>
  void array(const std::string& key, const std::array<double, N>& v)
  {
    out_[prefix_ + key] = listText(v.data(), N);
  }
  void sector(const std::string& key, const Sector& s)
  {
    const double v[2] = { s.from_deg, s.to_deg };
    out_[prefix_ + key] = listText(v, 2);
  }
  template <typename V, typename T>
  void choice(const std::string& key, const V& v, const std::vector<std::pair<std::string, T>>& options)
  {
    for (const auto& option : options)
    {
      if (option.second == v)
      {
        out_[prefix_ + key] = option.first;
      }
    }
  }
  template <typename Body>
  void section(const std::string& key, Body body)
  {
    DescribeVisit sub(out_, prefix_ + key + ".");
    body(sub);
  }

private:
  std::map<std::string, std::string>& out_;
  std::string prefix_;
};

YAML::Node flowList(const double* v, std::size_t n)
{
  YAML::Node list(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < n; ++i)
  {
    list.push_back(formatDouble(v[i]));
  }
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

// Writes the settings of config_fields.hpp into a map, every one of them.
class WriteVisit
{
public:
  explicit WriteVisit(YAML::Node node) : node_(node)
  {
  }
  void number(const std::string& key, double v)
  {
    node_[key] = formatDouble(v);
  }
  void integer(const std::string& key, int v)
  {
    node_[key] = v;
  }
  void seed(const std::string& key, std::uint64_t v)
  {
    node_[key] = v;
  }
  void boolean(const std::string& key, bool v)
  {
    node_[key] = v;
  }
  void list(const std::string& key, const std::vector<double>& v, std::size_t /*min_size*/)
  {
    node_[key] = flowList(v.data(), v.size());
  }
  template <std::size_t N>
  void array(const std::string& key, const std::array<double, N>& v)
  {
    node_[key] = flowList(v.data(), N);
  }
  void sector(const std::string& key, const Sector& s)
  {
    const double v[2] = { s.from_deg, s.to_deg };
    node_[key] = flowList(v, 2);
  }
  template <typename V, typename T>
  void choice(const std::string& key, const V& v, const std::vector<std::pair<std::string, T>>& options)
  {
    DescribeVisit(names_, "").choice(key, v, options);
    node_[key] = names_[key];
  }
  template <typename Body>
  void section(const std::string& key, Body body)
  {
    YAML::Node sub(YAML::NodeType::Map);
    WriteVisit visit(sub);
    body(visit);
    node_[key] = sub;
  }

private:
  YAML::Node node_;
  std::map<std::string, std::string> names_;
};

}  // namespace

// The key of a strategy's section at the top level and the path below it ("my_pkg/td_zero").
std::vector<std::string> strategyPath(const std::string& algorithm)
{
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (std::size_t slash; (slash = algorithm.find('/', from)) != std::string::npos; from = slash + 1)
  {
    parts.push_back(algorithm.substr(from, slash - from));
  }
  parts.push_back(algorithm.substr(from));
  return parts;
}

void putStrategySection(YAML::Node& root, const std::string& algorithm, YAML::Node parameters)
{
  const std::vector<std::string> path = strategyPath(algorithm);
  for (auto it = path.rbegin(); it + 1 != path.rend(); ++it)
  {
    YAML::Node outer(YAML::NodeType::Map);
    outer[*it] = parameters;
    parameters = outer;
  }
  root[path.front()] = parameters;
}

YamlReader tableReader(const std::string& source)
{
  return YamlReader(source, "Q-table", "Q-table file '" + source + "': ", 64U << 20U);
}
std::map<std::string, std::string> describeAgentConfig(const AgentConfig& c)
{
  std::map<std::string, std::string> m;
  DescribeVisit visit(m, "");
  visitAgentConfig(visit, c);
  for (const auto& kv : c.strategy.extra)
  {
    m["strategy." + kv.first] = formatDouble(kv.second);
  }
  return m;
}

YAML::Node tableConfigToYaml(const TableConfig& config, const std::string& algorithm)
{
  YAML::Node root(YAML::NodeType::Map);
  WriteVisit visit(root);
  visitAgentConfig(visit, config.agent);
  YAML::Node training(YAML::NodeType::Map);
  const TrainingRecipe& r = config.recipe;
  training["episodes"] = r.episodes;
  training["select_every"] = r.select_every;
  training["select_margin"] = formatDouble(r.select_margin);
  training["world"] = r.world;
  training["select_worlds"] = r.select_worlds;
  YAML::Node randomise(YAML::NodeType::Map);  // the conditions drawn (as in a preset: none listed, none drawn)
  for (const auto& [key, range] : { std::make_pair("latency", &r.randomise.latency),
                                    std::make_pair("dropout", &r.randomise.dropout),
                                    std::make_pair("scan_rate", &r.randomise.scan_rate) })
  {
    if (*range)
    {
      const double v[2] = { (*range)->min, (*range)->max };
      randomise[key] = flowList(v, 2);
    }
  }
  if (r.randomise.accel_limits)
  {
    randomise["accel_limits"] = formatDouble(*r.randomise.accel_limits);
  }
  training["randomise"] = randomise;
  // The conditions held (as in a preset); only when some are, so a table trained with none held
  // reads as it did before they were recorded.
  // The same for the selection's second judge.
  for (const auto& [key, held] : { std::make_pair("conditions", &r.conditions),
                                   std::make_pair("select_robust_to", &r.select_robust_to) })
  {
    if (!held->any())
    {
      continue;
    }
    YAML::Node conditions(YAML::NodeType::Map);
    if (held->latency)
    {
      conditions["latency"] = formatDouble(*held->latency);
    }
    if (held->accel_limits)
    {
      conditions["accel_limits"] = *held->accel_limits;
    }
    if (held->dropout)
    {
      conditions["dropout"] = formatDouble(*held->dropout);
    }
    if (held->scan_rate)
    {
      conditions["scan_rate"] = formatDouble(*held->scan_rate);
    }
    training[key] = conditions;
  }
  root["training"] = training;
  root["scan_rate"] = formatDouble(config.scan_rate);
  root["model"] = config.model;
  // The strategy's parameters under its name, as a preset holds them.
  YAML::Node parameters(YAML::NodeType::Map);
  for (const auto& kv : config.agent.strategy.extra)
  {
    parameters[kv.first] = formatDouble(kv.second);
  }
  putStrategySection(root, algorithm, parameters);
  return root;
}

TableConfig tableConfigFrom(YamlMap config, const std::string& algorithm)
{
  config.complete();
  TableConfig t;
  t.recipe = trainingRecipeFrom(config.subMap("training"));
  t.scan_rate = config.number("scan_rate", Range::aboveUpTo(0.0, 1000.0));
  t.model = config.string("model");
  if (!findTurtleBot3Model(t.model))
  {
    config.fail("model", "must be a TurtleBot3 model, got '" + t.model + "'");
  }
  const std::string section = strategyPath(algorithm).front();
  config.subMap(section);  // its parameters are read below, every key a number
  t.agent = agentConfigFrom(config, { "training", "scan_rate", "model", section });
  t.agent.strategy.extra = strategyExtraFromYaml(config.node(), algorithm, config.reader().file());
  return t;
}

AgentConfig withStrategyParameters(AgentConfig agent, const std::string& algorithm,
                                   const std::map<std::string, std::string>& strategy_described)
{
  const std::string prefix = algorithm + ".";
  for (const auto& kv : strategy_described)
  {
    if (kv.first.rfind(prefix, 0) == 0)
    {
      agent.strategy.extra[kv.first.substr(prefix.size())] = std::strtod(kv.second.c_str(), nullptr);
    }
  }
  return agent;
}

StateSpace tableStateSpace(const QTableMetadata& metadata, const std::string& source)
{
  try
  {
    return StateSpace(metadata.config.agent.state);
  }
  catch (const std::exception& e)
  {
    throw QTableError(std::string("Q-table '") + source + "': its stored state space is invalid: " + e.what());
  }
}

std::vector<std::string> tableConflicts(const TableConfig& stored, const AgentConfig& requested, TableUse use,
                                        const std::string& source)
{
  try
  {
    StateSpace check(stored.agent.state);
  }
  catch (const std::invalid_argument& e)
  {
    throw ConfigError("Q-table file '" + source + "': the stored state space is invalid: " + e.what());
  }
  std::map<std::string, std::string> have = describeAgentConfig(stored.agent);
  std::map<std::string, std::string> want = describeAgentConfig(requested);
  const auto defines_the_table = [](const std::string& key) {
    return key.rfind("state.", 0) == 0 || key.rfind("actions.", 0) == 0 || key == "linear_speed";
  };
  std::set<std::string> keys;
  for (const auto* m : { &have, &want })
  {
    for (const auto& kv : *m)
    {
      // The seed is the run's to check (metadata.seed, with what to do: resume with the same seed).
      if ((use == TableUse::kResume && kv.first != "seed") || defines_the_table(kv.first))
      {
        keys.insert(kv.first);
      }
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

void checkTableFits(const TableConfig& stored, const AgentConfig& requested, TableUse use, const std::string& source)
{
  const std::vector<std::string> conflicts = tableConflicts(stored, requested, use, source);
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

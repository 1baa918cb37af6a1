#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "wallfollow_rl/q_table_file.hpp"

#include "wallfollow_rl/text_file.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

#include "table_config.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kFormat = "wallfollow_rl/q_table";

// Table files up to a few MB hold thousands of states; far larger is not a table.
constexpr std::size_t kMaxQTableBytes = 64U << 20U;

YamlReader reader(const std::string& source)
{
  return YamlReader(source, "Q-table", "Q-table file '" + source + "': ", kMaxQTableBytes);
}

// A row of five finite values at `n` (a list item or a map's value), named `field`.
ActionValues readRow(const YamlMap& at, const YAML::Node& n, const std::string& field)
{
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(kNumActions))
  {
    at.reader().problem(n, field, "must be a list of " + std::to_string(kNumActions) + " values");
  }
  ActionValues row{};
  for (std::size_t a = 0; a < row.size(); ++a)
  {
    row[a] = at.numberAt(n[a], field + "[" + std::to_string(a) + "]");
  }
  return row;
}

void emitRow(YAML::Emitter& out, const ActionValues& row)
{
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : row)
  {
    out << formatDouble(v);
  }
  out << YAML::EndSeq;
}

// Format 2: every key; format 1: algorithm and episodes_done, the rest optional, and the
// flattened hyperparameters migrated (migrateFormatOne).
QTableMetadata readMetadata(YamlMap m, int version)
{
  QTableMetadata md;
  md.format_version = version;
  const bool v2 = version >= 2;
  if (v2)
  {
    m.complete();
  }
  md.algorithm = m.string("algorithm");
  if (md.algorithm.empty())
  {
    m.fail("algorithm", "is empty");
  }
  md.episodes_done = static_cast<int>(m.integer("episodes_done", Range::atLeast(0)));
  md.episodes_total = static_cast<int>(m.integer("episodes_total", 0, Range::atLeast(0)));
  md.package_version = m.string("package_version", "");
  md.world = m.string("world", "");
  md.seed = static_cast<std::uint64_t>(m.integer("seed", 0, Range::atLeast(0)));
  md.sim_seed = static_cast<std::uint64_t>(m.integer("sim_seed", 0, Range::atLeast(0)));
  md.selection = m.string("selection", "");
  if (v2)
  {
    md.note = m.string("note");
  }
  else
  {
    std::map<std::string, std::string> hyperparameters;
    YamlMap h = m.subMap("hyperparameters");
    for (const std::string& key : h.keys())
    {
      hyperparameters[key] = h.string(key);
    }
    md.config = migrateFormatOne(hyperparameters, md.algorithm, m.reader().file());
    md.config.agent.seed = md.seed;  // format 1 kept the learner seed only here
  }
  m.finish();
  return md;
}

void readStates(YamlMap& root, const StateSpace& space, QTable& table)
{
  const int n = space.numStates();
  const YAML::Node states = root.node("states");
  if (!states.IsSequence() || states.size() != static_cast<std::size_t>(n))
  {
    root.fail("states", "must be a list of " + std::to_string(n) + " entries, got " +
                            (states.IsSequence() ? std::to_string(states.size()) : std::string("no list")) +
                            " (the state space of its configuration has " + std::to_string(n) + " states)");
  }
  table = QTable(n);
  for (int s = 0; s < n; ++s)
  {
    const YAML::Node e = states[static_cast<std::size_t>(s)];
    const std::string where = "states[" + std::to_string(s) + "]";
    if (!e.IsMap())
    {
      root.reader().notMap(e, where);
    }
    YamlMap entry(root.reader(), e, where);
    const long long index = entry.integer("index");
    if (index != s)
    {
      entry.fail("index", "is " + std::to_string(index) + ", expected " + std::to_string(s));
    }
    const std::string label = entry.string("label");
    if (label != space.label(s))
    {
      entry.fail("label", "is '" + label + "', expected '" + space.label(s) + "'");
    }
    table.row(s) = readRow(entry, entry.node("q"), entry.field("q"));
    entry.finish();
  }
}
}  // namespace

bool QTable::allFinite() const
{
  for (const ActionValues& r : rows_)
  {
    for (double v : r)
    {
      if (!std::isfinite(v))
      {
        return false;
      }
    }
  }
  return true;
}

std::string qTableToYaml(const QTableFile& file)
{
  if (!file.table.allFinite())
  {
    throw QTableError("Q-table holds non-finite values; refusing to write it");
  }
  const QTableMetadata& md = file.metadata;
  const StateSpace space = tableStateSpace(md, "the table to write");
  if (file.table.numStates() != space.numStates())
  {
    throw QTableError("Q-table has " + std::to_string(file.table.numStates()) + " rows but its state space has " +
                      std::to_string(space.numStates()) + " states; refusing to write it");
  }
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "format_version" << YAML::Value << kQTableFormatVersion;
  out << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "algorithm" << YAML::Value << md.algorithm;
  out << YAML::Key << "package_version" << YAML::Value << md.package_version;
  out << YAML::Key << "world" << YAML::Value << md.world;
  out << YAML::Key << "episodes_done" << YAML::Value << md.episodes_done;
  out << YAML::Key << "episodes_total" << YAML::Value << md.episodes_total;
  out << YAML::Key << "seed" << YAML::Value << md.seed;
  out << YAML::Key << "sim_seed" << YAML::Value << md.sim_seed;
  out << YAML::Key << "selection" << YAML::Value << md.selection;
  out << YAML::Key << "note" << YAML::Value << md.note;
  out << YAML::EndMap;
  out << YAML::Key << "config" << YAML::Value << tableConfigToYaml(md.config, md.algorithm);
  out << YAML::Key << "actions" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& name : actionNames())
  {
    out << name;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "states" << YAML::Value << YAML::BeginSeq;
  for (int s = 0; s < space.numStates(); ++s)
  {
    out << YAML::BeginMap << YAML::Key << "index" << YAML::Value << s;
    out << YAML::Key << "label" << YAML::Value << space.label(s);
    out << YAML::Key << "q" << YAML::Value;
    emitRow(out, file.table.row(s));
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!file.extra_tables.empty())
  {
    out << YAML::Key << "extra_tables" << YAML::Value << YAML::BeginMap;
    for (const auto& kv : file.extra_tables)
    {
      if (!kv.second.allFinite())
      {
        throw QTableError("extra table '" + kv.first + "' holds non-finite values; refusing to write it");
      }
      out << YAML::Key << kv.first << YAML::Value << YAML::BeginSeq;
      for (int s = 0; s < kv.second.numStates(); ++s)
      {
        emitRow(out, kv.second.row(s));
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

QTableFile qTableFromYaml(const std::string& text, const std::string& source)
{
  const YamlReader yaml = reader(source);
  const YAML::Node parsed = yaml.parse(text);
  if (!parsed.IsMap())
  {
    yaml.notMap(parsed, "");
  }
  YamlMap root(yaml, parsed);
  if (root.string("format") != kFormat)
  {
    root.fail("format", std::string("must be '") + kFormat + "'");
  }
  const int version = static_cast<int>(root.integer("format_version"));
  if (version != 1 && version != kQTableFormatVersion)
  {
    root.fail("format_version", "must be 1 or " + std::to_string(kQTableFormatVersion) + ", got " +
                                    std::to_string(version));
  }
  QTableFile file;
  if (!root.has("metadata"))
  {
    yaml.missing(parsed, "metadata");
  }
  file.metadata = readMetadata(root.subMap("metadata"), version);
  if (version >= 2)
  {
    if (!root.has("config"))
    {
      yaml.missing(parsed, "config");
    }
    file.metadata.config = tableConfigFrom(root.subMap("config"), file.metadata.algorithm);
  }
  else if (root.has("config"))
  {
    root.fail("config", "is no key of a format-1 table (its settings are metadata.hyperparameters)");
  }
  const YAML::Node actions = root.node("actions");
  if (!actions.IsSequence() || actions.size() != static_cast<std::size_t>(kNumActions))
  {
    root.fail("actions", "must list the " + std::to_string(kNumActions) + " action names");
  }
  for (int a = 0; a < kNumActions; ++a)
  {
    const YAML::Node item = actions[static_cast<std::size_t>(a)];
    const std::string field = "actions[" + std::to_string(a) + "]";
    const std::string name = item.IsScalar() ? item.Scalar() : std::string();
    if (name != actionName(a))
    {
      yaml.problem(item, field, "is '" + name + "', expected '" + actionName(a) + "'");
    }
  }
  const StateSpace space = tableStateSpace(file.metadata, source);
  readStates(root, space, file.table);
  YamlMap extra = root.subMap("extra_tables");
  for (const std::string& name : extra.keys())
  {
    const YAML::Node rows = extra.node(name);
    const int n = space.numStates();
    if (!rows.IsSequence() || rows.size() != static_cast<std::size_t>(n))
    {
      extra.fail(name, "must be a list of " + std::to_string(n) + " rows");
    }
    QTable t(n);
    for (int s = 0; s < n; ++s)
    {
      t.row(s) = readRow(extra, rows[static_cast<std::size_t>(s)], extra.field(name) + "[" + std::to_string(s) + "]");
    }
    file.extra_tables[name] = t;
  }
  root.finish();
  return file;
}

void saveQTable(const std::string& path, const QTableFile& file)
{
  std::string text;
  try
  {
    text = qTableToYaml(file);
  }
  catch (const QTableError& e)
  {
    throw QTableError("Q-table file '" + path + "': " + e.what());
  }
  writeFileAtomically(path, text);
}

QTableFile loadQTable(const std::string& path)
{
  return qTableFromYaml(reader(path).readText(), path);
}

}  // namespace wallfollow_rl

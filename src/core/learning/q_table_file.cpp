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

[[noreturn]] void fail(const std::string& source, const std::string& what)
{
  reader(source).fail(what);
}

void checkKeys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where,
               const std::string& source)
{
  const YAML::Node key = YamlReader::unknownKey(map, allowed);
  if (key.IsDefined())
  {
    reader(source).fail(key, key.as<std::string>(), "unknown key '" + key.as<std::string>() + "' in " + where);
  }
}

YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& where, const std::string& source)
{
  const YAML::Node n = map[key];
  if (!n)
  {
    fail(source, "missing '" + key + "' in " + where);
  }
  return n;
}

template <typename T>
T scalarAs(const YAML::Node& n, const std::string& field, const std::string& source, const char* type)
{
  if (!n.IsScalar())
  {
    reader(source).fail(n, field, "'" + field + "' must be a " + type);
  }
  try
  {
    return n.as<T>();
  }
  catch (const YAML::Exception&)
  {
    reader(source).fail(n, field, "'" + field + "' must be a " + type + ", got '" + n.Scalar() + "'");
  }
}

double finiteValue(const YAML::Node& n, const std::string& field, const std::string& source)
{
  const std::string text = n.IsScalar() ? n.Scalar() : std::string();
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  // YAML spells the special values .nan and .inf, which strtod does not read.
  if ((text.empty() || end == text.c_str() || *end != '\0') && !YAML::convert<double>::decode(n, v))
  {
    reader(source).fail(n, field, "'" + field + "' must be a number, got '" + text + "'");
  }
  if (!std::isfinite(v))
  {
    reader(source).fail(n, field, "'" + field + "' is not finite (" + text + ")");
  }
  return v;
}

ActionValues readRow(const YAML::Node& n, const std::string& field, const std::string& source)
{
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(kNumActions))
  {
    reader(source).fail(n, field, "'" + field + "' must be a list of " + std::to_string(kNumActions) + " values");
  }
  ActionValues row{};
  for (std::size_t a = 0; a < row.size(); ++a)
  {
    row[a] = finiteValue(n[a], field + "[" + std::to_string(a) + "]", source);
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

void readStates(const YAML::Node& states, const StateSpace& space, QTable& table, const std::string& source)
{
  const int n = space.numStates();
  if (!states.IsSequence() || states.size() != static_cast<std::size_t>(n))
  {
    fail(source, "'states' must be a list of " + std::to_string(n) + " entries, got " +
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
      fail(source, "'" + where + "' must be a map");
    }
    checkKeys(e, { "index", "label", "q" }, where, source);
    const int index = scalarAs<int>(require(e, "index", where, source), where + ".index", source, "integer");
    if (index != s)
    {
      fail(source, "'" + where + ".index' is " + std::to_string(index) + ", expected " + std::to_string(s));
    }
    const std::string label =
        scalarAs<std::string>(require(e, "label", where, source), where + ".label", source, "string");
    if (label != space.label(s))
    {
      fail(source, "'" + where + ".label' is '" + label + "', expected '" + space.label(s) + "'");
    }
    table.row(s) = readRow(require(e, "q", where, source), where + ".q", source);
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
  const YAML::Node root = reader(source).parse(text);
  if (!root.IsMap())
  {
    fail(source, "the top level must be a map");
  }
  checkKeys(root, { "format", "format_version", "metadata", "config", "actions", "states", "extra_tables" },
            "the top level", source);
  if (scalarAs<std::string>(require(root, "format", "the top level", source), "format", source, "string") != kFormat)
  {
    fail(source, std::string("'format' must be '") + kFormat + "'");
  }
  const int version =
      scalarAs<int>(require(root, "format_version", "the top level", source), "format_version", source, "integer");
  if (version != 1 && version != kQTableFormatVersion)
  {
    fail(source, "'format_version' must be 1 or " + std::to_string(kQTableFormatVersion) + ", got " +
                     std::to_string(version));
  }
  QTableFile file;
  const YAML::Node metadata = require(root, "metadata", "the top level", source);
  if (!metadata.IsMap())
  {
    fail(source, "'metadata' must be a map");
  }
  file.metadata = readMetadata(YamlMap(reader(source), metadata, "metadata"), version);
  if (version >= 2)
  {
    file.metadata.config =
        tableConfigFrom(YamlMap(reader(source), require(root, "config", "the top level", source), "config"),
                        file.metadata.algorithm);
  }
  else if (root["config"])
  {
    fail(source, "a format-1 table has no 'config' (its settings are metadata.hyperparameters)");
  }
  const YAML::Node actions = require(root, "actions", "the top level", source);
  if (!actions.IsSequence() || actions.size() != static_cast<std::size_t>(kNumActions))
  {
    fail(source, "'actions' must list the " + std::to_string(kNumActions) + " action names");
  }
  for (int a = 0; a < kNumActions; ++a)
  {
    const std::string name = scalarAs<std::string>(actions[static_cast<std::size_t>(a)],
                                                   "actions[" + std::to_string(a) + "]", source, "string");
    if (name != actionName(a))
    {
      fail(source, "'actions[" + std::to_string(a) + "]' is '" + name + "', expected '" + actionName(a) + "'");
    }
  }
  const StateSpace space = tableStateSpace(file.metadata, source);
  readStates(require(root, "states", "the top level", source), space, file.table, source);
  if (const YAML::Node extra = root["extra_tables"])
  {
    if (!extra.IsMap())
    {
      fail(source, "'extra_tables' must be a map");
    }
    for (const auto& kv : extra)
    {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node rows = kv.second;
      const int n = space.numStates();
      if (!rows.IsSequence() || rows.size() != static_cast<std::size_t>(n))
      {
        fail(source, "'extra_tables." + name + "' must be a list of " + std::to_string(n) + " rows");
      }
      QTable t(n);
      for (int s = 0; s < n; ++s)
      {
        t.row(s) =
            readRow(rows[static_cast<std::size_t>(s)], "extra_tables." + name + "[" + std::to_string(s) + "]", source);
      }
      file.extra_tables[name] = t;
    }
  }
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

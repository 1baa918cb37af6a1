// The package's YAML reader (yaml_reader.hpp).
#include "wallfollow_rl/yaml_reader.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "wallfollow_rl/text_file.hpp"

namespace wallfollow_rl
{

ConfigError::ConfigError(const std::string& message, std::string file, int line, std::string field)
  : std::runtime_error(message), file_(std::move(file)), line_(line), field_(std::move(field))
{}

int lineOf(const YAML::Node& node)
{
  // yaml-cpp marks a node built in memory (not parsed) with line -1.
  if (!node.IsDefined())
  {
    return 0;
  }
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? 0 : mark.line + 1;
}

YamlReader::YamlReader(std::string file, std::string kind, std::string prefix, std::size_t max_bytes,
                       Wording wording)
  : file_(std::move(file)), kind_(std::move(kind)), prefix_(std::move(prefix)), max_bytes_(max_bytes), wording_(wording)
{}

std::string YamlReader::readText() const
{
  std::string text;
  const std::string problem = readTextFile(file_, max_bytes_, kind_, &text);
  if (!problem.empty())
  {
    fail(problem);
  }
  return text;
}

YAML::Node YamlReader::parse(const std::string& text) const
{
  try
  {
    return YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    throw ConfigError(
        prefix_ + (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + "not valid YAML: " + e.msg,
        file_, line);
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& field, const std::string& what) const
{
  const int line = lineOf(at);
  throw ConfigError(prefix_ + (line > 0 ? "line " + std::to_string(line) + ": " : std::string()) + what, file_, line,
                    field);
}

void YamlReader::fail(const std::string& what) const
{
  throw ConfigError(prefix_ + what, file_);
}

void YamlReader::problem(const YAML::Node& at, const std::string& field, const std::string& what) const
{
  if (wording_ == Wording::kFieldFirst)
  {
    throw ConfigError(prefix_ + (field.empty() ? "(document)" : field) + ": " + what, file_, lineOf(at), field);
  }
  fail(at, field, (field.empty() ? "the top level " : "'" + field + "' ") + what);
}

void YamlReader::missing(const YAML::Node& at, const std::string& field) const
{
  if (wording_ == Wording::kFieldFirst)
  {
    problem(at, field, "missing");
  }
  fail(at, field, "missing '" + field + "'");
}

void YamlReader::unknown(const YAML::Node& at, const std::string& field, const std::string& known) const
{
  if (wording_ == Wording::kFieldFirst)
  {
    problem(at, field, "unknown key");
  }
  fail(at, field, "unknown key '" + field + "'" + (known.empty() ? std::string() : " (" + known + ")"));
}

void YamlReader::notMap(const YAML::Node& at, const std::string& field) const
{
  problem(at, field, wording_ == Wording::kFieldFirst ? "must be a mapping" : "must be a map");
}

YAML::Node YamlReader::unknownKey(const YAML::Node& map, const std::set<std::string>& allowed)
{
  for (const auto& kv : map)
  {
    if (allowed.count(kv.first.as<std::string>()) == 0)
    {
      return kv.first;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

namespace
{
std::string shortNumber(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

std::string Range::text() const
{
  const bool low = min_ > -kInf;
  const bool high = max_ < kInf;
  if (low && high)
  {
    return open_min_ ? "in (" + shortNumber(min_) + ", " + shortNumber(max_) + "]"
                     : "between " + shortNumber(min_) + " and " + shortNumber(max_);
  }
  if (low)
  {
    return (open_min_ ? "> " : ">= ") + shortNumber(min_);
  }
  return high ? "<= " + shortNumber(max_) : std::string();
}

YamlMap::YamlMap(YamlReader reader, const YAML::Node& node, std::string path)
  : reader_(std::move(reader)), node_(node), path_(std::move(path))
{
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
  {
    reader_.notMap(node_, path_);
  }
}

bool YamlMap::has(const std::string& key) const
{
  return node_.IsMap() && node_[key].IsDefined();
}

std::string YamlMap::field(const std::string& key) const
{
  return path_.empty() ? key : path_ + "." + key;
}

YAML::Node YamlMap::node(const std::string& key)
{
  read_.insert(key);
  const YAML::Node& map = node_;
  return has(key) ? map[key] : YAML::Node(YAML::NodeType::Undefined);
}

std::vector<std::string> YamlMap::keys()
{
  std::vector<std::string> out;
  if (node_.IsMap())
  {
    for (const auto& kv : node_)
    {
      out.push_back(kv.first.as<std::string>());
      read_.insert(out.back());
    }
  }
  return out;
}

YAML::Node YamlMap::take(const std::string& key)
{
  read_.insert(key);
  if (!has(key))
  {
    reader_.missing(node_, field(key));
  }
  const YAML::Node& map = node_;
  return map[key];
}

double YamlMap::numberAt(const YAML::Node& n, const std::string& field, Range range) const
{
  const std::string want = range.text().empty() ? "a number" : "a number " + range.text();
  if (!n.IsScalar())
  {
    reader_.problem(n, field, "must be " + want);
  }
  double v = 0.0;
  // yaml-cpp reads "true" as no number; a boolean is not one here either.
  if (!YAML::convert<double>::decode(n, v))
  {
    reader_.problem(n, field, "must be " + want + ", got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v))
  {
    reader_.problem(n, field, "must be finite");
  }
  if (!range.holds(v))
  {
    reader_.problem(n, field, "must be " + want + ", got " + n.Scalar());
  }
  return v;
}

double YamlMap::number(const std::string& key, Range range)
{
  return numberAt(take(key), field(key), range);
}

double YamlMap::number(const std::string& key, double fallback, Range range)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return number(key, range);
}

long long YamlMap::integer(const std::string& key, Range range)
{
  const YAML::Node n = take(key);
  const double v = numberAt(n, field(key), Range::any());
  if (v != std::floor(v) || std::abs(v) > 1e9 || !range.holds(v))
  {
    reader_.problem(n, field(key),
                    "must be an integer" + (range.text().empty() ? "" : " " + range.text()) + ", got " + n.Scalar());
  }
  return static_cast<long long>(v);
}

long long YamlMap::integer(const std::string& key, long long fallback, Range range)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return integer(key, range);
}

bool YamlMap::boolean(const std::string& key)
{
  const YAML::Node n = take(key);
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
  {
    reader_.problem(n, field(key), "must be true or false");
  }
  return b;
}

bool YamlMap::boolean(const std::string& key, bool fallback)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return boolean(key);
}

std::string YamlMap::string(const std::string& key)
{
  const YAML::Node n = take(key);
  if (!n.IsScalar())
  {
    reader_.problem(n, field(key), "must be a string");
  }
  return n.Scalar();
}

std::string YamlMap::string(const std::string& key, const std::string& fallback)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return string(key);
}

std::vector<double> YamlMap::numberList(const std::string& key, std::size_t size, Range range, std::size_t min_size)
{
  const YAML::Node list = take(key);
  const std::string name = field(key);
  if (!list.IsSequence() || (size > 0 ? list.size() != size : list.size() < min_size))
  {
    reader_.problem(list, name,
                    "must be a list of " + (size > 0 ? std::to_string(size) : "at least " + std::to_string(min_size)) +
                        " numbers");
  }
  std::vector<double> values(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    values[i] = numberAt(list[i], name + "[" + std::to_string(i) + "]", range);
  }
  return values;
}

std::vector<double> YamlMap::numberList(const std::string& key, std::size_t size, const std::vector<double>& fallback,
                                        Range range, std::size_t min_size)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return numberList(key, size, range, min_size);
}

YamlMap YamlMap::subMap(const std::string& key)
{
  const YAML::Node n = complete_ ? take(key) : node(key);
  YamlMap sub(reader_, n, field(key));
  sub.complete_ = complete_;
  return sub;
}

void YamlMap::finish(const std::string& known) const
{
  if (!node_.IsMap())
  {
    return;
  }
  for (const auto& kv : node_)
  {
    const std::string key = kv.first.as<std::string>();
    if (read_.count(key) == 0)
    {
      reader_.unknown(kv.first, field(key), known);
    }
  }
}

void YamlMap::fail(const std::string& key, const std::string& what) const
{
  const YAML::Node& map = node_;
  reader_.problem(has(key) ? map[key] : node_, field(key), what);
}

std::string YamlMap::optionNames(const std::vector<std::string>& names) const
{
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    out += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + names[i];
  }
  return out;
}

}  // namespace wallfollow_rl

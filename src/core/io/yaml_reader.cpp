// The package's YAML reader (yaml_reader.hpp).
#include "wallfollow_rl/yaml_reader.hpp"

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

YamlReader::YamlReader(std::string file, std::string kind, std::string prefix, std::size_t max_bytes)
  : file_(std::move(file)), kind_(std::move(kind)), prefix_(std::move(prefix)), max_bytes_(max_bytes)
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

}  // namespace wallfollow_rl

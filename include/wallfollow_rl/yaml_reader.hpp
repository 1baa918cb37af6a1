// The one way the package reads its YAML files (worlds, presets, Q-tables, watched states): the
// text checked before a parser sees it (text_file.hpp), syntax errors with their line, and one
// error type, ConfigError, that carries the file, the line and the field of what is wrong. Each
// kind of file keeps its own wording ("Q-table file 'x.yaml': ...", "x.yaml: walls[0]: ...").
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>

namespace wallfollow_rl
{

// A file that cannot be used: its message names the file and, where the fault is at one place of
// it, the line and the field. A std::runtime_error, so that any catch of those still catches it.
class ConfigError : public std::runtime_error
{
public:
  explicit ConfigError(const std::string& message, std::string file = std::string(), int line = 0,
                       std::string field = std::string());

  const std::string& file() const
  {
    return file_;
  }
  // 1-based; 0 when the fault is not at one line (the file cannot be read, a key is missing).
  int line() const
  {
    return line_;
  }
  const std::string& field() const
  {
    return field_;
  }

private:
  std::string file_;
  int line_;
  std::string field_;
};

// The 1-based line of `node` in the text it was parsed from; 0 for a node built in memory.
int lineOf(const YAML::Node& node);

// Reads one file of one kind and raises its errors.
class YamlReader
{
public:
  // `file`: the path (or a label for text from memory); `kind`: how errors name a file of this
  // kind ("preset", "Q-table"); `prefix`: how they name this file ("Q-table file 'x.yaml': ");
  // `max_bytes`: the most such a file may hold.
  YamlReader(std::string file, std::string kind, std::string prefix, std::size_t max_bytes);

  const std::string& file() const
  {
    return file_;
  }
  // The file's text, or a ConfigError: prefix + "cannot be opened", "is a directory, not a KIND
  // file", "is binary ...", "is N bytes; ...".
  std::string readText() const;
  // `text` as YAML: a syntax error is prefix + "line N: not valid YAML: ...".
  YAML::Node parse(const std::string& text) const;
  // readText, then parse.
  YAML::Node load() const
  {
    return parse(readText());
  }

  // prefix + "line N: " + what (without the line when `at` has none), naming `field`.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& what) const;
  // prefix + what: a fault of the whole file.
  [[noreturn]] void fail(const std::string& what) const;
  // The first key of `map` (a map) outside `allowed`, or an undefined node.
  static YAML::Node unknownKey(const YAML::Node& map, const std::set<std::string>& allowed);

private:
  std::string file_;
  std::string kind_;
  std::string prefix_;
  std::size_t max_bytes_;
};

}  // namespace wallfollow_rl

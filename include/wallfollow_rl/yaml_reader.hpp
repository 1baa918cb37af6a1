// The one way the package reads its YAML files (worlds, presets, Q-tables, watched states): the
// text checked before a parser sees it (text_file.hpp), syntax errors with their line, and one
// error type, ConfigError, that carries the file, the line and the field of what is wrong. Each
// kind of file keeps its own wording ("Q-table file 'x.yaml': ...", "x.yaml: walls[0]: ...").
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

// How a kind of file words a fault at a field: presets, Q-tables and watched states
// "PREFIX line 3: 'state.front_width' must be a number" (kQuoted), worlds
// "x.yaml: walls[0].box.size: must be a list of 2 numbers" with the line only in the ConfigError
// (kFieldFirst).
enum class Wording
{
  kQuoted,
  kFieldFirst,
};

// Reads one file of one kind and raises its errors (the typed reading of its maps: YamlMap).
class YamlReader
{
public:
  // `file`: the path (or a label for text from memory); `kind`: how errors name a file of this
  // kind ("preset", "Q-table"); `prefix`: how they name this file ("Q-table file 'x.yaml': ");
  // `max_bytes`: the most such a file may hold.
  YamlReader(std::string file, std::string kind, std::string prefix, std::size_t max_bytes,
             Wording wording = Wording::kQuoted);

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
  // A fault of `field` in this file's wording: `what` is "must be a number, got 'x'", "must be > 0".
  [[noreturn]] void problem(const YAML::Node& at, const std::string& field, const std::string& what) const;
  // "missing 'f'" / "f: missing".
  [[noreturn]] void missing(const YAML::Node& at, const std::string& field) const;
  // "unknown key 'f' (known)" / "f: unknown key".
  [[noreturn]] void unknown(const YAML::Node& at, const std::string& field, const std::string& known) const;
  // "'f' must be a map" / "f: must be a mapping" ("the top level", "(document)" for field "").
  [[noreturn]] void notMap(const YAML::Node& at, const std::string& field) const;
  // The first key of `map` (a map) outside `allowed`, or an undefined node.
  static YAML::Node unknownKey(const YAML::Node& map, const std::set<std::string>& allowed);

private:
  std::string file_;
  std::string kind_;
  std::string prefix_;
  std::size_t max_bytes_;
  Wording wording_;
};

// The values a number may take: [min, max], the lower end open with above().
class Range
{
public:
  static Range any()
  {
    return Range(-kInf, kInf, false);
  }
  static Range atLeast(double min)
  {
    return Range(min, kInf, false);
  }
  static Range above(double min)
  {
    return Range(min, kInf, true);
  }
  static Range between(double min, double max)
  {
    return Range(min, max, false);
  }
  // (min, max]
  static Range aboveUpTo(double min, double max)
  {
    return Range(min, max, true);
  }
  bool holds(double v) const
  {
    return (open_min_ ? v > min_ : v >= min_) && v <= max_;
  }
  // ">= 1", "> 0", "between 0 and 1", "in (0, 0.26]"; "" for any().
  std::string text() const;

private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Range(double min, double max, bool open_min) : min_(min), max_(max), open_min_(open_min)
  {
  }
  double min_;
  double max_;
  bool open_min_;
};

// One map of a file, read key by key with typed getters in the manner of flatland's YamlReader:
// a getter without a fallback needs its key, one with a fallback returns it for an absent key,
// and finish() makes every key the getters did not ask for an error ("unknown key 'state.x'").
// Errors name the file, the line and the field ("state.right_bounds[1]"). A map of a complete
// file (complete()) needs every key, also those the getters give a fallback for.
class YamlMap
{
public:
  // `node`: a map, or null/undefined for a map without keys (an absent section); anything else is
  // an error "'PATH' must be a map". `path`: how fields of this map are named ("state"; "" at the
  // top level).
  YamlMap(YamlReader reader, const YAML::Node& node, std::string path = std::string());

  // This map and its sub maps with every key required (a Q-table's configuration).
  YamlMap& complete()
  {
    complete_ = true;
    return *this;
  }
  bool isComplete() const
  {
    return complete_;
  }
  bool has(const std::string& key) const;
  // The field's full name: "state.right_bounds" (the key alone at the top level).
  std::string field(const std::string& key) const;
  // The raw node of `key` (undefined when absent), counted as read.
  YAML::Node node(const std::string& key);
  // The same for a key that must be there: absent, it is an error "missing 'f'".
  YAML::Node need(const std::string& key)
  {
    return take(key);
  }
  const YAML::Node& node() const
  {
    return node_;
  }
  // Every key of the map, in file order, counted as read (a map whose keys are data).
  std::vector<std::string> keys();

  // A finite number in `range`.
  double number(const std::string& key, Range range = Range::any());
  double number(const std::string& key, double fallback, Range range = Range::any());
  // A whole number in `range` (and within +-1e9).
  long long integer(const std::string& key, Range range = Range::any());
  long long integer(const std::string& key, long long fallback, Range range = Range::any());
  // true or false (also yes/no, on/off); a number or any other word is an error.
  bool boolean(const std::string& key);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  // One of the named values: "'decision' must be every_step or on_state_change, got 'x'".
  template <typename T>
  T choice(const std::string& key, const std::vector<std::pair<std::string, T>>& options);
  template <typename T>
  T choice(const std::string& key, const std::vector<std::pair<std::string, T>>& options, T fallback);
  // A list of exactly `size` numbers, each in `range`; size 0: of any length >= `min_size`.
  std::vector<double> numberList(const std::string& key, std::size_t size, Range range = Range::any(),
                                 std::size_t min_size = 0);
  std::vector<double> numberList(const std::string& key, std::size_t size, const std::vector<double>& fallback,
                                 Range range = Range::any(), std::size_t min_size = 0);
  // The map at `key` (a map without keys when absent and not complete()); finish() it too.
  YamlMap subMap(const std::string& key);

  // Every key of the map must have been read: the first one not is an error naming it, with
  // `known` (e.g. "state, actions or reward") after it when given.
  void finish(const std::string& known = std::string()) const;

  // An error at `key` of this map (its line when present, the map's otherwise), in the file's
  // wording: `what` is "must be > 0".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // A finite number at a node that is no map key (a list item), named `field`, in `range`.
  double numberAt(const YAML::Node& n, const std::string& field, Range range = Range::any()) const;
  const YamlReader& reader() const
  {
    return reader_;
  }

private:
  // The key's node, counted as read; undefined when absent (an error when complete()).
  YAML::Node take(const std::string& key);
  std::string optionNames(const std::vector<std::string>& names) const;

  YamlReader reader_;
  YAML::Node node_;
  std::string path_;
  bool complete_ = false;
  std::set<std::string> read_;
};

template <typename T>
T YamlMap::choice(const std::string& key, const std::vector<std::pair<std::string, T>>& options)
{
  const YAML::Node n = take(key);
  const std::string value = n.IsScalar() ? n.Scalar() : std::string();
  std::vector<std::string> names;
  for (const auto& option : options)
  {
    if (option.first == value)
    {
      return option.second;
    }
    names.push_back(option.first);
  }
  reader_.problem(n.IsDefined() ? n : node_, field(key), "must be " + optionNames(names) + ", got '" + value + "'");
}

template <typename T>
T YamlMap::choice(const std::string& key, const std::vector<std::pair<std::string, T>>& options, T fallback)
{
  if (!complete_ && !has(key))
  {
    read_.insert(key);
    return fallback;
  }
  return choice(key, options);
}

}  // namespace wallfollow_rl

// Shared by the command-line tools (train_fast, learn_from_bag, pd_state_actions, generate_world): option values,
// where the package's files are and the strategy loader. Not part of the ROS-free core: it asks rospack.
#pragma once

#include <ros/package.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/plugin_strategy_loader.hpp"

namespace wallfollow_rl
{
namespace tools
{

// The package directory as rospack finds it, or `fallback` (e.g. the source tree) when it does not.
inline std::string packageDir(const std::string& fallback = "")
{
  const std::string dir = ros::package::getPath("wallfollow_rl");
  return dir.empty() ? fallback : dir;
}

// A bare name ("default", "paper", "sixty_states") names the package's config/<preset>.yaml, as
// train.launch's preset:= does; anything with a '/' or ending in .yaml is a path.
inline std::string presetPath(const std::string& preset, const std::string& package_dir)
{
  const bool path = preset.find('/') != std::string::npos ||
                    (preset.size() > 5 && preset.compare(preset.size() - 5, 5, ".yaml") == 0);
  return path ? preset : package_dir + "/config/" + preset + ".yaml";
}

// The strategy loader (makeStrategyLoader), saying on stderr when it is not pluginlib's: a tool
// run without ROS knows only the built-in strategies.
inline std::unique_ptr<StrategyLoader> strategyLoader(const std::string& tool)
{
  std::unique_ptr<StrategyLoader> loader = makeStrategyLoader();
  if (loader->origin() != "pluginlib")
  {
    std::fprintf(stderr, "%s: update strategies: %s\n", tool.c_str(), loader->origin().c_str());
  }
  return loader;
}

// --list-algorithms: the names the loader knows, one a line.
inline void printAlgorithms(const std::string& tool)
{
  for (const std::string& name : strategyLoader(tool)->names())
  {
    std::cout << name << "\n";
  }
}

// Walks a command line flag by flag: `while (args.next())`, then flag() and, for a flag that takes
// one, value().
class ArgCursor
{
public:
  ArgCursor(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next()
  {
    if (i_ + 1 >= argc_)
    {
      return false;
    }
    flag_ = argv_[++i_];
    return true;
  }
  const std::string& flag() const
  {
    return flag_;
  }
  // The argument after the flag; std::invalid_argument naming the flag when there is none.
  std::string value()
  {
    if (i_ + 1 >= argc_)
    {
      throw std::invalid_argument(flag_ + " needs a value");
    }
    return argv_[++i_];
  }

private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string flag_;
};

// The value of option `flag`; std::invalid_argument naming the flag for anything else.
// A value past the range of a long is an error, not clamped to it.
inline long parseLong(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
  {
    throw std::invalid_argument(flag + ": not an integer: '" + text + "'");
  }
  if (errno == ERANGE)
  {
    throw std::invalid_argument(flag + ": out of range: '" + text + "'");
  }
  return v;
}

// An int flag (episodes, counts): a value past an int's range is an error, not wrapped.
inline int parseInt(const std::string& flag, const std::string& text)
{
  const long v = parseLong(flag, text);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
  {
    throw std::invalid_argument(flag + ": out of range: '" + text + "'");
  }
  return static_cast<int>(v);
}

inline double parseDouble(const std::string& flag, const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
  {
    throw std::invalid_argument(flag + ": not a finite number: '" + text + "'");
  }
  return v;
}

}  // namespace tools
}  // namespace wallfollow_rl

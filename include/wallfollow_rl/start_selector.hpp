// Which start pose each episode resets to (docs/design.md, "Episodes"): cycling through the world's start poses,
// or drawing one per episode from a seeded stream that depends only on (seed, episode).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wallfollow_rl
{

class StartSelector
{
public:
  enum class Mode
  {
    kCycle,
    kRandom,
  };

  // Throws std::invalid_argument for an empty list.
  StartSelector(std::vector<std::string> names, Mode mode, std::uint64_t seed);

  // Start for 1-based `episode`.
  const std::string& startFor(int episode) const;

  // "cycle" / "random"; returns false for anything else.
  static bool parseMode(const std::string& text, Mode* mode);

private:
  std::vector<std::string> names_;
  Mode mode_;
  std::uint64_t seed_;
};

}  // namespace wallfollow_rl

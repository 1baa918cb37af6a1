#include "wallfollow_rl/start_selector.hpp"

#include <random>
#include <stdexcept>

namespace wallfollow_rl
{

StartSelector::StartSelector(std::vector<std::string> names, Mode mode, std::uint64_t seed)
  : names_(std::move(names)), mode_(mode), seed_(seed)
{
  if (names_.empty())
  {
    throw std::invalid_argument("StartSelector needs at least one start name");
  }
}

const std::string& StartSelector::startFor(int episode) const
{
  const auto n = static_cast<std::uint64_t>(names_.size());
  if (mode_ == Mode::kCycle)
  {
    return names_[static_cast<std::size_t>(static_cast<std::uint64_t>(episode - 1) % n)];
  }
  // A separate stream from the agent's (the constant tags it), again a function of the episode only.
  std::seed_seq seq{ static_cast<std::uint32_t>(seed_ & 0xffffffffU), static_cast<std::uint32_t>(seed_ >> 32),
                     static_cast<std::uint32_t>(episode), 0x57a27U };
  std::mt19937_64 rng(seq);
  return names_[static_cast<std::size_t>(rng() % n)];
}

bool StartSelector::parseMode(const std::string& text, Mode* mode)
{
  if (text == "cycle")
  {
    *mode = Mode::kCycle;
    return true;
  }
  if (text == "random")
  {
    *mode = Mode::kRandom;
    return true;
  }
  return false;
}

}  // namespace wallfollow_rl

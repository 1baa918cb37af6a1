#include "wallfollow_rl/start_selector.hpp"

#include <yaml-cpp/yaml.h>

#include <random>
#include <stdexcept>

namespace wallfollow_rl
{

std::vector<std::string> worldStartNames(const std::string& world_file)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(world_file);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error("world file '" + world_file + "': cannot be read: " + e.what());
  }
  const YAML::Node starts = root.IsMap() ? root["starts"] : YAML::Node();
  if (!starts || !starts.IsSequence() || starts.size() == 0)
  {
    throw std::runtime_error("world file '" + world_file + "': 'starts' must be a non-empty list");
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    const YAML::Node name = starts[i].IsMap() ? starts[i]["name"] : YAML::Node();
    if (!name || !name.IsScalar() || name.Scalar().empty())
    {
      throw std::runtime_error("world file '" + world_file + "': 'starts[" + std::to_string(i) + "].name' is missing");
    }
    names.push_back(name.Scalar());
  }
  return names;
}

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

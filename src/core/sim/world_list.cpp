#include "wallfollow_rl/world_list.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "wallfollow_rl/world_families.hpp"
#include "wallfollow_rl/world_generator.hpp"

namespace wallfollow_rl
{
namespace
{
long parseSeed(const std::string& text, const std::string& item, const std::string& prefix)
{
  std::size_t used = 0;
  long value = -1;
  try
  {
    value = std::stol(text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (text.empty() || used != text.size() || value < 0)
    throw std::invalid_argument(prefix + ":A-B needs seeds 0 <= A <= B, got '" + item + "'");
  return value;
}
// The seeds of "PREFIX:A-B" or "PREFIX:A".
std::pair<long, long> seedRange(const std::string& item, const std::string& prefix)
{
  const std::string range = item.substr(prefix.size() + 1);
  const std::size_t dash = range.find('-');
  const long first = parseSeed(range.substr(0, dash), item, prefix);
  const long last = dash == std::string::npos ? first : parseSeed(range.substr(dash + 1), item, prefix);
  if (last < first)
    throw std::invalid_argument(prefix + ":A-B needs seeds 0 <= A <= B, got '" + item + "'");
  return { first, last };
}

// The family names an item "FAMILY:A-B" asks for (every family for "families:"), or none.
std::vector<std::string> familiesOf(const std::string& item)
{
  const std::size_t colon = item.find(':');
  if (colon == std::string::npos)
    return {};
  const std::string prefix = item.substr(0, colon);
  if (prefix == "families")
    return worldFamilyNames();
  for (const std::string& name : worldFamilyNames())
    if (name == prefix)
      return { name };
  return {};
}
}  // namespace

std::vector<std::pair<std::string, World>> loadWorldList(const std::string& list, const std::string& worlds_dir)
{
  std::vector<std::pair<std::string, World>> worlds;
  std::stringstream items(list);
  std::string item;
  while (std::getline(items, item, ','))
  {
    if (item.empty())
      continue;
    if (item.rfind("gen:", 0) == 0)
    {
      const auto [first, last] = seedRange(item, "gen");
      for (long seed = first; seed <= last; ++seed)
      {
        const World world = generateWorld(static_cast<std::uint64_t>(seed));
        worlds.emplace_back("gen:" + std::to_string(seed), parseWorld(worldToYaml(world), world.name));
      }
      continue;
    }
    if (const std::vector<std::string> families = familiesOf(item); !families.empty())
    {
      const auto [first, last] = seedRange(item, item.substr(0, item.find(':')));
      // Seed by seed, every family of the item for each: families:5-6 is polygon:5, pillars:5, ...
      // Read back from YAML as gen: worlds are, so the loader's checks hold for them too.
      for (long seed = first; seed <= last; ++seed)
      {
        for (const std::string& family : families)
        {
          const World world = generateFamilyWorld(worldFamilyFromName(family), static_cast<std::uint64_t>(seed));
          worlds.emplace_back(family + ":" + std::to_string(seed), parseWorld(worldToYaml(world), world.name));
        }
      }
      continue;
    }
    if (item.rfind("dir:", 0) == 0)
    {
      const std::string dir = item.substr(4);
      if (!std::filesystem::is_directory(dir))
        throw std::invalid_argument("no world directory '" + dir + "'");
      std::vector<std::string> paths;
      for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".yaml")
          paths.push_back(e.path().string());
      std::sort(paths.begin(), paths.end());
      if (paths.empty())
        throw std::invalid_argument("world directory '" + dir + "' holds no .yaml file");
      for (const std::string& path : paths)
        worlds.emplace_back(path, loadWorld(path));
      continue;
    }
    const std::string path = resolveWorldPath(item, worlds_dir, "");
    worlds.emplace_back(path, loadWorld(path));
  }
  if (worlds.empty())
    throw std::invalid_argument("no world given");
  return worlds;
}

}  // namespace wallfollow_rl

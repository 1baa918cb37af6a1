// Writes seeded generated worlds (world_generator.hpp, worlds/README.md "Generated worlds") as
// world YAML files the simulator loads: `generate_world --seed 7` writes ./gen_7.yaml, and the
// world families (world_families.hpp): `generate_world --family polygon --seed 7`, ./polygon_7.yaml.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/q_table.hpp"
#include "tool_args.hpp"
#include "wallfollow_rl/world_families.hpp"
#include "wallfollow_rl/world_generator.hpp"

namespace wf = wallfollow_rl;
namespace fs = std::filesystem;

namespace
{
const char* const kUsage =
    "usage: generate_world [--family NAME] --seed N [--count K] [--out DIR|FILE]\n"
    "  --family NAME   a world family: polygon, pillars, clutter, furniture, floorplan or curved\n"
    "                  (world_families.hpp); the world is named NAME_N. Default: the generated\n"
    "                  rooms of world_generator.hpp, named gen_N\n"
    "  --seed N        seed of the first world (>= 0)\n"
    "  --count K       K worlds, seeds N .. N+K-1 (default 1)\n"
    "  --out DIR|FILE  a directory (created if missing) to write each world into, named after it\n"
    "                  (gen_<seed>.yaml, <family>_<seed>.yaml), or, for one world, a file name\n"
    "                  ending in .yaml (default: the current directory)\n"
    "Same seed, same world. The generator's defaults are documented in worlds/README.md.\n";

struct Options
{
  std::string family;  // empty: the generated rooms
  long seed = -1;
  long count = 1;
  std::string out = ".";
};

// Usage errors: std::invalid_argument, reported with the usage and exit status 2.
Options parseOptions(int argc, char** argv)
{
  Options o;
  wallfollow_rl::tools::ArgCursor args(argc, argv);
  while (args.next())
  {
    const std::string flag = args.flag();
    auto value = [&args] { return args.value(); };
    if (flag == "--family")
    {
      o.family = value();
      wf::worldFamilyFromName(o.family);  // an unknown name is a usage error naming the families
    }
    else if (flag == "--seed")
      o.seed = wf::tools::parseLong(flag, value());
    else if (flag == "--count")
      o.count = wf::tools::parseLong(flag, value());
    else if (flag == "--out")
      o.out = value();
    else if (flag == "--help" || flag == "-h")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else
      throw std::invalid_argument("unknown option '" + flag + "'");
  }
  if (o.seed < 0)
    throw std::invalid_argument("--seed is required and must be >= 0");
  // The world names gen_<seed> (and the seeds) must stay exact; a count is a folder of files.
  constexpr long kMaxSeed = 1L << 53;
  constexpr long kMaxCount = 100000;
  if (o.seed > kMaxSeed)
    throw std::invalid_argument("--seed must be at most 2^53");
  if (o.count < 1 || o.count > kMaxCount)
    throw std::invalid_argument("--count must be between 1 and 100000");
  if (o.out.empty())
    throw std::invalid_argument("--out must not be empty");
  if (fs::path(o.out).extension() == ".yaml" && o.count != 1)
  {
    throw std::invalid_argument("--out " + o.out + " is a file: with --count > 1 give a directory");
  }
  return o;
}

int run(const Options& o)
{
  const bool to_file = fs::path(o.out).extension() == ".yaml";
  if (!to_file)
    fs::create_directories(o.out);
  const wf::WorldGeneratorConfig config;
  for (long k = 0; k < o.count; ++k)
  {
    const std::uint64_t seed = static_cast<std::uint64_t>(o.seed + k);
    const wf::World world = o.family.empty() ? wf::generateWorld(seed, config)
                                             : wf::generateFamilyWorld(wf::worldFamilyFromName(o.family), seed);
    const fs::path path = to_file ? fs::path(o.out) : fs::path(o.out) / (world.name + ".yaml");
    try
    {
      // Atomically: a full disk leaves the old file or none, never a truncated world.
      wf::writeFileAtomically(path.string(), wf::worldToYaml(world));
    }
    catch (const std::exception& e)
    {
      std::cerr << "generate_world: cannot write " << path.string() << ": " << e.what() << "\n";
      return 1;
    }
    std::cout << path.string() << "\n";
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  Options options;
  try
  {
    options = parseOptions(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "generate_world: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try
  {
    return run(options);
  }
  catch (const std::exception& e)
  {
    std::cerr << "generate_world: " << e.what() << "\n";
    return 1;
  }
}

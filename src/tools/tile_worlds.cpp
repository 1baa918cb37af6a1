// Writes many worlds as one world file (world_tiling.hpp): `tile_worlds --worlds paper,gen:1000-1011
// --out training.yaml` places them side by side so that one simulator trains on all of them.
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/q_table.hpp"
#include "tool_args.hpp"
#include "wallfollow_rl/world_list.hpp"
#include "wallfollow_rl/world_tiling.hpp"

namespace wf = wallfollow_rl;

namespace
{
const char* const kUsage =
    "usage: tile_worlds --worlds LIST --out FILE [--name NAME] [--gap M]\n"
    "  --worlds LIST  the worlds, as train_fast's --world takes them (names, paths, dir:DIR, gen:A-B, ...)\n"
    "  --out FILE     the world file to write (replaced atomically)\n"
    "  --name NAME    the tiled world's name (default: the file name without .yaml)\n"
    "  --gap M        free space between neighbouring worlds, m (default 4, beyond the scan's 3.5 m)\n"
    "Every part keeps its walls, circles, starts and regions, renamed <k>_<name>; laps and tasks are dropped.\n";

struct Options
{
  std::string worlds;
  std::string out;
  std::string name;
  double gap = 4.0;
};

Options parseOptions(int argc, char** argv)
{
  Options o;
  wf::tools::ArgCursor args(argc, argv);
  while (args.next())
  {
    const std::string flag = args.flag();
    if (flag == "--worlds")
      o.worlds = args.value();
    else if (flag == "--out")
      o.out = args.value();
    else if (flag == "--name")
      o.name = args.value();
    else if (flag == "--gap")
      o.gap = wf::tools::parseDouble(flag, args.value());
    else if (flag == "--help" || flag == "-h")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else
      throw std::invalid_argument("unknown option '" + flag + "'");
  }
  if (o.worlds.empty())
    throw std::invalid_argument("--worlds is required");
  if (o.out.empty())
    throw std::invalid_argument("--out is required");
  if (o.gap <= 0.0)
    throw std::invalid_argument("--gap must be > 0 m");
  if (o.name.empty())
  {
    const std::size_t slash = o.out.find_last_of('/');
    o.name = slash == std::string::npos ? o.out : o.out.substr(slash + 1);
    if (o.name.size() > 5 && o.name.compare(o.name.size() - 5, 5, ".yaml") == 0)
      o.name.resize(o.name.size() - 5);
  }
  return o;
}
}  // namespace

int main(int argc, char** argv)
{
  Options o;
  try
  {
    o = parseOptions(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "tile_worlds: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try
  {
    wf::TilingConfig config;
    config.name = o.name;
    config.gap = o.gap;
    const wf::World world = wf::tileWorlds(wf::loadWorldList(o.worlds, wf::tools::packageDir() + "/worlds"), config);
    wf::writeFileAtomically(o.out, wf::worldToYaml(world));
    std::cout << o.out << ": " << world.walls.size() << " walls, " << world.circles.size() << " circles, "
              << world.starts.size() << " starts\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "tile_worlds: " << e.what() << "\n";
    return 1;
  }
}

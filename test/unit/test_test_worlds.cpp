// The converted test worlds (worlds/test/*.yaml, made by scripts/convert_world.py from public
// robot-simulation worlds; worlds/test/README.md gives each one's source): every file loads, has
// 6-12 starts, and every start passes the start checks the shipped worlds pass (world_checks.hpp).
// The worlds are a test set: nothing trains or chooses on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "wallfollow_rl/world.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
namespace fs = std::filesystem;

std::vector<fs::path> testWorlds()
{
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(WORLDS_DIR) / "test"))
  {
    if (e.path().extension() == ".yaml")
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(TestWorlds, AtLeastFiveExistAndSomeHaveRoundWalls)
{
  const std::vector<fs::path> files = testWorlds();
  EXPECT_GE(files.size(), 5U);
  std::size_t with_circles = 0;
  for (const fs::path& file : files)
    with_circles += loadWorld(file.string()).circles.empty() ? 0 : 1;
  EXPECT_GE(with_circles, 2U);
}

TEST(TestWorlds, EveryFileLoadsAndEveryStartPassesTheStartChecks)
{
  for (const fs::path& file : testWorlds())
  {
    SCOPED_TRACE(file.string());
    World w;
    try
    {
      w = loadWorld(file.string());
    }
    catch (const std::exception& e)
    {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(w.name, file.stem().string());
    EXPECT_GE(w.starts.size(), 6U);
    EXPECT_LE(w.starts.size(), 12U);
    world_checks::checkStarts(w);
  }
}

}  // namespace
}  // namespace wallfollow_rl

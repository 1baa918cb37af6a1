// The converted test worlds (worlds/test/*.yaml, made by scripts/convert_world.py from public
// robot-simulation worlds; worlds/test/README.md gives each one's source): every file loads, has
// 6-12 starts, and every start passes the start checks the shipped worlds pass (world_checks.hpp).
// The worlds are a test set: nothing trains or chooses on them.
#include <gtest/gtest.h>

#include <algorithm>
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

TEST(TestWorlds, AtLeastFiveExist)
{
  EXPECT_GE(testWorlds().size(), 5U);
}

TEST(TestWorlds, EveryFileLoadsAndEveryStartPassesTheStartChecks)
{
  for (const fs::path& file : testWorlds())
  {
    SCOPED_TRACE(file.string());
    World w;
    ASSERT_NO_THROW(w = loadWorld(file.string()));
    EXPECT_EQ(w.name, file.stem().string());
    EXPECT_GE(w.starts.size(), 6U);
    EXPECT_LE(w.starts.size(), 12U);
    world_checks::checkStarts(w);
  }
}

}  // namespace
}  // namespace wallfollow_rl

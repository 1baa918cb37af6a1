// The converted test worlds (worlds/test/*.yaml, made by scripts/convert_world.py from public
// robot-simulation worlds; worlds/test/README.md gives each one's source): every file loads, has
// 6-12 starts, and every start passes the start checks the shipped worlds pass (world_checks.hpp).
// The worlds are a test set: nothing trains or chooses on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "wallfollow_rl/world.hpp"
#include "world_checks.hpp"

namespace wallfollow_rl
{
namespace
{
namespace fs = std::filesystem;

std::vector<fs::path> testWorlds(bool with_circles)
{
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(WORLDS_DIR) / "test"))
  {
    if (e.path().extension() != ".yaml")
      continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if ((text.find(" circle: {") != std::string::npos) == with_circles)
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void checkWorlds(const std::vector<fs::path>& files)
{
  for (const fs::path& file : files)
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

// Whether this build's world reader reads round walls (`circle:` entries).
bool readsCircles()
{
  try
  {
    parseWorld("name: probe\nwalls:\n  - {name: c, circle: {center: [0, 0], radius: 0.1}}\n"
               "starts:\n  - {name: s, pose: [2, 0, 0]}\n",
               "probe");
    return true;
  }
  catch (const std::exception&)
  {
    return false;
  }
}

TEST(TestWorlds, AtLeastFiveExist)
{
  EXPECT_GE(testWorlds(false).size() + testWorlds(true).size(), 5U);
}

TEST(TestWorlds, EveryWorldOfBoxesLoadsAndEveryStartPassesTheStartChecks)
{
  checkWorlds(testWorlds(false));
}

// Until the reader for round walls is merged, the worlds that hold table legs and pillars as
// circles are skipped here (visibly); the converter's own test checks what it writes for them.
TEST(TestWorlds, EveryWorldWithCirclesLoadsAndEveryStartPassesTheStartChecks)
{
  const std::vector<fs::path> files = testWorlds(true);
  ASSERT_FALSE(files.empty());
  if (!readsCircles())
    GTEST_SKIP() << files.size() << " worlds hold circle walls, which this build's world reader does not read yet";
  checkWorlds(files);
}

}  // namespace
}  // namespace wallfollow_rl

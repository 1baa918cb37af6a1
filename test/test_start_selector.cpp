#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "wallfollow_rl/start_selector.hpp"

namespace wallfollow_rl
{
namespace
{
TEST(StartSelector, CyclesInOrder)
{
  const StartSelector s({ "a", "b", "c" }, StartSelector::Mode::kCycle, 0);
  EXPECT_EQ(s.startFor(1), "a");
  EXPECT_EQ(s.startFor(2), "b");
  EXPECT_EQ(s.startFor(3), "c");
  EXPECT_EQ(s.startFor(4), "a");
}

TEST(StartSelector, RandomDependsOnlyOnSeedAndEpisode)
{
  const StartSelector s({ "a", "b", "c", "d" }, StartSelector::Mode::kRandom, 7);
  const StartSelector t({ "a", "b", "c", "d" }, StartSelector::Mode::kRandom, 7);
  std::map<std::string, int> seen;
  for (int e = 1; e <= 200; ++e)
  {
    EXPECT_EQ(s.startFor(e), t.startFor(e));
    ++seen[s.startFor(e)];
  }
  EXPECT_EQ(seen.size(), 4U);
  EXPECT_THROW(StartSelector({}, StartSelector::Mode::kCycle, 0), std::invalid_argument);
  StartSelector::Mode m;
  EXPECT_TRUE(StartSelector::parseMode("random", &m));
  EXPECT_EQ(m, StartSelector::Mode::kRandom);
  EXPECT_FALSE(StartSelector::parseMode("shuffle", &m));
}

TEST(StartSelector, ReadsStartNamesFromAWorldFile)
{
  char tmpl[] = "/tmp/wallfollow_rl_world_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  const std::string path = dir + "/w.yaml";
  std::ofstream(path) << "name: w\nwalls:\n  - {name: s, segment: [0, 0, 1, 0], thickness: 0.05}\n"
                         "starts:\n  - {name: s1, pose: [0, 0, 0]}\n  - {name: s2, pose: [1, 0, 0]}\n";
  EXPECT_EQ(worldStartNames(path), (std::vector<std::string>{ "s1", "s2" }));
  std::ofstream(path) << "name: w\nstarts: []\n";
  EXPECT_THROW(worldStartNames(path), std::runtime_error);
  EXPECT_THROW(worldStartNames(dir + "/missing.yaml"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallfollow_rl

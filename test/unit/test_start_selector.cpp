#include <gtest/gtest.h>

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

}  // namespace
}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numeric>

#include "wallfollow_rl/exploration.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-12;
constexpr double kFrequencyTol = 0.01;  // seeded draws; loose enough for 50,000 samples

TEST(Exploration, EpsilonIsLinearFromFirstToLastEpisode)
{
  const ExplorationConfig c;
  EXPECT_NEAR(epsilonAt(c, 1, 5), 0.9, kTol);
  EXPECT_NEAR(epsilonAt(c, 2, 5), 0.7, kTol);
  EXPECT_NEAR(epsilonAt(c, 3, 5), 0.5, kTol);
  EXPECT_NEAR(epsilonAt(c, 4, 5), 0.3, kTol);
  EXPECT_NEAR(epsilonAt(c, 5, 5), 0.1, kTol);
  EXPECT_NEAR(epsilonAt(c, 501, 1001), 0.5, kTol);
  EXPECT_NEAR(epsilonAt(c, 1, 1), 0.9, kTol);
  EXPECT_NEAR(epsilonAt(c, 9, 5), 0.1, kTol);
}

TEST(Exploration, SoftmaxOfEqualValuesIsUniform)
{
  for (double v : { 0.0, -3.0, 1e300 })
  {
    const ActionValues p = softmax({ v, v, v, v, v }, 10.0);
    for (double x : p)
    {
      EXPECT_NEAR(x, 0.2, kTol);
    }
  }
}

TEST(Exploration, SoftmaxHandWorked)
{
  // e^(10/10) / (e + 4) and 1 / (e + 4)
  const ActionValues p = softmax({ 0.0, 10.0, 0.0, 0.0, 0.0 }, 10.0);
  EXPECT_NEAR(p[1], 0.40460967519168967, kTol);
  EXPECT_NEAR(p[0], 0.14884758120207758, kTol);
}

TEST(Exploration, SoftmaxIsStableForHugeValues)
{
  const ActionValues p = softmax({ 1e6, 1e6, 0.0, -1e6, 5.0 }, 10.0);
  EXPECT_NEAR(p[0], 0.5, kTol);
  EXPECT_NEAR(p[1], 0.5, kTol);
  EXPECT_EQ(p[3], 0.0);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, kTol);
  const ActionValues q = softmax({ -1e300, -1e300, -1e300, -1e300, -1e299 }, 10.0);
  for (double x : q)
  {
    EXPECT_TRUE(std::isfinite(x));
  }
  EXPECT_NEAR(std::accumulate(q.begin(), q.end(), 0.0), 1.0, kTol);
}

TEST(Exploration, BehaviourPolicyMixesSoftmaxAndGreedy)
{
  const ActionValues p = behaviourPolicy({ 0.0, 10.0, 0.0, 0.0, 0.0 }, 0.5, 10.0);
  EXPECT_NEAR(p[1], 0.5 * 0.40460967519168967 + 0.5, kTol);
  EXPECT_NEAR(p[0], 0.5 * 0.14884758120207758, kTol);
  // Ties share the greedy mass.
  const ActionValues u = behaviourPolicy({ 1.0, 1.0, 1.0, 1.0, 1.0 }, 0.3, 10.0);
  for (double x : u)
  {
    EXPECT_NEAR(x, 0.2, kTol);
  }
}

TEST(Exploration, GreedyAndTies)
{
  EXPECT_EQ(greedyAction({ 0.0, 2.0, 2.0, 1.0, 0.0 }), 1);
  EXPECT_TRUE(isGreedy({ 0.0, 2.0, 2.0, 1.0, 0.0 }, 2));
  EXPECT_FALSE(isGreedy({ 0.0, 2.0, 2.0, 1.0, 0.0 }, 3));
}

TEST(Exploration, ZeroEpsilonIsGreedyWithUniformTieBreak)
{
  Rng rng(42);
  std::array<int, kNumActions> count{};
  constexpr int kDraws = 50000;
  for (int i = 0; i < kDraws; ++i)
  {
    const Choice c = chooseAction({ 0.0, 3.0, 0.0, 3.0, 0.0 }, 0.0, 10.0, rng);
    EXPECT_TRUE(c.greedy);
    EXPECT_FALSE(c.explored);
    ++count[static_cast<std::size_t>(c.action)];
  }
  EXPECT_EQ(count[0] + count[2] + count[4], 0);
  EXPECT_NEAR(count[1] / static_cast<double>(kDraws), 0.5, kFrequencyTol);
}

TEST(Exploration, FullEpsilonDrawsFromTheSoftmax)
{
  Rng rng(7);
  const ActionValues q{ 0.0, 10.0, 0.0, 0.0, 0.0 };
  std::array<int, kNumActions> count{};
  constexpr int kDraws = 50000;
  for (int i = 0; i < kDraws; ++i)
  {
    const Choice c = chooseAction(q, 1.0, 10.0, rng);
    EXPECT_TRUE(c.explored);
    ++count[static_cast<std::size_t>(c.action)];
  }
  EXPECT_NEAR(count[1] / static_cast<double>(kDraws), 0.40460967519168967, kFrequencyTol);
  EXPECT_NEAR(count[4] / static_cast<double>(kDraws), 0.14884758120207758, kFrequencyTol);
}

TEST(Exploration, SameSeedSameChoices)
{
  Rng a(123);
  Rng b(123);
  for (int i = 0; i < 100; ++i)
  {
    EXPECT_EQ(chooseAction({ 1, 2, 3, 4, 5 }, 0.5, 10.0, a).action,
              chooseAction({ 1, 2, 3, 4, 5 }, 0.5, 10.0, b).action);
  }
}

TEST(Exploration, SampleIndexEdges)
{
  const ActionValues p{ 0.25, 0.25, 0.0, 0.5, 0.0 };
  EXPECT_EQ(sampleIndex(p, 0.0), 0);
  EXPECT_EQ(sampleIndex(p, 0.25), 1);
  EXPECT_EQ(sampleIndex(p, 0.5), 3);
  EXPECT_EQ(sampleIndex(p, 0.9999999999999999), 3);
  Rng rng(1);
  for (int i = 0; i < 1000; ++i)
  {
    const double u = uniform01(rng);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace wallfollow_rl

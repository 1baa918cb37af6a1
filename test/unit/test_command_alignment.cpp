#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "wallfollow_rl/command_alignment.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kDt = 0.1;

// A run of `n` samples driven by random commands; sample i had command i.
struct ScriptedRun
{
  std::vector<double> t, yaw, w;
  std::vector<long> index;
  std::vector<bool> usable;
};

ScriptedRun makeRun(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  ScriptedRun r;
  double yaw = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    r.t.push_back(1.0 + kDt * static_cast<double>(i));
    r.yaw.push_back(std::atan2(std::sin(yaw), std::cos(yaw)));
    r.w.push_back(u(rng));
    r.index.push_back(static_cast<long>(i));
    r.usable.push_back(true);
    yaw += r.w.back() * kDt;
  }
  return r;
}

TEST(CommandAlignment, CorrectPairingKeepsShiftZero)
{
  const ScriptedRun r = makeRun(200, 1);
  const CommandAlignment a = alignCommands(r.t, r.yaw, r.index, r.w, r.usable, 50);
  EXPECT_EQ(a.shift, 0);
  EXPECT_NEAR(a.error_before, 0.0, 1e-9);
  EXPECT_EQ(a.intervals, 199U);
}

TEST(CommandAlignment, MissedFirstCommandsAreFound)
{
  ScriptedRun r = makeRun(300, 2);
  // The first 30 commands never arrived: the evaluator paired command i+30 with sample i, i.e. its
  // own index i refers to the (i+30)-th command of the run, which it stored at position i.
  std::vector<double> received(r.w.begin() + 30, r.w.end());
  std::vector<long> index;
  for (std::size_t i = 0; i < r.t.size(); ++i)
  {
    index.push_back(i < received.size() ? static_cast<long>(i) : -1);
  }
  const CommandAlignment a = alignCommands(r.t, r.yaw, index, received, r.usable, 50);
  EXPECT_EQ(a.shift, -30);
  EXPECT_GT(a.error_before, 0.3);
  EXPECT_NEAR(a.error_after, 0.0, 1e-9);
}

TEST(CommandAlignment, StaleCommandShiftsTheOtherWay)
{
  ScriptedRun r = makeRun(150, 3);
  // One extra command at the front (answered a scan before the evaluation).
  std::vector<double> received = r.w;
  received.insert(received.begin(), 0.7);
  const CommandAlignment a = alignCommands(r.t, r.yaw, r.index, received, r.usable, 10);
  EXPECT_EQ(a.shift, 1);
}

TEST(CommandAlignment, UnusableIntervalsAndShortRunsAreIgnored)
{
  ScriptedRun r = makeRun(200, 4);
  // Contact: the yaw froze for 20 intervals; those are marked unusable and do not count.
  for (std::size_t i = 100; i < 120; ++i)
  {
    r.yaw[i + 1] = r.yaw[100];
    r.usable[i] = false;
  }
  const CommandAlignment a = alignCommands(r.t, r.yaw, r.index, r.w, r.usable, 20);
  EXPECT_EQ(a.shift, 0);
  const ScriptedRun shortRun = makeRun(5, 5);
  const CommandAlignment s = alignCommands(shortRun.t, shortRun.yaw, shortRun.index, shortRun.w, shortRun.usable, 3);
  EXPECT_EQ(s.shift, 0);
  EXPECT_LT(s.intervals, 10U);
}

}  // namespace
}  // namespace wallfollow_rl

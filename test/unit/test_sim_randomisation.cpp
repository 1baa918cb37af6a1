#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/sim_randomisation.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr int kDraws = 4000;
// A share of kDraws coin flips within 4 standard errors (0.5 / sqrt(4000) = 0.008).
constexpr double kShareTolerance = 0.032;

TEST(ValueRange, ParsesBothSpellingsAndRejectsTheRest)
{
  const ValueRange a = parseValueRange("0,0.15", "latency");
  EXPECT_DOUBLE_EQ(a.min, 0.0);
  EXPECT_DOUBLE_EQ(a.max, 0.15);
  const ValueRange b = parseValueRange("[5, 10]", "scan_rate");
  EXPECT_DOUBLE_EQ(b.min, 5.0);
  EXPECT_DOUBLE_EQ(b.max, 10.0);
  for (const char* bad : { "", "0.1", "1,2,3", "a,b", "0.2,0.1", "[0, 1", "0,inf" })
  {
    EXPECT_THROW(parseValueRange(bad, "latency"), std::invalid_argument) << bad;
  }
  try
  {
    parseValueRange("0.2,0.1", "--randomise-latency");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("--randomise-latency"), std::string::npos) << e.what();
  }
}

TEST(SimRandomisation, ProblemsNameTheField)
{
  SimRandomisation r;
  EXPECT_EQ(r.problem(), "");
  EXPECT_EQ(r.describe(), "off");
  EXPECT_FALSE(r.any());
  r.latency = ValueRange{ 0.0, 2.0 };
  EXPECT_EQ(r.problem().rfind("latency:", 0), 0U) << r.problem();
  r.latency = ValueRange{ 0.0, 0.15 };
  r.scan_rate = ValueRange{ 0.0, 10.0 };
  EXPECT_EQ(r.problem().rfind("scan_rate:", 0), 0U) << r.problem();
  r.scan_rate = ValueRange{ 5.0, 10.0 };
  r.dropout = ValueRange{ 0.0, 1.5 };
  EXPECT_EQ(r.problem().rfind("dropout:", 0), 0U) << r.problem();
  r.dropout = ValueRange{ 0.0, 0.05 };
  r.accel_limits = 1.5;
  EXPECT_EQ(r.problem().rfind("accel_limits:", 0), 0U) << r.problem();
  r.accel_limits = 0.5;
  EXPECT_EQ(r.problem(), "");
  SimRandomisation too_late;
  too_late.latency = ValueRange{ 0.0, 2.0 };
  EXPECT_THROW(ConditionSampler(too_late, 1), std::invalid_argument);
}

TEST(ConditionSampler, OffKeepsTheFixedConditions)
{
  ConditionSampler off(SimRandomisation{}, 1);
  EXPECT_FALSE(off.active());
  const EpisodeConditions fixed{ 5.0, 0.1, true, 0.02 };
  const EpisodeConditions c = off.next(fixed);
  EXPECT_EQ(c.scan_rate, 5.0);
  EXPECT_EQ(c.latency, 0.1);
  EXPECT_TRUE(c.accel_limits);
  EXPECT_EQ(c.dropout, 0.02);
}

TEST(ConditionSampler, DrawsWithinTheRangesRepeatablyPerSeed)
{
  SimRandomisation r;
  r.latency = ValueRange{ 0.0, 0.15 };
  r.dropout = ValueRange{ 0.0, 0.05 };
  r.scan_rate = ValueRange{ 5.0, 10.0 };
  r.accel_limits = 0.5;
  ConditionSampler a(r, 7);
  ConditionSampler b(r, 7);
  ConditionSampler other(r, 8);
  int limited = 0;
  int differ = 0;
  double latency_min = 1.0;
  double latency_max = 0.0;
  for (int i = 0; i < kDraws; ++i)
  {
    const EpisodeConditions ca = a.next(EpisodeConditions{});
    const EpisodeConditions cb = b.next(EpisodeConditions{});
    const EpisodeConditions co = other.next(EpisodeConditions{});
    EXPECT_EQ(ca.latency, cb.latency);
    EXPECT_EQ(ca.dropout, cb.dropout);
    EXPECT_EQ(ca.scan_rate, cb.scan_rate);
    EXPECT_EQ(ca.accel_limits, cb.accel_limits);
    differ += ca.latency != co.latency ? 1 : 0;
    ASSERT_GE(ca.latency, 0.0);
    ASSERT_LE(ca.latency, 0.15);
    ASSERT_GE(ca.dropout, 0.0);
    ASSERT_LE(ca.dropout, 0.05);
    ASSERT_GE(ca.scan_rate, 5.0);
    ASSERT_LE(ca.scan_rate, 10.0);
    latency_min = std::min(latency_min, ca.latency);
    latency_max = std::max(latency_max, ca.latency);
    limited += ca.accel_limits ? 1 : 0;
  }
  EXPECT_EQ(differ, kDraws);
  EXPECT_NEAR(static_cast<double>(limited) / kDraws, 0.5, kShareTolerance);
  // Uniform over the range: 4000 draws reach within 1 % of both ends.
  EXPECT_LT(latency_min, 0.0015);
  EXPECT_GT(latency_max, 0.1485);
}

TEST(ConditionSampler, OnlyTheRandomisedValuesChangeAndTheStreamDoesNotDependOnWhich)
{
  SimRandomisation all;
  all.latency = ValueRange{ 0.0, 0.15 };
  all.scan_rate = ValueRange{ 5.0, 10.0 };
  SimRandomisation latency_only;
  latency_only.latency = all.latency;
  ConditionSampler a(all, 3);
  ConditionSampler b(latency_only, 3);
  for (int i = 0; i < 10; ++i)
  {
    const EpisodeConditions ca = a.next(EpisodeConditions{});
    const EpisodeConditions cb = b.next(EpisodeConditions{});
    EXPECT_EQ(ca.latency, cb.latency);
    EXPECT_EQ(cb.scan_rate, 10.0);
    EXPECT_FALSE(cb.accel_limits);
    EXPECT_EQ(cb.dropout, 0.0);
  }
}

TEST(EpisodeConditions, SubstepsSplitTheControlPeriod)
{
  const SimConditions s = EpisodeConditions{ 5.0, 0.1, true, 0.01 }.sim(10);
  EXPECT_DOUBLE_EQ(s.max_substep, 0.02);
  EXPECT_EQ(s.latency, 0.1);
  EXPECT_TRUE(s.accel_limits);
  EXPECT_EQ(s.dropout, 0.01);
}

TEST(SimRandomisation, FillUnsetFromKeepsWhatIsSetAndTakesTheRest)
{
  SimRandomisation mine;
  mine.scan_rate = ValueRange{ 8.0, 9.0 };
  SimRandomisation preset;
  preset.scan_rate = ValueRange{ 5.0, 10.0 };
  preset.latency = ValueRange{ 0.0, 0.1 };
  preset.accel_limits = 0.5;
  mine.fillUnsetFrom(preset);
  ASSERT_TRUE(mine.scan_rate && mine.latency && mine.accel_limits);
  EXPECT_EQ(mine.scan_rate->min, 8.0);
  EXPECT_EQ(mine.latency->max, 0.1);
  EXPECT_EQ(*mine.accel_limits, 0.5);
  EXPECT_FALSE(mine.dropout);
}

}  // namespace
}  // namespace wallfollow_rl

// RecordedActions: pairing of evaluated scans with recorded transitions and commands.
#include <gtest/gtest.h>

#include <cmath>

#include "wallfollow_rl/recorded_actions.hpp"

namespace wallfollow_rl
{

TEST(RecordedActions, TransitionAnswersTheScanBeforeItsStamp)
{
  RecordedActions r;
  r.addScan(1.0, 10, kStraight);
  r.addScan(1.1, 11, kHardLeft);
  // s' of this transition is the scan of 1.1: its action was taken on the scan of 1.0.
  const auto c = r.addTransition(1.1, 10, kStraight);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_DOUBLE_EQ(c[0].stamp, 1.0);
  EXPECT_EQ(c[0].greedy, kStraight);
  // The same scan is not compared twice.
  EXPECT_TRUE(r.addTransition(1.1, 10, kStraight).empty());
  // Arrives before the scan of 1.2 (its s'): it waits for it, then answers the scan of 1.1.
  EXPECT_TRUE(r.addTransition(1.2, 11, kSlightRight).empty());
  const auto d = r.addScan(1.2, 12, kStraight);
  ASSERT_EQ(d.size(), 1U);
  EXPECT_DOUBLE_EQ(d[0].stamp, 1.1);
  EXPECT_EQ(d[0].recorded, kSlightRight);
  EXPECT_EQ(r.compared(), 2);
  EXPECT_EQ(r.agreed(), 1);
  EXPECT_DOUBLE_EQ(r.agreement(), 0.5);
  EXPECT_STREQ(r.source(), "transition");
}

TEST(RecordedActions, StateMismatchIsReportedNotCompared)
{
  RecordedActions r;
  r.addScan(2.0, 5, kStraight);
  r.addScan(2.1, 5, kStraight);
  const auto c = r.addTransition(2.1, 6, kStraight);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_FALSE(c[0].state_matches);
  EXPECT_EQ(r.stateMismatches(), 1);
  EXPECT_EQ(r.compared(), 0);
  EXPECT_TRUE(std::isnan(r.agreement()));
}

TEST(RecordedActions, CommandsAnswerTheLatestScanOnce)
{
  RecordedActions r;
  EXPECT_FALSE(r.addCommand(kStraight).has_value());  // no scan yet
  r.addScan(0.0, 3, kHardRight);
  ASSERT_TRUE(r.addCommand(kHardRight).has_value());
  EXPECT_FALSE(r.addCommand(kHardRight).has_value());  // a second command for the same scan
  r.addScan(0.1, 3, kHardRight);
  r.addScan(0.2, 4, kSlightLeft);  // the scan of 0.1 got no command (e.g. a reset)
  ASSERT_TRUE(r.addCommand(kStraight).has_value());
  EXPECT_EQ(r.compared(), 2);
  EXPECT_EQ(r.agreed(), 1);
  EXPECT_EQ(r.visits(3), 2);
  EXPECT_EQ(r.visits(4), 1);
  EXPECT_STREQ(r.source(), "cmd_vel");
  // Once stamped transitions arrive, commands are ignored.
  r.addScan(0.3, 4, kSlightLeft);
  r.addTransition(0.4, 4, kSlightLeft);
  r.addScan(0.4, 4, kSlightLeft);
  EXPECT_FALSE(r.addCommand(kSlightLeft).has_value());
}

TEST(RecordedActions, ReportHoldsTheHistogram)
{
  RecordedActions r;
  r.addScan(0.0, 0, kHardLeft);
  r.addTransition(0.1, 0, kHardLeft);
  r.addScan(0.1, 0, kHardLeft);
  const std::string y = r.reportYaml("t.yaml");
  EXPECT_NE(y.find("agreement: 1\n"), std::string::npos) << y;
  EXPECT_NE(y.find("\"" + paperStateSpace().label(0) + "\": 2"), std::string::npos) << y;
}

}  // namespace wallfollow_rl

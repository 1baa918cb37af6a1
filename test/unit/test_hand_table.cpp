#include <gtest/gtest.h>

#include <string>

#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/q_table_file.hpp"

namespace wallfollow_rl
{
namespace
{
int stateOf(const std::string& label)
{
  const int s = paperStateSpace().fromLabel(label);
  EXPECT_GE(s, 0) << label;
  return s;
}

TEST(HandTable, RulesOfSpecSection4)
{
  EXPECT_EQ(handWrittenAction(stateOf("right=good front=close diag=close left=far")), kHardLeft);
  EXPECT_EQ(handWrittenAction(stateOf("right=far front=close diag=far left=close")), kHardLeft);
  EXPECT_EQ(handWrittenAction(stateOf("right=close front=far diag=close left=far")), kSlightLeft);
  EXPECT_EQ(handWrittenAction(stateOf("right=tilted_close front=medium diag=close left=far")), kSlightLeft);
  EXPECT_EQ(handWrittenAction(stateOf("right=good front=far diag=far left=close")), kStraight);
  EXPECT_EQ(handWrittenAction(stateOf("right=tilted_far front=far diag=close left=far")), kSlightRight);
  EXPECT_EQ(handWrittenAction(stateOf("right=far front=medium diag=far left=far")), kHardRight);
}

TEST(HandTable, TableIsOneHotAndMatchesTheCommittedFile)
{
  const QTableFile f = handWrittenTable("0.1.0");
  EXPECT_EQ(f.metadata.algorithm, "hand_written");
  for (int s = 0; s < kNumStates; ++s)
  {
    for (int a = 0; a < kNumActions; ++a)
    {
      EXPECT_EQ(f.table.at(s, a), a == handWrittenAction(s) ? 1.0 : 0.0);
    }
  }
  const QTableFile committed = loadQTable(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/hand_table.yaml");
  EXPECT_TRUE(committed.table == f.table);
  EXPECT_EQ(committed.metadata.algorithm, "hand_written");
}

}  // namespace
}  // namespace wallfollow_rl

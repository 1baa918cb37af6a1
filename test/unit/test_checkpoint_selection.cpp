// Checkpoint selection: the order of checkpoints, and a selector that keeps the table that drives
// best, whatever order the checkpoints come in.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/checkpoint_selection.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/hand_table.hpp"

namespace wf = wallfollow_rl;

namespace
{
wf::SuiteFigures figures(int crash_free, double band)
{
  wf::SuiteFigures f;
  f.starts = 10;
  f.crash_free = crash_free;
  f.band = band;
  return f;
}

// A table of the paper's 60 states that drives straight on whatever it sees: into the next wall.
wf::QTableFile alwaysStraight()
{
  wf::QTableFile file;
  for (int s = 0; s < file.table.numStates(); ++s)
    file.table.at(s, wf::kStraight) = 1.0;
  return file;
}

class Selection : public ::testing::Test
{
protected:
  // paper.yaml: 8 starts, each with a wall ahead within 60 s of driving straight.
  Selection() : world_(wf::loadWorld(std::string(WORLDS_DIR) + "/paper.yaml")) {}

  wf::CheckpointSelector selector()
  {
    return wf::CheckpointSelector({ world_ }, wf::inProcessConfig(5, true), wf::AgentConfig(), 60.0);
  }

  wf::World world_;
};
}  // namespace

TEST(CheckpointOrder, FewerCollisionsFirstThenTimeInBand)
{
  EXPECT_TRUE(wf::betterCheckpoint(figures(9, 0.1), figures(8, 0.9)));
  EXPECT_FALSE(wf::betterCheckpoint(figures(8, 0.9), figures(9, 0.1)));
  EXPECT_TRUE(wf::betterCheckpoint(figures(9, 0.6), figures(9, 0.5)));
  // A tie is not better: the earlier checkpoint stays.
  EXPECT_FALSE(wf::betterCheckpoint(figures(9, 0.5), figures(9, 0.5)));
}

wf::CheckpointScore scored(int episode, int crash_free, double band)
{
  wf::CheckpointScore s;
  s.episode = episode;
  s.figures = figures(crash_free, band);
  return s;
}

TEST(CheckpointChoice, WithoutAMarginTheMostCrashFreeWins)
{
  const std::vector<wf::CheckpointScore> scores{ scored(100, 8, 0.9), scored(200, 10, 0.2), scored(300, 10, 0.3),
                                                 scored(400, 10, 0.3), scored(500, 9, 0.8) };
  EXPECT_EQ(wf::chooseCheckpoint(scores, 0.0), 2U);  // 10 starts, then the band; a tie keeps 300
  for (std::size_t i = 0; i < scores.size(); ++i)  // the same as betterCheckpoint's order
    EXPECT_FALSE(wf::betterCheckpoint(scores[i].figures, scores[2].figures)) << i;
}

TEST(CheckpointChoice, AMarginLetsANearlyAsSafeTableWinOnBand)
{
  const std::vector<wf::CheckpointScore> scores{ scored(100, 8, 0.9), scored(200, 10, 0.2), scored(300, 9, 0.7),
                                                 scored(400, 9, 0.7) };
  // 10 starts: a margin of 0.1 allows one start fewer, 0.19 still one, 0.2 two.
  EXPECT_EQ(wf::chooseCheckpoint(scores, 0.1), 2U);   // 9 crash-free at 70 % beats 10 at 20 %; 300 before 400
  EXPECT_EQ(wf::chooseCheckpoint(scores, 0.19), 2U);
  EXPECT_EQ(wf::chooseCheckpoint(scores, 0.2), 0U);   // 8 of 10 now competes, and keeps the most in band
  EXPECT_EQ(wf::chooseCheckpoint(scores, 0.05), 1U);  // less than one start: as without a margin
  EXPECT_EQ(wf::chooseCheckpoint({ scored(100, 0, 0.5) }, 1.0), 0U);
}

TEST(CheckpointChoice, ASecondJudgeRanksTheCandidatesWithinTheMargin)
{
  std::vector<wf::CheckpointScore> scores{ scored(100, 10, 0.9), scored(200, 9, 0.5), scored(300, 9, 0.8),
                                           scored(400, 7, 0.9) };
  EXPECT_EQ(wf::withinMargin(scores, 0.0), (std::vector<std::size_t>{ 0 }));
  EXPECT_EQ(wf::withinMargin(scores, 0.1), (std::vector<std::size_t>{ 0, 1, 2 }));
  EXPECT_THROW(wf::chooseRobust(scores, 0.1), std::invalid_argument);  // none judged
  scores[0].robust = figures(4, 0.3);
  scores[1].robust = figures(8, 0.2);
  scores[2].robust = figures(8, 0.4);
  scores[3].robust = figures(10, 0.9);  // outside the margin: it does not compete
  // 200 and 300 drive 8 under the second judge's conditions; 300 keeps more in band as first judged.
  EXPECT_EQ(wf::chooseRobust(scores, 0.1), 2U);
  scores[2].figures.band = 0.5;
  EXPECT_EQ(wf::chooseRobust(scores, 0.1), 1U);  // a tie keeps the earlier
  EXPECT_EQ(wf::chooseRobust(scores, 0.0), 0U);  // the safest alone
  const std::string note = wf::selectionNote(scores[1], 4, 100, 100, 150.0, "w", 0.1, "100 ms latency");
  EXPECT_NE(note.find("(of those within 10 % of the starts of the safest, the most crash-free with 100 ms latency: 8)"),
            std::string::npos)
      << note;
}

TEST(CheckpointChoice, RejectsNothingToChooseAndABadMargin)
{
  EXPECT_THROW(wf::chooseCheckpoint({}, 0.0), std::invalid_argument);
  EXPECT_THROW(wf::chooseCheckpoint({ scored(100, 1, 0.5) }, -0.1), std::invalid_argument);
  EXPECT_THROW(wf::chooseCheckpoint({ scored(100, 1, 0.5) }, 1.1), std::invalid_argument);
  EXPECT_THROW(wf::chooseCheckpoint({ scored(100, 1, 0.5) }, std::nan("")), std::invalid_argument);
}

TEST(CheckpointChoice, TheNoteNamesTheRuleOnlyWithAMargin)
{
  const wf::CheckpointScore best = scored(2900, 9, 0.738);
  const std::string plain = wf::selectionNote(best, 16, 100, 1500, 150.0, "gen:3000-3019");
  EXPECT_EQ(plain, "episode 2900, best of 16 checkpoints (every 100 episodes from 1500) and their mean and vote "
                   "driven greedily for 150 s from the 10 starts of gen:3000-3019: 9 crash-free, 73.8 % in band");
  EXPECT_EQ(wf::selectionNote(best, 16, 100, 1500, 150.0, "gen:3000-3019", 0.03),
            plain + " (the most in band of those within 3 % of the starts of the safest)");
  wf::CheckpointScore mean = scored(3000, 9, 0.8);
  mean.kind = "mean";
  EXPECT_EQ(wf::selectionNote(mean, 16, 100, 1500, 150.0, "gen:3000-3019").rfind("the mean of the checkpoints, best of 16 ", 0),
            0U);
}

namespace
{
wf::QTableFile withRow(int episode, int state, const wf::ActionValues& q)
{
  wf::QTableFile file;
  file.metadata.episodes_done = episode;
  file.table.row(state) = q;
  file.extra_tables["q_a"] = file.table;
  return file;
}
}  // namespace

TEST(CheckpointCombination, TheMeanAveragesEveryValue)
{
  const std::vector<wf::QTableFile> tables{ withRow(100, 3, { 1, 2, 3, 4, 5 }), withRow(200, 3, { 3, 2, 1, 0, -1 }),
                                            withRow(300, 7, { 6, 0, 0, 0, 0 }) };
  const wf::QTableFile mean = wf::combineCheckpoints(tables, "mean");
  EXPECT_EQ(mean.metadata.episodes_done, 300);  // the last table's metadata
  EXPECT_TRUE(mean.extra_tables.empty());
  const wf::ActionValues row3{ 4.0 / 3, 4.0 / 3, 4.0 / 3, 4.0 / 3, 4.0 / 3 };
  for (int a = 0; a < wf::kNumActions; ++a)
  {
    EXPECT_DOUBLE_EQ(mean.table.at(3, a), row3[static_cast<std::size_t>(a)]) << a;
    EXPECT_DOUBLE_EQ(mean.table.at(7, a), a == 0 ? 2.0 : 0.0) << a;
    EXPECT_DOUBLE_EQ(mean.table.at(0, a), 0.0) << a;
  }
}

TEST(CheckpointCombination, TheVoteTakesTheActionMostCheckpointsTake)
{
  // State 3: two checkpoints take action 1 narrowly, one takes action 4 by far: the mean prefers 4,
  // the vote 1, one above the mean's best. State 5: untouched rows (all 0) do not vote, so the one
  // checkpoint that learned it decides. State 6: a tie of votes goes to the larger mean value.
  std::vector<wf::QTableFile> tables{ withRow(100, 3, { 0, 1.0, 0.9, 0, 0 }), withRow(200, 3, { 0, 1.0, 0.9, 0, 0 }),
                                      withRow(300, 3, { 0, 0, 0, 0, 9.0 }) };
  tables[2].table.row(5) = { 0, 0, -1.0, 0.5, 0 };
  tables[0].table.row(6) = { 2.0, 0, 0, 0, 0 };
  tables[1].table.row(6) = { 0, 0, 0, 3.0, 0 };
  const wf::QTableFile vote = wf::combineCheckpoints(tables, "vote");
  const wf::QTableFile mean = wf::combineCheckpoints(tables, "mean");
  EXPECT_EQ(wf::greedyAction(mean.table.row(3)), 4);
  EXPECT_EQ(wf::greedyAction(vote.table.row(3)), 1);
  EXPECT_DOUBLE_EQ(vote.table.at(3, 1), 3.0 + 1.0);  // the mean's best (9 / 3) plus one
  EXPECT_DOUBLE_EQ(vote.table.at(3, 4), mean.table.at(3, 4));
  EXPECT_EQ(wf::greedyAction(vote.table.row(5)), 3);
  EXPECT_EQ(vote.table.row(5), mean.table.row(5));  // already the mean's greedy action: unchanged
  EXPECT_EQ(wf::greedyAction(vote.table.row(6)), 3);  // 1 vote each; mean 1.0 beats 0.67
  EXPECT_EQ(vote.table.row(0), mean.table.row(0));

  EXPECT_THROW(wf::combineCheckpoints({}, "mean"), std::invalid_argument);
  EXPECT_THROW(wf::combineCheckpoints(tables, "median"), std::invalid_argument);
  tables.push_back(withRow(400, 0, {}));
  tables.back().table = wf::QTable(180);
  EXPECT_THROW(wf::combineCheckpoints(tables, "vote"), std::invalid_argument);
}

TEST_F(Selection, KeepsTheTableThatDrivesWithoutACollision)
{
  wf::CheckpointSelector s = selector();
  EXPECT_EQ(s.startCount(), 8);
  EXPECT_FALSE(s.hasBest());
  const wf::QTableFile hand = wf::handWrittenTable("test");

  const wf::CheckpointScore bad = s.score(100, alwaysStraight());
  EXPECT_EQ(bad.figures.starts, 8);
  EXPECT_EQ(bad.figures.crash_free, 0);
  ASSERT_TRUE(s.hasBest());
  EXPECT_EQ(s.bestScore().episode, 100);

  const wf::CheckpointScore good = s.score(200, hand);
  EXPECT_EQ(good.figures.crash_free, 8);
  EXPECT_GT(good.figures.band, 0.0);
  EXPECT_EQ(s.bestScore().episode, 200);

  s.score(300, alwaysStraight());
  EXPECT_EQ(s.bestScore().episode, 200);
  EXPECT_EQ(s.bestTable().table.row(0), hand.table.row(0));
  ASSERT_EQ(s.scores().size(), 3U);
  EXPECT_EQ(s.scores()[2].episode, 300);
  EXPECT_EQ(s.scores()[2].figures.crash_free, 0);

  // The same table scores the same each time: every check starts fresh simulators.
  const wf::CheckpointScore again = s.score(400, hand);
  EXPECT_EQ(again.figures.crash_free, good.figures.crash_free);
  EXPECT_DOUBLE_EQ(again.figures.band, good.figures.band);
  EXPECT_DOUBLE_EQ(again.figures.error, good.figures.error);
  EXPECT_EQ(s.bestScore().episode, 200);  // a tie keeps the earlier one

  // The mean and the vote of the checkpoints compete as two more candidates, after the last one.
  // Three of five are the hand table: both take its greedy actions, and drive as well as it does;
  // the earlier candidate (episode 200) keeps the tie.
  s.score(500, hand);
  const std::vector<wf::CheckpointScore> combined = s.scoreCombinations();
  ASSERT_EQ(combined.size(), 2U);
  EXPECT_EQ(combined[0].kind, "mean");
  EXPECT_EQ(combined[1].kind, "vote");
  EXPECT_EQ(combined[0].episode, 500);
  ASSERT_EQ(s.scores().size(), 7U);
  EXPECT_EQ(s.scores()[5].kind, "mean");
  EXPECT_EQ(s.scores()[4].kind, "checkpoint");
  EXPECT_EQ(combined[0].figures.crash_free, good.figures.crash_free);
  EXPECT_EQ(combined[1].figures.crash_free, good.figures.crash_free);
  EXPECT_DOUBLE_EQ(combined[1].figures.band, good.figures.band);
  EXPECT_EQ(s.bestScore().episode, 200);
  EXPECT_EQ(s.bestScore().kind, "checkpoint");
  EXPECT_THROW(s.scoreCombinations(), std::logic_error);  // once
  EXPECT_EQ(wf::selectionCsvRow(combined[0]).find(",mean\n") != std::string::npos, true);
}

TEST_F(Selection, ThreadsDriveTheStartsSideBySideToTheSameScores)
{
  // Two worlds, so that the starts of one drive are split across worlds and threads; the hand table
  // and one that crashes, so that some starts end early and the threads' shares differ.
  const wf::World inside = wf::loadWorld(std::string(WORLDS_DIR) + "/inside_corner.yaml");
  const wf::QTableFile hand = wf::handWrittenTable("test");
  std::vector<std::vector<wf::CheckpointScore>> runs;
  for (const int threads : { 1, 2, 3, 16 })
  {
    wf::CheckpointSelector s({ world_, inside }, wf::inProcessConfig(5, true), wf::AgentConfig(), 30.0, 0.0, threads);
    s.score(100, hand);
    s.score(200, alwaysStraight());
    runs.push_back(s.scores());
  }
  for (std::size_t r = 1; r < runs.size(); ++r)
  {
    for (std::size_t i = 0; i < runs[0].size(); ++i)
    {
      const wf::SuiteFigures& a = runs[0][i].figures;
      const wf::SuiteFigures& b = runs[r][i].figures;
      EXPECT_EQ(a.starts, b.starts);
      EXPECT_EQ(a.crash_free, b.crash_free);
      EXPECT_EQ(a.laps, b.laps);
      // Bit for bit: the outcomes are added up in the starts' order, whoever drove them.
      EXPECT_EQ(a.band, b.band) << "run " << r << " score " << i;
      EXPECT_EQ(a.error, b.error) << "run " << r << " score " << i;
    }
  }
  EXPECT_GT(runs[0][0].figures.crash_free, runs[0][1].figures.crash_free);
}

TEST_F(Selection, RejectsWhatCannotBeScored)
{
  EXPECT_THROW(wf::CheckpointSelector({}, wf::inProcessConfig(1, true), wf::AgentConfig(), 30.0),
               std::invalid_argument);
  EXPECT_THROW(wf::CheckpointSelector({ world_ }, wf::inProcessConfig(1, true), wf::AgentConfig(), 30.0, 2.0),
               std::invalid_argument);
  EXPECT_THROW(wf::CheckpointSelector({ world_ }, wf::inProcessConfig(1, true), wf::AgentConfig(), 0.0),
               std::invalid_argument);
  wf::World empty = world_;
  empty.starts.clear();
  EXPECT_THROW(wf::CheckpointSelector({ empty }, wf::inProcessConfig(1, true), wf::AgentConfig(), 30.0),
               std::invalid_argument);
}

TEST(SelectionSchedule, TakesACheckpointEveryNFromTheMiddleAndAfterTheLast)
{
  const wf::SelectionSchedule recipe(100, -1, 3000);  // the package default's
  EXPECT_EQ(recipe.from, 1500);
  EXPECT_EQ(recipe.checkpoints, 16);
  EXPECT_EQ(recipe.every, 100);
  EXPECT_FALSE(recipe.due(1400));
  EXPECT_TRUE(recipe.due(1500));
  EXPECT_FALSE(recipe.due(1550));
  EXPECT_TRUE(recipe.due(3000));
  const wf::SelectionSchedule odd(5, -1, 12);  // 10 and the last, 12
  EXPECT_EQ(odd.checkpoints, 2);
  EXPECT_TRUE(odd.due(10));
  EXPECT_TRUE(odd.due(12));
  EXPECT_FALSE(odd.due(11));
  EXPECT_EQ(wf::SelectionSchedule(10, 10, 40).checkpoints, 4);
}

TEST(SelectionSchedule, FewerThanTwoCheckpointsLeaveNothingToChooseAndTurnItOff)
{
  // A short run of a preset that selects (20 episodes, a checkpoint every 100): only the last.
  const wf::SelectionSchedule short_run(100, -1, 20);
  EXPECT_EQ(short_run.checkpoints, 1);
  EXPECT_EQ(short_run.asked, 100);
  EXPECT_EQ(short_run.every, 0);
  for (int e = 0; e <= 20; ++e)
    EXPECT_FALSE(short_run.due(e)) << e;
  const wf::SelectionSchedule none(0, -1, 3000);
  EXPECT_EQ(none.checkpoints, 0);
  EXPECT_EQ(none.every, 0);
}

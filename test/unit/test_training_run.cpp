// TrainingRun: the one resolution of a run's recipe, and a run's files whoever drives it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "wallfollow_rl/builtin_strategies.hpp"
#include "wallfollow_rl/training_run.hpp"
#include "wallfollow_rl/world_list.hpp"

namespace wf = wallfollow_rl;
namespace fs = std::filesystem;

namespace
{
wf::TrainingRecipe recipe()
{
  wf::TrainingRecipe r;
  r.episodes = 3000;
  r.select_every = 100;
  r.select_margin = 0.0;
  r.world = "training";
  r.select_worlds = "gen:3000";
  return r;
}

wf::TrainingAsk askWithOut()
{
  wf::TrainingAsk ask;
  ask.out = "/tmp/somewhere";
  return ask;
}

std::vector<std::string> lines(const fs::path& path)
{
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}
}  // namespace

TEST(ResolveTrainingPlan, TheRecipeFillsWhatTheDriverLeavesUnset)
{
  std::vector<std::string> notes;
  const wf::TrainingPlan plan = wf::resolveTrainingPlan(recipe(), askWithOut(), &notes);
  EXPECT_EQ(plan.episodes, 3000);
  EXPECT_EQ(plan.select_every, 100);
  EXPECT_EQ(plan.select_margin, 0.0);
  EXPECT_EQ(plan.world, "training");
  EXPECT_EQ(plan.select_worlds, "gen:3000");
  EXPECT_TRUE(notes.empty());
}

TEST(ResolveTrainingPlan, WhatTheDriverWasToldWins)
{
  wf::TrainingAsk ask = askWithOut();
  ask.episodes = 400;
  ask.select_every = 50;
  ask.select_margin = 0.5;
  ask.world = "paper";
  ask.select_worlds = "straight";
  std::vector<std::string> notes;
  const wf::TrainingPlan plan = wf::resolveTrainingPlan(recipe(), ask, &notes);
  EXPECT_EQ(plan.episodes, 400);
  EXPECT_EQ(plan.select_every, 50);
  EXPECT_EQ(plan.select_margin, 0.5);
  EXPECT_EQ(plan.world, "paper");
  EXPECT_EQ(plan.select_worlds, "straight");
}

TEST(ResolveTrainingPlan, AShortRunsSelectionIsOffWithALineSayingWhy)
{
  wf::TrainingAsk ask = askWithOut();
  ask.episodes = 20;
  std::vector<std::string> notes;
  const wf::TrainingPlan plan = wf::resolveTrainingPlan(recipe(), ask, &notes);
  EXPECT_EQ(plan.select_every, 0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("checkpoint selection off: 20 episodes hold 1 checkpoint(s) of every 100"), std::string::npos)
      << notes[0];
}

TEST(ResolveTrainingPlan, ThePresetsSelectionIsOffWithoutAnOutputFolderButAnAskedOneIsNot)
{
  std::vector<std::string> notes;
  EXPECT_EQ(wf::resolveTrainingPlan(recipe(), wf::TrainingAsk(), &notes).select_every, 0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("the preset's checkpoint selection (select_every 100) is off without out"),
            std::string::npos)
      << notes[0];
  wf::TrainingAsk ask;
  ask.select_every = 100;
  EXPECT_EQ(wf::resolveTrainingPlan(recipe(), ask, &notes).select_every, 100);
}

TEST(ResolveTrainingPlan, WithoutAWorldAnEvaluationIsOfPaperAndALearnerWithoutAPresetHasNone)
{
  std::vector<std::string> notes;
  wf::TrainingAsk evaluation;
  evaluation.episodes = 0;
  EXPECT_EQ(wf::resolveTrainingPlan(recipe(), evaluation, &notes).world, "paper");
  EXPECT_EQ(wf::resolveTrainingPlan(wf::TrainingRecipe(), wf::TrainingAsk(), &notes).world, "paper");
  wf::TrainingAsk no_preset;
  no_preset.world_defaults_to_paper = false;
  EXPECT_EQ(wf::resolveTrainingPlan(wf::TrainingRecipe(), no_preset, &notes).world, "");
  EXPECT_EQ(wf::resolveTrainingPlan(wf::TrainingRecipe(), no_preset, &notes).select_worlds, wf::kDefaultSelectWorlds);
}

TEST(ResolveTrainingPlan, ThePresetDrawsOnlyTheConditionsTheDriverNeitherFixesNorDraws)
{
  wf::TrainingRecipe r = recipe();
  r.randomise.latency = wf::ValueRange{ 0.0, 0.1 };
  r.randomise.dropout = wf::ValueRange{ 0.0, 0.2 };
  r.randomise.accel_limits = 0.5;
  wf::TrainingAsk ask = askWithOut();
  ask.conditions.latency = 0.05;
  ask.randomise.dropout = wf::ValueRange{ 0.3, 0.4 };
  std::vector<std::string> notes;
  const wf::TrainingPlan plan = wf::resolveTrainingPlan(r, ask, &notes);
  EXPECT_FALSE(plan.randomise.latency);
  ASSERT_TRUE(plan.randomise.dropout);
  EXPECT_EQ(plan.randomise.dropout->min, 0.3);
  ASSERT_TRUE(plan.randomise.accel_limits);
  EXPECT_EQ(*plan.randomise.accel_limits, 0.5);
  ask.no_randomise = true;
  EXPECT_FALSE(wf::resolveTrainingPlan(r, ask, &notes).randomise.accel_limits);
}

TEST(ResolveTrainingPlan, ThePresetsConditionsAreHeldUnlessTheDriverHoldsItsOwnAndAreNeverDrawn)
{
  wf::TrainingRecipe r = recipe();
  r.conditions.latency = 0.1;
  r.conditions.accel_limits = true;
  r.randomise.latency = wf::ValueRange{ 0.0, 0.15 };
  r.randomise.accel_limits = 0.5;
  r.randomise.scan_rate = wf::ValueRange{ 5.0, 10.0 };
  std::vector<std::string> notes;
  const wf::TrainingPlan plan = wf::resolveTrainingPlan(r, askWithOut(), &notes);
  ASSERT_TRUE(plan.conditions.latency && plan.conditions.accel_limits);
  EXPECT_EQ(*plan.conditions.latency, 0.1);
  EXPECT_TRUE(*plan.conditions.accel_limits);
  EXPECT_FALSE(plan.conditions.dropout || plan.conditions.scan_rate);
  const wf::EpisodeConditions held = plan.conditions.over();
  EXPECT_EQ(held.latency, 0.1);
  EXPECT_TRUE(held.accel_limits);
  EXPECT_EQ(held.dropout, 0.0);
  EXPECT_EQ(held.scan_rate, 10.0);
  // A held condition is not drawn; the others are, as the preset says.
  EXPECT_FALSE(plan.randomise.latency);
  EXPECT_FALSE(plan.randomise.accel_limits);
  ASSERT_TRUE(plan.randomise.scan_rate);
  EXPECT_EQ(plan.randomise.scan_rate->min, 5.0);
  EXPECT_TRUE(notes.empty());

  // The driver's value wins, with one note naming the preset's; the same value says nothing.
  wf::TrainingAsk ask = askWithOut();
  ask.conditions.latency = 0.2;
  ask.conditions.accel_limits = true;
  ask.conditions.scan_rate = 5.0;
  const wf::TrainingPlan told = wf::resolveTrainingPlan(r, ask, &notes);
  EXPECT_EQ(*told.conditions.latency, 0.2);
  EXPECT_TRUE(*told.conditions.accel_limits);
  EXPECT_EQ(*told.conditions.scan_rate, 5.0);
  EXPECT_FALSE(told.randomise.scan_rate);  // held by the driver: not drawn either
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_EQ(notes[0], "latency 0.2 as told, not the preset's training.conditions.latency 0.1");

  // --no-randomise leaves the conditions: they are no draws.
  ask = askWithOut();
  ask.no_randomise = true;
  notes.clear();
  const wf::TrainingPlan undrawn = wf::resolveTrainingPlan(r, ask, &notes);
  EXPECT_FALSE(undrawn.randomise.any());
  ASSERT_TRUE(undrawn.conditions.latency);
  EXPECT_EQ(*undrawn.conditions.latency, 0.1);
  EXPECT_TRUE(*undrawn.conditions.accel_limits);

  // A draw the driver asks for itself still draws over the preset's held value.
  ask = askWithOut();
  ask.randomise.latency = wf::ValueRange{ 0.0, 0.05 };
  const wf::TrainingPlan drawn = wf::resolveTrainingPlan(r, ask, &notes);
  ASSERT_TRUE(drawn.randomise.latency);
  EXPECT_EQ(drawn.randomise.latency->max, 0.05);
  EXPECT_EQ(*drawn.conditions.latency, 0.1);
}

class TrainingRunFiles : public ::testing::Test
{
protected:
  TrainingRunFiles()
    : dir_(fs::temp_directory_path() / ("test_training_run_" + std::to_string(::getpid()))),
      world_(wf::loadWorld(std::string(WORLDS_DIR) + "/paper.yaml"))
  {
    fs::remove_all(dir_);
    config_.episode.time_limit = 20.0;  // short episodes: the files are the point, not the table
    config_.episode.stuck_time = 20.0;
    std::shared_ptr<wf::UpdateStrategy> strategy = wf::createBuiltinStrategy("q_learning");
    strategy->initialize("q_learning", wf::StrategyParams());
    agent_ = std::make_shared<wf::Agent>(config_, strategy);
    ip_ = wf::inProcessConfig(1, true);
    metadata_.algorithm = "q_learning";
  }
  ~TrainingRunFiles() override
  {
    fs::remove_all(dir_);
  }

  wf::TrainingPlan plan(int episodes, int select_every) const
  {
    wf::TrainingPlan p;
    p.episodes = episodes;
    p.world = "paper";
    p.select_every = select_every;
    p.select_from = 2;
    p.select_worlds = "paper";
    p.select_seconds = 5.0;
    return p;
  }
  wf::TrainingOutput output(bool resumable) const
  {
    wf::TrainingOutput o;
    o.out = dir_.string();
    o.worlds_dir = WORLDS_DIR;
    o.resumable = resumable;
    return o;
  }

  fs::path dir_;
  wf::World world_;
  wf::AgentConfig config_;
  std::shared_ptr<wf::Agent> agent_;
  wf::InProcessConfig ip_;
  wf::QTableMetadata metadata_;
  std::vector<std::string> log_;
};

TEST_F(TrainingRunFiles, ASecondJudgeDrivesTheCandidatesWithinTheMarginUnderItsConditions)
{
  wf::TrainingPlan p = plan(6, 2);
  p.select_margin = 1.0;  // every candidate competes
  p.select_robust_to.latency = 0.1;
  p.select_robust_to.accel_limits = true;
  EXPECT_EQ(wf::describeConditions(p.select_robust_to), "100 ms latency and the acceleration limits");
  wf::TrainingRun run(p, output(false), *agent_, metadata_, ip_, 0,
                      [this](const std::string& line) { log_.push_back(line); });
  wf::InProcessEpisodes source({ world_ }, ip_, agent_, wf::StartSelector::Mode::kCycle, 1);
  run.train(source, [](const wf::EpisodeSummary&) {});
  run.writeLastTable();
  const wf::QTableFile chosen = run.choose();
  // 3 checkpoints, their mean and vote, all within a margin of 1, all driven again.
  EXPECT_EQ(lines(dir_ / "selection_robust.csv").size(), 6u);
  // 3 checkpoint lines, 2 for the mean and the vote, one announcing the second judge, 5 of it.
  ASSERT_EQ(log_.size(), 11u);
  EXPECT_EQ(log_[5].rfind("selection: 5 candidates within the margin driven again with 100 ms latency and the "
                          "acceleration limits; ",
                          0),
            0u)
      << log_[5];
  EXPECT_NE(log_[5].find(" so far, ETA "), std::string::npos) << log_[5];
  EXPECT_NE(log_.back().find("selection: with 100 ms latency and the acceleration limits, the "), std::string::npos)
      << log_.back();
  EXPECT_NE(chosen.metadata.selection.find("the most crash-free with 100 ms latency and the acceleration limits: "),
            std::string::npos)
      << chosen.metadata.selection;
}

TEST_F(TrainingRunFiles, ARunThatSelectsKeepsItsCheckpointsTheLastTableAndTheChoice)
{
  wf::TrainingRun run(plan(6, 2), output(false), *agent_, metadata_, ip_, 0,
                      [this](const std::string& line) { log_.push_back(line); });
  ASSERT_TRUE(run.selects());
  wf::InProcessEpisodes source({ world_ }, ip_, agent_, wf::StartSelector::Mode::kCycle, 1);
  int seen = 0;
  run.train(source, [&seen](const wf::EpisodeSummary& s) { EXPECT_EQ(s.episode, ++seen); });
  EXPECT_EQ(seen, 6);
  EXPECT_TRUE(run.trained());
  EXPECT_EQ(lines(dir_ / "episodes.csv").size(), 7u);  // the header and a row per episode
  for (const int e : { 2, 4, 6 })
    EXPECT_TRUE(fs::exists(dir_ / wf::checkpointFileName(e))) << e;
  EXPECT_FALSE(fs::exists(dir_ / "checkpoint.yaml"));  // not resumable
  run.writeLastTable();
  EXPECT_TRUE(fs::exists(dir_ / "q_table_last.yaml"));
  EXPECT_FALSE(fs::exists(dir_ / "q_table.yaml"));  // until the choice
  EXPECT_FALSE(run.finalTableWritten());
  const wf::QTableFile chosen = run.choose();
  EXPECT_NE(chosen.metadata.selection.find("best of 3 checkpoints (every 2 episodes from 2)"), std::string::npos)
      << chosen.metadata.selection;
  EXPECT_EQ(wf::loadQTable((dir_ / "q_table.yaml").string()).metadata.selection, chosen.metadata.selection);
  EXPECT_EQ(lines(dir_ / "selection.csv").size(), 6u);  // the header, 3 checkpoints, their mean and vote
  EXPECT_EQ(log_.size(), 5u);                           // a line per scored candidate
  EXPECT_TRUE(run.finalTableWritten());
  EXPECT_EQ(wf::loadQTable((dir_ / "q_table_last.yaml").string()).metadata.episodes_done, 6);
  // Resumed after its last episode, the run has nothing left to do, whichever checkpoint won, and
  // touches no file.
  wf::TrainingOutput resumed = output(false);
  resumed.resume = true;
  const auto rows = lines(dir_ / "episodes.csv");
  wf::TrainingRun again(plan(6, 2), resumed, *agent_, metadata_, ip_, 6, [](const std::string&) {});
  EXPECT_TRUE(again.trained());
  EXPECT_TRUE(again.finalTableWritten());
  EXPECT_EQ(lines(dir_ / "episodes.csv"), rows);
}

TEST_F(TrainingRunFiles, AStopSavesTheTableOfTheLastFinishedEpisodeAndAResumeKeepsItsRows)
{
  {
    wf::TrainingRun run(plan(4, 0), output(true), *agent_, metadata_, ip_, 0,
                        [](const std::string&) {});
    wf::InProcessEpisodes source({ world_ }, ip_, agent_, wf::StartSelector::Mode::kCycle, 1);
    run.episodeEnded(source.runEpisode(1, 4));
    run.episodeEnded(source.runEpisode(2, 4));
    const wf::EpisodeSummary& partial = source.runEpisode(3, 4);
    run.stopDuring(&partial);  // as if episode 3 were cut short
    EXPECT_EQ(lines(dir_ / "episodes.csv").size(), 4u);
    EXPECT_EQ(wf::loadQTable((dir_ / "q_table.yaml").string()).metadata.episodes_done, 2);
    EXPECT_EQ(wf::loadQTable((dir_ / "checkpoint.yaml").string()).metadata.episodes_done, 2);
  }
  wf::TrainingOutput resumed = output(true);
  resumed.resume = true;
  std::vector<std::string> log;
  wf::TrainingRun run(plan(4, 0), resumed, *agent_, metadata_, ip_, 2,
                      [&log](const std::string& line) { log.push_back(line); });
  EXPECT_EQ(run.nextEpisode(), 3);
  EXPECT_EQ(lines(dir_ / "episodes.csv").size(), 3u);  // episode 3's row runs again
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("dropped 1 rows"), std::string::npos) << log[0];
}

TEST_F(TrainingRunFiles, ASelectionWorldThatCannotBeReadFailsTheRunNamingTheSetting)
{
  wf::TrainingPlan p = plan(6, 2);
  p.select_worlds = "nosuchworld";
  wf::TrainingOutput o = output(false);
  o.select_worlds_name = "--select-worlds";
  try
  {
    wf::TrainingRun run(p, o, *agent_, metadata_, ip_, 0, [](const std::string&) {});
    FAIL() << "no error";
  }
  catch (const std::exception& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("--select-worlds: ", 0), 0u) << e.what();
  }
}

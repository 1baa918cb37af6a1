// OfflineLearner: one sweep over an online run's recorded steps makes the online run's table.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "scan_fixtures.hpp"
#include "wallfollow_rl/builtin_strategies.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/offline_learner.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kEpsilon = 0.3;  // fixed over the run, so Expected SARSA's pi is known offline
constexpr double kPeriod = 0.1;   // s between scans

std::shared_ptr<UpdateStrategy> makeStrategy(const std::string& name)
{
  std::shared_ptr<UpdateStrategy> s(createBuiltinStrategy(name));
  s->initialize(name, StrategyParams());
  return s;
}

AgentConfig agentConfig(DecisionMode decision, DiscountMode discount = DiscountMode::kPerScan)
{
  AgentConfig c;
  c.decision = decision;
  c.discount = discount;
  c.exploration.epsilon_start = kEpsilon;
  c.exploration.epsilon_end = kEpsilon;
  c.episode.time_limit = 15.0;
  c.seed = 42;
  return c;
}

// Three online episodes on a seeded random walk of the right-wall distance; returns the steps the
// learner would publish and leaves the online table in *online.
std::vector<RecordedStep> runOnline(const std::string& algorithm, DecisionMode decision, QTable* online,
                                    DiscountMode discount = DiscountMode::kPerScan)
{
  Agent agent(agentConfig(decision, discount), makeStrategy(algorithm));
  std::mt19937_64 walk(7);
  std::vector<RecordedStep> steps;
  for (int episode = 1; episode <= 3; ++episode)
  {
    agent.beginEpisode(episode, 3);
    float d = 0.5F;
    for (int k = 0;; ++k)
    {
      if (walk() % 4 == 0)
      {
        d = 0.25F + 0.1F * static_cast<float>(walk() % 8);
      }
      // Episode 2 ends on a crash.
      const bool collision = episode == 2 && k == 60;
      const StepResult r = agent.step(test::rightWallScan(d).view(), k * kPeriod, collision);
      if (r.has_record)
      {
        const StepRecord& s = r.record;
        steps.push_back(RecordedStep{ s.episode, s.step, s.state, s.action, s.reward, s.next_state, s.done });
      }
      if (r.episodeOver())
      {
        break;
      }
    }
  }
  *online = agent.table();
  return steps;
}

OfflineConfig offlineConfig(DecisionMode decision, int sweeps)
{
  OfflineConfig c;
  c.sweeps = sweeps;
  c.seed = 3;
  c.decision = decision;
  c.epsilon = kEpsilon;
  return c;
}
}  // namespace

TEST(OfflineLearner, OneSweepReproducesTheOnlineUpdates)
{
  for (const std::string algorithm : { "q_learning", "sarsa", "sarsa_lambda", "expected_sarsa" })
  {
    for (const DecisionMode decision : { DecisionMode::kEveryStep, DecisionMode::kOnStateChange })
    {
      SCOPED_TRACE(algorithm + (decision == DecisionMode::kEveryStep ? " every_step" : " on_state_change"));
      QTable online;
      const std::vector<RecordedStep> steps = runOnline(algorithm, decision, &online);
      ASSERT_GT(steps.size(), 300U);
      OfflineLearner offline(makeStrategy(algorithm), offlineConfig(decision, 1));
      const SweepStats stats = offline.sweep(steps);
      EXPECT_EQ(stats.skipped, 0);
      EXPECT_GT(stats.updates, 0);
      // Same updates in the same order: bit for bit.
      EXPECT_TRUE(offline.table() == online);
    }
  }
}

TEST(OfflineLearner, OneSweepReproducesPerDecisionUpdates)
{
  for (const std::string algorithm : { "q_learning", "sarsa_lambda" })
  {
    SCOPED_TRACE(algorithm);
    QTable online;
    const std::vector<RecordedStep> steps =
        runOnline(algorithm, DecisionMode::kOnStateChange, &online, DiscountMode::kPerDecision);
    OfflineConfig config = offlineConfig(DecisionMode::kOnStateChange, 1);
    config.discount = DiscountMode::kPerDecision;
    OfflineLearner offline(makeStrategy(algorithm), config);
    offline.sweep(steps);
    EXPECT_TRUE(offline.table() == online);
    // The per-scan grouping of the same steps gives another table.
    OfflineLearner per_scan(makeStrategy(algorithm), offlineConfig(DecisionMode::kOnStateChange, 1));
    per_scan.sweep(steps);
    EXPECT_FALSE(per_scan.table() == online);
  }
}

TEST(OfflineLearner, SameDataAndSeedSameTable)
{
  QTable online;
  const std::vector<RecordedStep> steps = runOnline("double_q", DecisionMode::kEveryStep, &online);
  OfflineLearner a(makeStrategy("double_q"), offlineConfig(DecisionMode::kEveryStep, 5));
  OfflineLearner b(makeStrategy("double_q"), offlineConfig(DecisionMode::kEveryStep, 5));
  a.learn(steps);
  b.learn(steps);
  EXPECT_EQ(a.sweepsDone(), 5);
  EXPECT_TRUE(a.table() == b.table());
  OfflineConfig other = offlineConfig(DecisionMode::kEveryStep, 5);
  other.seed = 4;
  OfflineLearner c(makeStrategy("double_q"), other);
  c.learn(steps);
  EXPECT_FALSE(a.table() == c.table());  // the coin of Double Q follows the seed
}

TEST(OfflineLearner, MoreSweepsKeepLearning)
{
  QTable online;
  const std::vector<RecordedStep> steps = runOnline("q_learning", DecisionMode::kEveryStep, &online);
  OfflineLearner one(makeStrategy("q_learning"), offlineConfig(DecisionMode::kEveryStep, 1));
  OfflineLearner three(makeStrategy("q_learning"), offlineConfig(DecisionMode::kEveryStep, 3));
  one.learn(steps);
  three.learn(steps);
  EXPECT_FALSE(one.table() == three.table());
}

TEST(OfflineLearner, SarsaSkipsAStepWhoseSuccessorIsMissing)
{
  std::vector<RecordedStep> steps = {
    { 1, 0, 10, 2, 1.0, 11, false },
    // step 1 was not recorded: the chain breaks and SARSA has no a' for step 0
    { 1, 2, 12, 2, 1.0, 13, true },
  };
  OfflineLearner sarsa(makeStrategy("sarsa"), offlineConfig(DecisionMode::kEveryStep, 1));
  const SweepStats s = sarsa.sweep(steps);
  EXPECT_EQ(s.skipped, 1);
  EXPECT_EQ(s.updates, 1);
  EXPECT_DOUBLE_EQ(sarsa.table().at(10, 2), 0.0);
  OfflineLearner q(makeStrategy("q_learning"), offlineConfig(DecisionMode::kEveryStep, 1));
  EXPECT_EQ(q.sweep(steps).skipped, 0);
  EXPECT_DOUBLE_EQ(q.table().at(10, 2), 0.1);  // alpha * r, Q(s') still 0
}

TEST(OfflineLearner, RejectsBadInput)
{
  EXPECT_THROW(OfflineLearner(nullptr, OfflineConfig()), std::invalid_argument);
  OfflineConfig zero;
  zero.sweeps = 0;
  EXPECT_THROW(OfflineLearner(makeStrategy("q_learning"), zero), std::invalid_argument);
  OfflineLearner ok(makeStrategy("q_learning"), OfflineConfig());
  EXPECT_THROW(ok.sweep({ { 1, 0, 60, 0, 0.0, 0, false } }), std::invalid_argument);
  EXPECT_THROW(ok.sweep({ { 1, 0, 0, 5, 0.0, 0, false } }), std::invalid_argument);
}

TEST(OfflineLearner, TheTableHasTheStepsStateCount)
{
  // Steps discretised with a heading (180 states) learn into a 180-row table; a 60-row start
  // table does not fit them.
  OfflineConfig heading;
  heading.num_states = 180;
  OfflineLearner learner(makeStrategy("q_learning"), heading);
  EXPECT_EQ(learner.table().numStates(), 180);
  learner.sweep({ { 1, 0, 150, 0, 1.0, 0, false }, { 1, 1, 151, 0, 1.0, 0, true } });
  EXPECT_THROW(learner.setTable(QTableFile()), std::invalid_argument);
  heading.num_states = 0;
  EXPECT_THROW(OfflineLearner(makeStrategy("q_learning"), heading), std::invalid_argument);
}

}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "scan_fixtures.hpp"
#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/builtin_strategies.hpp"
#include "wallfollow_rl/greedy_policy.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-9;
constexpr double kFloatTol = 1e-6;  // scans carry float ranges
constexpr int kGood = 33;           // right=good front=far diag=close left=far

std::shared_ptr<UpdateStrategy> strategy(const std::string& name, double gamma = 0.8)
{
  std::shared_ptr<UpdateStrategy> s = createBuiltinStrategy(name);
  StrategyParams p;
  p.gamma = gamma;
  s->initialize(name, p);
  return s;
}

AgentConfig greedyConfig()
{
  AgentConfig c;
  c.exploration.epsilon_start = 0.0;
  c.exploration.epsilon_end = 0.0;
  return c;
}

QTableFile tableWithStraightIn(int state)
{
  QTableFile f;
  f.table.at(state, kStraight) = 1.0;
  return f;
}

TEST(Agent, EveryStepEpisodeHandWorked)
{
  Agent agent(greedyConfig(), strategy("q_learning"));
  agent.setTable(tableWithStraightIn(kGood));
  const test::TestScan good = test::rightWallScan(0.5F);
  ASSERT_EQ(agent.stateSpace().stateOf(good.view(), kStraight), kGood);
  agent.beginEpisode(1, 10);

  StepResult r = agent.step(good.view(), 0.0, false);
  EXPECT_FALSE(r.has_record);
  EXPECT_EQ(r.action, kStraight);

  r = agent.step(good.view(), 0.1, false);
  ASSERT_TRUE(r.has_record);
  EXPECT_EQ(r.record.step, 0);
  EXPECT_EQ(r.record.state, kGood);
  EXPECT_EQ(r.record.action, kStraight);
  EXPECT_EQ(r.record.next_state, kGood);
  EXPECT_NEAR(r.record.reward, 5.0, kTol);
  EXPECT_FALSE(r.record.done);
  EXPECT_TRUE(r.record.greedy);
  // 1 + 0.1 * (5 + 0.8 * 1 - 1)
  EXPECT_NEAR(agent.table().at(kGood, kStraight), 1.48, kTol);
  EXPECT_EQ(r.action, kStraight);

  r = agent.step(good.view(), 0.2, true);
  EXPECT_TRUE(r.episodeOver());
  EXPECT_EQ(r.end, EndReason::kCollision);
  EXPECT_EQ(r.action, -1);
  EXPECT_TRUE(r.record.done);
  EXPECT_NEAR(r.record.reward, 0.0, kTol);  // 5 + collision -5
  // Terminal: 1.48 + 0.1 * (0 - 1.48), no bootstrap.
  EXPECT_NEAR(agent.table().at(kGood, kStraight), 1.332, kTol);

  const EpisodeSummary& s = agent.summary();
  EXPECT_EQ(s.episode, 1);
  EXPECT_EQ(s.steps, 2);
  EXPECT_NEAR(s.sim_time, 0.2, kTol);
  EXPECT_NEAR(s.total_reward, 5.0, kTol);
  EXPECT_NEAR(s.distance, 0.04, kTol);
  EXPECT_NEAR(s.good_band_share, 1.0, kTol);
  EXPECT_EQ(s.end, EndReason::kCollision);
  EXPECT_THROW(agent.step(good.view(), 0.3, false), std::logic_error);
}

TEST(Agent, OnStateChangeMakesOneSemiMarkovUpdate)
{
  AgentConfig c = greedyConfig();
  c.decision = DecisionMode::kOnStateChange;
  Agent agent(c, strategy("q_learning", 0.95));
  agent.setTable(tableWithStraightIn(kGood));
  const test::TestScan good = test::rightWallScan(0.5F);
  const test::TestScan far = test::rightWallScan(0.65F);
  agent.beginEpisode(1, 10);
  EXPECT_EQ(agent.step(good.view(), 0.0, false).action, kStraight);
  EXPECT_EQ(agent.step(good.view(), 0.1, false).action, kStraight);
  EXPECT_EQ(agent.step(good.view(), 0.2, false).action, kStraight);
  EXPECT_EQ(agent.table().at(kGood, kStraight), 1.0);  // no update during the hold
  const StepResult r = agent.step(far.view(), 0.3, false);
  // r3 = -5 sin(pi 0.15 / 6) + 3.5; G = 5 + 0.95 * 5 + 0.95^2 * r3; Q(far-state, .) = 0.
  EXPECT_NEAR(r.record.reward, 3.107704521360775, kFloatTol);
  EXPECT_NEAR(agent.table().at(kGood, kStraight), 2.15547033305281, kFloatTol);
  EXPECT_EQ(r.record.step, 2);
}

TEST(Agent, PerDecisionDiscountSumsTheHoldAndDiscountsOnce)
{
  AgentConfig c = greedyConfig();
  c.decision = DecisionMode::kOnStateChange;
  c.discount = DiscountMode::kPerDecision;
  c.reward.collision_reward = -100.0;
  Agent agent(c, strategy("q_learning", 0.95));
  QTableFile start = tableWithStraightIn(kGood);
  const test::TestScan good = test::rightWallScan(0.5F);
  const test::TestScan far = test::rightWallScan(0.65F);
  const int far_state = agent.stateSpace().stateOf(far.view(), kStraight);
  start.table.at(far_state, kHardRight) = 2.0;
  agent.setTable(start);
  agent.beginEpisode(1, 10);
  agent.step(good.view(), 0.0, false);
  agent.step(good.view(), 0.1, false);
  agent.step(good.view(), 0.2, false);
  StepResult r = agent.step(far.view(), 0.3, false);
  // The same hold as above: rewards 5, 5 and r3 = 3.107704521360775 over three scans.
  // R = 5 + 5 + r3 (no discount inside the hold); Q = 1 + 0.1 (R + 0.95 * max Q(far-state, .) - 1)
  // with max = 2 and gamma applied once.
  EXPECT_NEAR(agent.table().at(kGood, kStraight), 1.0 + 0.1 * (13.107704521360775 + 0.95 * 2.0 - 1.0), kFloatTol);
  EXPECT_EQ(r.record.step, 2);
  ASSERT_EQ(r.action, kHardRight);
  // A hold of two scans that ends in a crash: R = r1 + r2, no bootstrap.
  const double before = agent.table().at(far_state, kHardRight);
  const StepResult r1 = agent.step(far.view(), 0.4, false);
  const StepResult r2 = agent.step(far.view(), 0.5, true);
  ASSERT_TRUE(r2.episodeOver());
  EXPECT_NEAR(r2.record.reward, r1.record.reward - 100.0, kTol);  // same scan, plus the crash
  EXPECT_NEAR(agent.table().at(far_state, kHardRight), before + 0.1 * (r1.record.reward + r2.record.reward - before),
              kTol);
}

TEST(Agent, GreedyAgentWithoutStrategyNeverLearns)
{
  Agent agent(AgentConfig(), nullptr);
  agent.setTable(tableWithStraightIn(kGood));
  const test::TestScan good = test::rightWallScan(0.5F);
  agent.beginEpisode(1, 1);
  EXPECT_FALSE(agent.learning());
  EXPECT_EQ(agent.epsilon(), 0.0);
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(agent.step(good.view(), 0.1 * i, false).action, kStraight);
  }
  EXPECT_TRUE(agent.step(good.view(), 0.5, true).episodeOver());
  EXPECT_TRUE(agent.table() == tableWithStraightIn(kGood).table);
}

TEST(Agent, CollisionOnTheFirstScanEndsWithoutAStep)
{
  Agent agent(AgentConfig(), strategy("sarsa"));
  agent.beginEpisode(1, 1);
  const StepResult r = agent.step(test::rightWallScan(0.2F).view(), 4.0, true);
  EXPECT_TRUE(r.episodeOver());
  EXPECT_FALSE(r.has_record);
  EXPECT_EQ(agent.summary().steps, 0);
}

TEST(Agent, EpsilonFollowsTheSchedule)
{
  Agent agent(AgentConfig(), strategy("q_learning"));
  agent.beginEpisode(3, 5);
  EXPECT_NEAR(agent.epsilon(), 0.5, kTol);
  EXPECT_NEAR(agent.summary().epsilon, 0.5, kTol);
}

// A deterministic walk through different right distances, ending on the time limit.
void runEpisode(Agent& agent, int episode, int total)
{
  agent.beginEpisode(episode, total);
  for (int i = 0;; ++i)
  {
    const float d = 0.3F + 0.05F * static_cast<float>((i * 7 + episode) % 13);
    if (agent.step(test::rightWallScan(d).view(), 0.1 * i, false).episodeOver())
    {
      return;
    }
  }
}

AgentConfig shortEpisodes(std::uint64_t seed)
{
  AgentConfig c;
  c.seed = seed;
  c.episode.time_limit = 3.0;
  return c;
}

TEST(Agent, SameSeedSameTableAndResumeMatchesAnUninterruptedRun)
{
  for (const std::string& name : builtinStrategyNames())
  {
    Agent a(shortEpisodes(11), strategy(name));
    Agent b(shortEpisodes(11), strategy(name));
    runEpisode(a, 1, 3);
    runEpisode(b, 1, 3);
    EXPECT_TRUE(a.table() == b.table()) << name;
    Agent resumed(shortEpisodes(11), strategy(name));
    resumed.setTable(a.tableFile(QTableMetadata()));
    runEpisode(a, 2, 3);
    runEpisode(a, 3, 3);
    runEpisode(resumed, 2, 3);
    runEpisode(resumed, 3, 3);
    EXPECT_TRUE(a.table() == resumed.table()) << name;
    EXPECT_FALSE(a.table() == QTable()) << name;
    EXPECT_EQ(a.summary().end, EndReason::kTimeLimit);
  }
}

TEST(Agent, DifferentSeedsExploreDifferently)
{
  Agent a(shortEpisodes(1), strategy("q_learning"));
  Agent b(shortEpisodes(2), strategy("q_learning"));
  runEpisode(a, 1, 3);
  runEpisode(b, 1, 3);
  EXPECT_FALSE(a.table() == b.table());
}

TEST(Agent, WatchedStatesAreTallied)
{
  const WatchedStates w =
      WatchedStates::fromYaml("straight: [\"right=good front=far diag=close left=far\"]", "inline.yaml");
  Agent agent(greedyConfig(), strategy("q_learning"), w);
  agent.setTable(tableWithStraightIn(kGood));
  const test::TestScan good = test::rightWallScan(0.5F);
  agent.beginEpisode(1, 1);
  agent.step(good.view(), 0.0, false);
  agent.step(good.view(), 0.1, false);
  agent.step(good.view(), 0.2, true);
  EXPECT_EQ(agent.summary().watched.visits(kStraight), 2U);  // the two decisions, not the terminal scan
  EXPECT_DOUBLE_EQ(agent.summary().watched.ratio(kStraight), 1.0);
  EXPECT_TRUE(std::isnan(agent.summary().watched.ratio(kHardLeft)));
}

TEST(Agent, AbortRecordsShutdown)
{
  Agent agent(AgentConfig(), strategy("q_learning"));
  agent.beginEpisode(4, 10);
  agent.step(test::rightWallScan(0.5F).view(), 0.0, false);
  agent.step(test::rightWallScan(0.5F).view(), 0.1, false);
  agent.abortEpisode(EndReason::kShutdown);
  EXPECT_EQ(agent.summary().end, EndReason::kShutdown);
  EXPECT_EQ(agent.summary().steps, 1);
}

TEST(Agent, RejectsBadConfiguration)
{
  AgentConfig c;
  c.exploration.epsilon_start = 1.5;
  EXPECT_THROW(Agent(c, nullptr), std::invalid_argument);
  AgentConfig t;
  t.exploration.temperature = 0.0;
  EXPECT_THROW(Agent(t, nullptr), std::invalid_argument);
  QTableFile bad;
  bad.table.at(0, 0) = NAN;
  Agent ok(AgentConfig(), nullptr);
  EXPECT_THROW(ok.setTable(bad), std::invalid_argument);
}

TEST(Agent, WithThePreviousActionTheStateHoldsTheActionBeingDriven)
{
  AgentConfig c = greedyConfig();
  c.state.previous_action = true;
  Agent agent(c, strategy("q_learning"));
  const StateSpace& space = agent.stateSpace();
  const test::TestScan good = test::rightWallScan(0.5F);
  const int standing = space.stateOf(good.view(), kStraight);
  const int turning = space.stateOf(good.view(), kSlightLeft);
  ASSERT_EQ(standing, kGood * kNumActions + kStraight);
  QTableFile start;
  start.table = QTable(space.numStates());
  start.table.at(standing, kSlightLeft) = 1.0;  // from standing: turn
  start.table.at(turning, kStraight) = 1.0;     // while turning: straighten
  agent.setTable(start);
  agent.beginEpisode(1, 10);
  EXPECT_EQ(agent.step(good.view(), 0.0, false).action, kSlightLeft);
  // The same scan, but now the robot drives slight_left: another state, another answer.
  const StepResult r = agent.step(good.view(), 0.1, false);
  EXPECT_EQ(r.record.state, standing);
  EXPECT_EQ(r.record.next_state, turning);
  EXPECT_EQ(r.action, kStraight);
  EXPECT_EQ(agent.step(good.view(), 0.2, false).record.next_state, space.stateOf(good.view(), kStraight));

  // GreedyPolicy reads the states alike, and reset() stands the robot still.
  GreedyPolicy policy(space, agent.table());
  EXPECT_EQ(policy.act(good.view()), kSlightLeft);
  EXPECT_EQ(policy.driving(), kSlightLeft);
  EXPECT_EQ(policy.act(good.view()), kStraight);
  EXPECT_EQ(policy.act(good.view()), kSlightLeft);
  policy.reset();
  EXPECT_EQ(policy.driving(), kStraight);
  EXPECT_EQ(policy.stateOf(space.distances(good.view())), standing);
}

}  // namespace
}  // namespace wallfollow_rl

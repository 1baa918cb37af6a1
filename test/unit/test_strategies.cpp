#include <gtest/gtest.h>

#include <stdexcept>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTol = 1e-12;

// alpha 0.1, gamma 0.8 (the paper's), Q(0, straight) = 1 and Q(1, .) = {0.5, 2, -1, 0, 0}.
struct Fixture
{
  QTable q;
  Rng rng{ 1 };
  Fixture()
  {
    q.at(0, kStraight) = 1.0;
    q.row(1) = { 0.5, 2.0, -1.0, 0.0, 0.0 };
  }
};

std::unique_ptr<UpdateStrategy> make(const std::string& name, StrategyParams params = StrategyParams())
{
  std::unique_ptr<UpdateStrategy> s = createBuiltinStrategy(name);
  s->initialize(name, params);
  return s;
}

Experience step(bool terminal, int steps = 1)
{
  return Experience{ 0, kStraight, 3.0, 1, terminal, steps };
}

NextStep nextAction(int a)
{
  NextStep n;
  n.action = a;
  return n;
}

TEST(QLearning, Eq13)
{
  Fixture f;
  make("q_learning")->update(f.q, step(false), NextStep(), f.rng);
  // target 3 + 0.8 * max(0.5, 2, -1, 0, 0) = 4.6; 1 + 0.1 * (4.6 - 1)
  EXPECT_NEAR(f.q.at(0, kStraight), 1.36, kTol);
}

TEST(QLearning, TerminalDoesNotBootstrap)
{
  Fixture f;
  make("q_learning")->update(f.q, step(true), NextStep(), f.rng);
  EXPECT_NEAR(f.q.at(0, kStraight), 1.2, kTol);  // 1 + 0.1 * (3 - 1)
}

TEST(QLearning, SemiMarkovBootstrapsWithGammaToTheK)
{
  Fixture f;
  make("q_learning")->update(f.q, step(false, 3), NextStep(), f.rng);
  // target 3 + 0.8^3 * 2 = 4.024
  EXPECT_NEAR(f.q.at(0, kStraight), 1.3024, kTol);
}

TEST(Sarsa, Eq15UsesTheNextAction)
{
  Fixture f;
  auto s = make("sarsa");
  EXPECT_TRUE(s->needsNextAction());
  s->update(f.q, step(false), nextAction(kHardLeft), f.rng);
  // target 3 + 0.8 * 0.5 = 3.4
  EXPECT_NEAR(f.q.at(0, kStraight), 1.24, kTol);
  Fixture g;
  s->update(g.q, step(true), NextStep(), g.rng);
  EXPECT_NEAR(g.q.at(0, kStraight), 1.2, kTol);
  EXPECT_THROW(s->update(g.q, step(false), NextStep(), g.rng), std::logic_error);
}

TEST(ExpectedSarsa, ExpectationUnderTheBehaviourPolicy)
{
  Fixture f;
  NextStep n;
  n.policy = { 0.1, 0.6, 0.1, 0.1, 0.1 };
  make("expected_sarsa")->update(f.q, step(false), n, f.rng);
  // E = 0.05 + 1.2 - 0.1 = 1.15; target 3 + 0.8 * 1.15 = 3.92
  EXPECT_NEAR(f.q.at(0, kStraight), 1.292, kTol);
  Fixture g;
  make("expected_sarsa")->update(g.q, step(true), n, g.rng);
  EXPECT_NEAR(g.q.at(0, kStraight), 1.2, kTol);
}

// Three steps from a zero table, lambda 0.5: (0,straight) r=1 -> (1,slight_right) r=2 ->
// (0,straight) r=0 terminal.
//   1: delta = 1;             Q(0,2) = 0.1;                  e(0,2) -> 0.4
//   2: delta = 2 + 0.8*0.1 = 2.08;  Q(1,3) = 0.208, Q(0,2) = 0.1 + 0.1*2.08*0.4 = 0.1832;
//      e(0,2) -> 0.16, e(1,3) -> 0.4
//   3: delta = -0.1832; replacing e(0,2) = 1, accumulating e(0,2) = 1.16.
void runTraceEpisode(UpdateStrategy& s, QTable& q, Rng& rng)
{
  s.beginEpisode();
  s.update(q, Experience{ 0, kStraight, 1.0, 1, false, 1 }, nextAction(kSlightRight), rng);
  EXPECT_NEAR(q.at(0, kStraight), 0.1, kTol);
  s.update(q, Experience{ 1, kSlightRight, 2.0, 0, false, 1 }, nextAction(kStraight), rng);
  EXPECT_NEAR(q.at(1, kSlightRight), 0.208, kTol);
  EXPECT_NEAR(q.at(0, kStraight), 0.1832, kTol);
  s.update(q, Experience{ 0, kStraight, 0.0, 1, true, 1 }, NextStep(), rng);
}

TEST(SarsaLambda, ReplacingTraces)
{
  StrategyParams p;
  p.extra = { { "lambda", 0.5 }, { "replacing_traces", 1.0 } };
  auto s = make("sarsa_lambda", p);
  QTable q;
  Rng rng(1);
  runTraceEpisode(*s, q, rng);
  EXPECT_NEAR(q.at(0, kStraight), 0.1832 - 0.01832, kTol);
  EXPECT_NEAR(q.at(1, kSlightRight), 0.208 - 0.1 * 0.1832 * 0.4, kTol);
  // The terminal step clears every trace.
  const auto& traces = dynamic_cast<SarsaLambda&>(*s).traces();
  EXPECT_TRUE(traces == QTable());
}

TEST(SarsaLambda, AccumulatingTraces)
{
  StrategyParams p;
  p.extra = { { "lambda", 0.5 }, { "replacing_traces", 0.0 } };
  auto s = make("sarsa_lambda", p);
  QTable q;
  Rng rng(1);
  runTraceEpisode(*s, q, rng);
  EXPECT_NEAR(q.at(0, kStraight), 0.1832 - 0.1 * 0.1832 * 1.16, kTol);
  EXPECT_NEAR(q.at(1, kSlightRight), 0.200672, kTol);
}

TEST(SarsaLambda, BeginEpisodeClearsTraces)
{
  StrategyParams p;
  p.extra = { { "lambda", 0.5 } };
  auto s = make("sarsa_lambda", p);
  QTable q;
  Rng rng(1);
  s->update(q, Experience{ 0, kStraight, 1.0, 1, false, 1 }, nextAction(kStraight), rng);
  s->beginEpisode();
  // With the old trace gone only (1, straight) moves.
  s->update(q, Experience{ 1, kStraight, 1.0, 2, false, 1 }, nextAction(kStraight), rng);
  EXPECT_NEAR(q.at(0, kStraight), 0.1, kTol);
  EXPECT_NEAR(q.at(1, kStraight), 0.1, kTol);
}

// Q_A(1, .) = {0, 2, 0, 0, 0}, Q_B(1, .) = {0, 1, 0, 5, 0}, Q_A(0,2) = 1, Q_B(0,2) = 0.4, r = 3.
//   update A: a* = argmax Q_A(1) = 1, target 3 + 0.8 * Q_B(1,1) = 3.8, Q_A(0,2) = 1.28
//   update B: a* = argmax Q_B(1) = 3, target 3 + 0.8 * Q_A(1,3) = 3,   Q_B(0,2) = 0.66
TEST(DoubleQ, OneTableSelectsTheOtherEvaluates)
{
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
  {
    auto s = make("double_q");
    QTable a;
    QTable b;
    a.row(1) = { 0, 2, 0, 0, 0 };
    b.row(1) = { 0, 1, 0, 5, 0 };
    a.at(0, kStraight) = 1.0;
    b.at(0, kStraight) = 0.4;
    QTable acting;
    acting.at(0, kStraight) = 0.7;
    s->restoreTables(acting, { { "q_a", a }, { "q_b", b } });
    Rng rng(seed);
    Rng coin = rng;
    const bool updates_a = uniform01(coin) < 0.5;
    s->update(acting, step(false), NextStep(), rng);
    const auto tables = s->extraTables();
    if (updates_a)
    {
      EXPECT_NEAR(tables.at("q_a").at(0, kStraight), 1.28, kTol);
      EXPECT_NEAR(acting.at(0, kStraight), (1.28 + 0.4) / 2.0, kTol);
    }
    else
    {
      EXPECT_NEAR(tables.at("q_b").at(0, kStraight), 0.66, kTol);
      EXPECT_NEAR(acting.at(0, kStraight), (1.0 + 0.66) / 2.0, kTol);
    }
  }
}

TEST(DoubleQ, TerminalAndRestore)
{
  auto s = make("double_q");
  QTable start;
  start.at(0, kStraight) = 1.0;
  s->restoreTables(start, {});  // both halves start as the given table
  Rng rng(3);
  s->update(start, step(true), NextStep(), rng);
  EXPECT_NEAR(start.at(0, kStraight), (1.2 + 1.0) / 2.0, kTol);
  EXPECT_THROW(s->restoreTables(start, { { "q_a", QTable() } }), std::invalid_argument);
}

TEST(UpdateStrategy, InitializeChecksParameters)
{
  StrategyParams typo;
  typo.extra = { { "lamda", 0.5 } };
  try
  {
    make("sarsa_lambda", typo);
    FAIL() << "accepted an unknown parameter";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("'lamda'"), std::string::npos) << e.what();
  }
  StrategyParams bad_alpha;
  bad_alpha.alpha = 0.0;
  EXPECT_THROW(make("q_learning", bad_alpha), std::invalid_argument);
  StrategyParams bad_lambda;
  bad_lambda.extra = { { "lambda", 1.5 } };
  EXPECT_THROW(make("sarsa_lambda", bad_lambda), std::invalid_argument);
  StrategyParams bad_trace;
  bad_trace.extra = { { "replacing_traces", 0.5 } };
  EXPECT_THROW(make("sarsa_lambda", bad_trace), std::invalid_argument);
}

TEST(UpdateStrategy, DescribeListsEffectiveParameters)
{
  auto s = make("sarsa_lambda");
  const auto d = s->describe();
  EXPECT_EQ(d.at("alpha"), "0.1");
  EXPECT_EQ(d.at("gamma"), "0.8");
  EXPECT_EQ(d.at("sarsa_lambda.lambda"), "0.9");
  EXPECT_EQ(d.at("sarsa_lambda.replacing_traces"), "1");
}

TEST(UpdateStrategy, BuiltinFactoryKnowsEveryName)
{
  for (const std::string& name : builtinStrategyNames())
  {
    EXPECT_NE(createBuiltinStrategy(name), nullptr) << name;
  }
  EXPECT_EQ(createBuiltinStrategy("td_zero"), nullptr);
}

}  // namespace
}  // namespace wallfollow_rl

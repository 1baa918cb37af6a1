// The experiment set-up the learner node, train_fast and learn_from_bag share: parameters ->
// AgentConfig -> strategy -> starting table (checked, or adopted for a greedy run) -> metadata.
#include <gtest/gtest.h>

#include <cmath>

#include <stdexcept>
#include <string>

#include "scratch_dir.hpp"
#include "wallfollow_rl/builtin_strategies.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kConfigDir = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/";

class ExperimentSetup : public test::ScratchDirTest
{
protected:
  ExperimentRequest request(const std::string& algorithm, const std::string& preset = "default") const
  {
    ExperimentRequest r;
    r.algorithm = algorithm;
    r.source = kConfigDir + preset + ".yaml";
    r.also_allowed = { "seed" };
    return r;
  }

  YAML::Node preset(const std::string& name, const std::vector<std::string>& overrides = {}) const
  {
    return presetTree(kConfigDir + name + ".yaml", overrides);
  }

  // A table of the preset's state space whose metadata says it was trained by `algorithm` with
  // the preset (and its strategy's parameters), as the tools write it.
  std::string writeTable(const std::string& name, const std::string& preset_name, const std::string& algorithm,
                         int episodes_done = 0, const std::vector<std::string>& overrides = {})
  {
    ExperimentRequest r = request(algorithm, preset_name);
    const Experiment e = setUpExperiment(preset(preset_name, overrides), r, &loader_);
    QTableFile file;
    file.table = QTable(StateSpace(e.config.state).numStates());
    file.table.at(0, kStraight) = 2.5;
    file.metadata = e.metadata("test");
    file.metadata.episodes_done = episodes_done;
    const std::string path = (dir_ / name).string();
    saveQTable(path, file);
    return path;
  }

  BuiltinStrategyLoader loader_;
};

TEST_F(ExperimentSetup, ThePresetGivesTheConfigTheInitialisedStrategyAndEveryHyperparameter)
{
  ExperimentRequest r = request("sarsa_lambda");
  r.seed = 7;
  const Experiment e = setUpExperiment(preset("default", { "sarsa_lambda.lambda=0.5", "alpha=0.2" }), r, &loader_);
  EXPECT_EQ(e.config.decision, DecisionMode::kOnStateChange);
  EXPECT_EQ(e.config.seed, 7U);
  ASSERT_TRUE(e.strategy);
  EXPECT_EQ(e.strategy->name(), "sarsa_lambda");
  EXPECT_DOUBLE_EQ(e.strategy->alpha(), 0.2);
  EXPECT_DOUBLE_EQ(e.strategy->gamma(), 0.95);
  EXPECT_FALSE(e.start);  // a fresh table: the agent's zeros
  // The settings and the strategy's parameters, the default ones (replacing_traces) included.
  EXPECT_EQ(e.stored.decision, DecisionMode::kOnStateChange);
  EXPECT_EQ(e.stored.strategy.alpha, 0.2);
  EXPECT_EQ(e.stored.strategy.extra.at("lambda"), 0.5);
  EXPECT_EQ(e.stored.strategy.extra.at("replacing_traces"), 1.0);
  const QTableMetadata md = e.metadata("1.2.3");
  EXPECT_EQ(md.algorithm, "sarsa_lambda");
  EXPECT_EQ(md.package_version, "1.2.3");
  EXPECT_EQ(md.seed, 7U);
  EXPECT_EQ(describeAgentConfig(md.config.agent), describeAgentConfig(e.stored));
  EXPECT_EQ(md.config.recipe.episodes, 3000);  // the preset's training map
}

TEST_F(ExperimentSetup, WithoutASeedOverrideTheParametersSeedIsUsed)
{
  const Experiment e = setUpExperiment(preset("default", { "seed=11" }), request("q_learning"), &loader_);
  EXPECT_EQ(e.config.seed, 11U);
}

TEST_F(ExperimentSetup, AnUnknownAlgorithmIsAnErrorNamingTheKnownOnes)
{
  try
  {
    setUpExperiment(preset("default"), request("td_zero"), &loader_);
    FAIL() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown algorithm 'td_zero'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("double_q, expected_sarsa, q_learning, sarsa, sarsa_lambda"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ExperimentSetup, AStrategyParameterTheStrategyDoesNotReadIsAnError)
{
  EXPECT_THROW(setUpExperiment(preset("default", { "sarsa.lambda=0.5" }), request("sarsa"), &loader_),
               std::invalid_argument);
}

TEST_F(ExperimentSetup, WithoutALoaderThereIsNoStrategyButTheParametersAreStillChecked)
{
  const Experiment e = setUpExperiment(preset("default"), request("sarsa_lambda"), nullptr);
  EXPECT_FALSE(e.strategy);
  EXPECT_EQ(e.stored.strategy.extra.at("lambda"), 0.9);  // the preset's section as it stands
  EXPECT_THROW(setUpExperiment(preset("default", { "bogus=1" }), request("sarsa_lambda"), nullptr), std::runtime_error);
}

TEST_F(ExperimentSetup, EveryStrategysSectionIsKnownAndAnyOtherSectionIsAnError)
{
  // The default preset's sarsa_lambda section, read while training another strategy.
  EXPECT_NO_THROW(setUpExperiment(preset("default"), request("q_learning"), &loader_));
  EXPECT_NO_THROW(setUpExperiment(preset("default", { "double_q.x=1" }), request("q_learning"), &loader_));
  try
  {
    setUpExperiment(preset("paper", { "rewards.collision_reward=-50" }), request("sarsa", "paper"), &loader_);
    ADD_FAILURE() << "a misspelt section was accepted";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("paper.yaml': unknown key 'rewards'"), std::string::npos) << e.what();
  }
}

TEST_F(ExperimentSetup, AFreshTableHoldsTheInitialValueWhenOneIsGiven)
{
  ExperimentRequest r = request("q_learning");
  r.initial_q = -3.0;
  const Experiment e = setUpExperiment(preset("default"), r, &loader_);
  ASSERT_TRUE(e.start);
  EXPECT_EQ(e.start->table.numStates(), StateSpace(e.config.state).numStates());
  EXPECT_EQ(e.start->table.at(5, kHardLeft), -3.0);
}

TEST_F(ExperimentSetup, AStartTableOfTheRunsStateSpaceIsTakenWhateverItsLearningSettings)
{
  // Trained with alpha 0.5 and q_learning; this run asks for sarsa with alpha 0.1: a start table
  // needs only its states and actions.
  const std::string table = writeTable("start.yaml", "default", "q_learning", 40, { "alpha=0.5" });
  ExperimentRequest r = request("sarsa");
  r.table = table;
  const Experiment e = setUpExperiment(preset("default"), r, &loader_);
  ASSERT_TRUE(e.start);
  EXPECT_EQ(e.start->table.at(0, kStraight), 2.5);
  EXPECT_FALSE(e.settings_from_table);
  EXPECT_EQ(e.stored.strategy.alpha, 0.1);  // the run's, not the table's
}

TEST_F(ExperimentSetup, AStartTableOfAnotherStateSpaceIsAnErrorWhenLearningAndAdoptedWhenOnlyDriven)
{
  const std::string table = writeTable("paper.yaml", "paper", "q_learning");
  ExperimentRequest r = request("q_learning");
  r.table = table;
  try
  {
    setUpExperiment(preset("default"), r, &loader_);
    FAIL() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("another state space"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("state.heading_bounds: the table has []"), std::string::npos) << e.what();
  }
  r.learns = false;
  const Experiment e = setUpExperiment(preset("default"), r, &loader_);
  EXPECT_TRUE(e.settings_from_table);
  EXPECT_EQ(StateSpace(e.config.state).numStates(), 60);
  // The paper's 60 states and actions drive it, without the heading feature or the faster hard left.
  EXPECT_TRUE(e.stored.state.heading_bounds.empty());
  EXPECT_EQ(e.stored.action.angular, ActionConfig().angular);
  EXPECT_EQ(e.config.decision, DecisionMode::kOnStateChange);  // the rest stays the preset's
}

TEST_F(ExperimentSetup, ATableWithANonFiniteStoredSettingIsRefusedForDriving)
{
  const std::string path = writeTable("nan.yaml", "default", "sarsa_lambda");
  QTableFile file = loadQTable(path);
  file.metadata.config.agent.strategy.gamma = std::nan("");
  saveQTable(path, file);
  ExperimentRequest r = request("sarsa_lambda");
  r.table = path;
  r.learns = false;
  try
  {
    setUpExperiment(preset("default"), r, nullptr);
    FAIL() << "no error";
  }
  catch (const ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find("'config.gamma' must be a number, got 'nan'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ExperimentSetup, ACheckpointContinuesOnlyWithItsAlgorithmAndEveryStoredSetting)
{
  const std::string checkpoint = writeTable("checkpoint.yaml", "default", "sarsa_lambda", 40);
  ExperimentRequest r = request("sarsa_lambda");
  r.table = checkpoint;
  r.table_use = TableUse::kResume;
  const Experiment e = setUpExperiment(preset("default"), r, &loader_);
  ASSERT_TRUE(e.start);
  EXPECT_EQ(e.start->metadata.episodes_done, 40);

  ExperimentRequest other = r;
  other.algorithm = "sarsa";
  try
  {
    setUpExperiment(preset("default"), other, &loader_);
    FAIL() << "no error";
  }
  catch (const std::runtime_error& err)
  {
    EXPECT_NE(std::string(err.what()).find("metadata.algorithm is 'sarsa_lambda', this run trains 'sarsa'"),
              std::string::npos)
        << err.what();
  }
  try
  {
    setUpExperiment(preset("default", { "sarsa_lambda.lambda=0.7" }), r, &loader_);
    FAIL() << "no error";
  }
  catch (const std::runtime_error& err)
  {
    EXPECT_NE(std::string(err.what()).find("strategy.lambda: the table has 0.9, this run asks for 0.7"),
              std::string::npos)
        << err.what();
  }
}

TEST_F(ExperimentSetup, StateFromTakesTheDiscretiserOfAnotherTable)
{
  ExperimentRequest r = request("q_learning");
  r.state_from = writeTable("paper.yaml", "paper", "q_learning");
  const Experiment e = setUpExperiment(preset("default"), r, &loader_);
  EXPECT_EQ(StateSpace(e.config.state).numStates(), 60);
  EXPECT_EQ(e.config.decision, DecisionMode::kOnStateChange);  // the rest stays the preset's
}

TEST_F(ExperimentSetup, AMissingTableIsNamed)
{
  ExperimentRequest r = request("q_learning");
  r.table = (dir_ / "missing.yaml").string();
  try
  {
    setUpExperiment(preset("default"), r, &loader_);
    FAIL() << "no error";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
  }
}

TEST(BuiltinStrategyLoader, KnowsTheStrategiesOfThePluginDescriptionSorted)
{
  BuiltinStrategyLoader loader("no ROS");
  const std::vector<std::string> expected = { "double_q", "expected_sarsa", "q_learning", "sarsa", "sarsa_lambda" };
  EXPECT_EQ(loader.names(), expected);
  // In the order of strategies_plugins.xml.
  const std::vector<std::string> in_xml = { "q_learning", "sarsa", "sarsa_lambda", "expected_sarsa", "double_q" };
  EXPECT_EQ(builtinStrategyNames(), in_xml);
  EXPECT_TRUE(std::dynamic_pointer_cast<DoubleQLearning>(loader.create("double_q")));
  EXPECT_TRUE(std::dynamic_pointer_cast<SarsaLambda>(loader.create("sarsa_lambda")));
  EXPECT_THROW(loader.create("td_zero"), std::invalid_argument);
  EXPECT_EQ(loader.origin(), "the built-in strategies (no ROS)");
}

}  // namespace
}  // namespace wallfollow_rl

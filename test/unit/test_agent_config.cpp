#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <cstdio>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
const std::string kConfigDir = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/";
// The strategy sections the shipped presets carry (the experiment set-up passes its loader's).
const std::set<std::string> kStrategySections = { "sarsa_lambda" };

std::string errorOf(const std::string& text, const std::set<std::string>& allowed = {})
{
  try
  {
    agentConfigFromYaml(YAML::Load(text), "p.yaml", allowed);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

TEST(AgentConfig, PaperPresetIsThePaper)
{
  const AgentConfig c = agentConfigFromYaml(loadYamlFile(kConfigDir + "paper.yaml"), "paper.yaml", kStrategySections);
  EXPECT_EQ(c.decision, DecisionMode::kEveryStep);
  EXPECT_EQ(c.discount, DiscountMode::kPerScan);
  EXPECT_EQ(c.strategy.alpha, 0.1);
  EXPECT_EQ(c.strategy.gamma, 0.8);
  EXPECT_EQ(c.reward.collision_reward, -5.0);
  EXPECT_EQ(c.state.right.from_deg, 245.0);
  EXPECT_EQ(c.state.front.from_deg, -30.0);
  EXPECT_EQ(c.state.right_bounds[3], 0.75);
  EXPECT_EQ(c.exploration.temperature, 10.0);
  const auto extra = strategyExtraFromYaml(loadYamlFile(kConfigDir + "paper.yaml"), "sarsa_lambda", "paper.yaml");
  EXPECT_EQ(extra.at("lambda"), 0.9);
  EXPECT_EQ(extra.at("replacing_traces"), 1.0);
}

TEST(AgentConfig, DefaultPresetDecidesOnStateChange)
{
  const AgentConfig c = agentConfigFromYaml(loadYamlFile(kConfigDir + "default.yaml"), "default.yaml", kStrategySections);
  EXPECT_EQ(c.decision, DecisionMode::kOnStateChange);
  EXPECT_EQ(c.discount, DiscountMode::kPerDecision);
  EXPECT_EQ(c.strategy.gamma, 0.95);
  EXPECT_EQ(c.reward.collision_reward, -100.0);
  EXPECT_EQ(c.exploration.temperature, 100.0);
  // The robot's hard left and gentler slight turns than the paper's; the others are the paper's.
  EXPECT_EQ(c.action.angular[kHardLeft], 1.82);
  EXPECT_EQ(c.action.angular[kSlightLeft], 0.4);
  EXPECT_EQ(c.action.angular[kSlightRight], -0.4);
  EXPECT_DOUBLE_EQ(c.action.angular[kHardRight], -M_PI / 2.0);
}

TEST(AgentConfig, MissingKeysKeepDefaultsAndSeedIsRead)
{
  const AgentConfig c = agentConfigFromYaml(YAML::Load("seed: 42\nreward: {band: 0.2}"), "p.yaml");
  EXPECT_EQ(c.seed, 42U);
  EXPECT_EQ(c.reward.band, 0.2);
  EXPECT_EQ(c.reward.in_band_reward, 5.0);
  EXPECT_FALSE(c.reward.mirror_close);
  EXPECT_TRUE(agentConfigFromYaml(YAML::Load("reward: {mirror_close: true}"), "p.yaml").reward.mirror_close);
  EXPECT_EQ(c.episode.time_limit, EpisodeConfig().time_limit);
}

TEST(AgentConfig, AMisspeltSectionIsAnErrorNamingTheFileAndTheKey)
{
  // `rewards:` for `reward:` once trained with every reward at its default, silently.
  const std::string what = errorOf("alpha: 0.1\nrewards: {collision_reward: -50}\n");
  EXPECT_NE(what.find("learner configuration 'p.yaml': line 2: unknown key 'rewards'"), std::string::npos) << what;
  EXPECT_NE(errorOf("q_learnin: {x: 1}", { "q_learning" }).find("unknown key 'q_learnin'"), std::string::npos);
  // A strategy's section, the training recipe and the sections themselves are known.
  EXPECT_EQ(errorOf("q_learning: {}\ntraining: {episodes: 3}\nreward: {band: 0.1}", { "q_learning" }), "");
  EXPECT_EQ(strategySectionNames({ "sarsa", "my_pkg/td_zero" }), (std::set<std::string>{ "sarsa", "my_pkg" }));
}

TEST(AgentConfig, AnOverrideWithAnEmptyKeyPartIsRefused)
{
  for (const char* bad : { ".gamma=0.5", "a..b=1", "reward.=1" })
  {
    YAML::Node root = YAML::Load("gamma: 0.8");
    try
    {
      applyYamlOverride(root, bad);
      ADD_FAILURE() << bad << " was accepted";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("has an empty part"), std::string::npos) << e.what();
    }
  }
  YAML::Node root = YAML::Load("gamma: 0.8");
  applyYamlOverride(root, "rewards.collision_reward=-50");
  EXPECT_NE(errorOf(YAML::Dump(root)).find("unknown key 'rewards'"), std::string::npos);
}

TEST(AgentConfig, RejectsUnknownAndMalformedKeys)
{
  EXPECT_NE(errorOf("reward: {colision_reward: -1}").find("'reward.colision_reward'"), std::string::npos);
  EXPECT_NE(errorOf("gama: 0.9").find("unknown key 'gama'"), std::string::npos);
  EXPECT_EQ(errorOf("episodes: 5", { "episodes" }), "");
  EXPECT_NE(errorOf("decision: sometimes").find("every_step or on_state_change"), std::string::npos);
  EXPECT_NE(errorOf("discount: per_hour").find("'discount' must be per_scan or per_decision, got 'per_hour'"),
            std::string::npos);
  EXPECT_NE(errorOf("alpha: fast").find("'alpha' must be a number"), std::string::npos);
  // Any number of right bounds is a state space now (finer bins); none is not.
  EXPECT_NE(errorOf("state: {right_bounds: []}").find("'state.right_bounds' must be a list of at least 1"),
            std::string::npos);
  EXPECT_NE(errorOf("state: {front_bounds: [0.3]}").find("'state.front_bounds' must be a list of 2"),
            std::string::npos);
  EXPECT_NE(errorOf("state: {heading_min_points: 2.5}").find("'state.heading_min_points' must be an integer"),
            std::string::npos);
  EXPECT_NE(errorOf("episode: {end_on_collision: maybe}").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf("reward: {mirror_close: 1.5}").find("reward.mirror_close"), std::string::npos);
  EXPECT_NE(errorOf("seed: -3").find("non-negative integer"), std::string::npos);
  EXPECT_NE(errorOf("gama: 0.9").find("p.yaml"), std::string::npos);
}

// A misspelt key in a preset file: the error names the file, the key's line and the key.
TEST(AgentConfig, MisspeltKeyNamesFileLineAndKey)
{
  const std::string text = "decision: on_state_change\nreward:\n  band: 0.1\n  colision_reward: -100\n";
  try
  {
    agentConfigFromYaml(YAML::Load(text), "presets/mine.yaml");
    FAIL() << "accepted a misspelt key";
  }
  catch (const ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("presets/mine.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("line 4: unknown key 'reward.colision_reward'"), std::string::npos) << what;
    EXPECT_EQ(e.file(), "presets/mine.yaml");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "reward.colision_reward");
  }
}

TEST(AgentConfig, StrategySectionBecomesExtraParameters)
{
  const YAML::Node root = YAML::Load("sarsa_lambda: {lambda: 0.7, replacing_traces: false}\nq_learning: {}");
  const auto extra = strategyExtraFromYaml(root, "sarsa_lambda", "p.yaml");
  EXPECT_EQ(extra.at("lambda"), 0.7);
  EXPECT_EQ(extra.at("replacing_traces"), 0.0);
  EXPECT_TRUE(strategyExtraFromYaml(root, "double_q", "p.yaml").empty());
  EXPECT_TRUE(strategyExtraFromYaml(root, "q_learning", "p.yaml").empty());
  const YAML::Node nested = YAML::Load("my_pkg: {td_zero: {eta: 2}}");
  EXPECT_EQ(strategyExtraFromYaml(nested, "my_pkg/td_zero", "p.yaml").at("eta"), 2.0);
}

TEST(AgentConfig, DescribeFlattensEverySetting)
{
  AgentConfig c;
  c.strategy.extra["lambda"] = 0.5;
  const auto d = describeAgentConfig(c);
  EXPECT_EQ(d.at("decision"), "every_step");
  EXPECT_EQ(d.at("discount"), "per_scan");
  c.discount = DiscountMode::kPerDecision;
  EXPECT_EQ(describeAgentConfig(c).at("discount"), "per_decision");
  EXPECT_EQ(d.at("reward.collision_reward"), "-5");
  EXPECT_EQ(d.at("state.right_bounds"), "[0.35, 0.45, 0.55, 0.75]");
  EXPECT_EQ(d.at("strategy.lambda"), "0.5");
}

TEST(AgentConfig, StateConfigComesBackFromTableMetadata)
{
  AgentConfig trained;
  trained.state.diag_bound = 0.8;
  trained.state.front = Sector{ -25.0, 25.0 };
  const auto hp = describeAgentConfig(trained);
  StateConfig fallback;
  fallback.diag_bound = 0.3;
  const StateConfig got = stateConfigFromMetadata(hp, fallback, "t.yaml");
  EXPECT_DOUBLE_EQ(got.diag_bound, 0.8);
  EXPECT_DOUBLE_EQ(got.front.from_deg, -25.0);
  EXPECT_DOUBLE_EQ(got.front.to_deg, 25.0);
  // A table without state metadata (hand-written) has the paper's states, not the fallback's.
  EXPECT_DOUBLE_EQ(stateConfigFromMetadata({}, fallback, "t.yaml").diag_bound, StateConfig().diag_bound);
  // A malformed value names the file.
  try
  {
    stateConfigFromMetadata({ { "state.diag_bound", "[1, 2" } }, fallback, "t.yaml");
    FAIL() << "expected an error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
  }
}

TEST(AgentConfig, ActionSpeedsArePresetOptionsStoredOnlyWhenChanged)
{
  const AgentConfig c = agentConfigFromYaml(YAML::Load("actions: {hard_left: 1.82}"), "p.yaml");
  EXPECT_DOUBLE_EQ(c.action.angular[kHardLeft], 1.82);
  EXPECT_DOUBLE_EQ(c.action.angular[kSlightLeft], M_PI / 4.0);
  const auto hp = describeAgentConfig(c);
  EXPECT_EQ(hp.at("actions.hard_left"), "1.82");
  EXPECT_EQ(hp.count("actions.slight_left"), 0U);
  EXPECT_EQ(describeAgentConfig(AgentConfig()).count("actions.hard_left"), 0U);
  // A table's stored speeds rule; where none is stored, the paper's, whatever the fallback says.
  ActionConfig fallback;
  fallback.angular[kHardRight] = -1.0;
  EXPECT_DOUBLE_EQ(actionConfigFromMetadata(hp, fallback, "t.yaml").angular[kHardLeft], 1.82);
  EXPECT_DOUBLE_EQ(actionConfigFromMetadata(hp, fallback, "t.yaml").angular[kHardRight], -M_PI / 2.0);
  EXPECT_THROW(actionConfigFromMetadata({ { "actions.hard_left", "fast" } }, fallback, "t.yaml"), std::runtime_error);
  EXPECT_THROW(agentConfigFromYaml(YAML::Load("actions: {hard_up: 1.0}"), "p.yaml"), std::exception);
}

TEST(AgentConfig, ActionSpeedsOutsideTheRobotsLimitsAreErrors)
{
  // A NaN turn once livelocked train.launch; speeds the robot cannot drive were accepted.
  EXPECT_NE(errorOf("actions: {hard_left: .nan}").find("line 1: 'actions.hard_left' must be within +-1.82 rad/s"),
            std::string::npos)
      << errorOf("actions: {hard_left: .nan}");
  EXPECT_NE(errorOf("actions: {hard_left: 100}").find("'actions.hard_left' must be within +-1.82 rad/s"),
            std::string::npos);
  EXPECT_NE(errorOf("actions: {hard_right: -1.83}").find("'actions.hard_right'"), std::string::npos);
  for (const char* speed : { "-0.2", "0", "5", ".nan", "0.27" })
  {
    EXPECT_NE(errorOf(std::string("linear_speed: ") + speed).find("'linear_speed' must be in (0, 0.26] m/s"),
              std::string::npos)
        << speed;
  }
  EXPECT_EQ(errorOf("linear_speed: 0.26\nactions: {hard_left: 1.82, hard_right: -1.82}"), "");
  // A table that stores speeds beyond them is refused where it is loaded.
  EXPECT_THROW(actionConfigFromMetadata({ { "actions.hard_left", "100" } }, ActionConfig(), "t.yaml"), ConfigError);
  EXPECT_THROW(actionConfigFromMetadata({ { "linear_speed", "5" } }, ActionConfig(), "t.yaml"), ConfigError);
}

TEST(AgentConfig, ATablesStoredLinearSpeedRulesWhereItIsDriven)
{
  ActionConfig preset;  // 0.2 m/s
  EXPECT_DOUBLE_EQ(actionConfigFromMetadata({ { "linear_speed", "0.1" } }, preset, "t.yaml").linear_speed, 0.1);
  EXPECT_DOUBLE_EQ(actionConfigFromMetadata({}, preset, "t.yaml").linear_speed, 0.2);
  EXPECT_THROW(actionConfigFromMetadata({ { "linear_speed", "nan" } }, preset, "t.yaml"), ConfigError);
}

TEST(AgentConfig, CoarseFrontCloseBinsAreStoredOnlyWhenSetAndRuleWhereTheTableIsLoaded)
{
  AgentConfig plain;
  EXPECT_EQ(describeAgentConfig(plain).count("state.right_bounds_front_close"), 0U);
  AgentConfig trained;
  trained.state.right_bounds = { 0.35, 0.45, 0.5, 0.55, 0.75 };
  trained.state.right_bounds_front_close = { 0.35, 0.45, 0.55, 0.75 };
  const auto hp = describeAgentConfig(trained);
  EXPECT_EQ(hp.at("state.right_bounds_front_close"), "[0.35, 0.45, 0.55, 0.75]");
  EXPECT_EQ(stateConfigFromMetadata(hp, StateConfig(), "t.yaml").right_bounds_front_close,
            trained.state.right_bounds_front_close);
  // A table trained without it has none, whatever the preset that loads it says.
  EXPECT_TRUE(stateConfigFromMetadata(describeAgentConfig(plain), trained.state, "t.yaml")
                  .right_bounds_front_close.empty());
  EXPECT_EQ(agentConfigFromYaml(YAML::Load("state: {right_bounds: [0.3, 0.5], right_bounds_front_close: [0.5]}"),
                                "p.yaml")
                .state.right_bounds_front_close,
            std::vector<double>{ 0.5 });
}

TEST(AgentConfig, AStoredStateSpaceWithoutHeadingHasNoneWhateverTheFallback)
{
  // The heading keys are written only for tables with a heading, so a table trained without one
  // stays without one when the preset that loads it has a heading.
  StateConfig with_heading;
  with_heading.heading_bounds = { -10.0, 10.0 };
  const StateConfig got = stateConfigFromMetadata(describeAgentConfig(AgentConfig()), with_heading, "t.yaml");
  EXPECT_TRUE(got.heading_bounds.empty());
  // Nor does a table that stores no state keys at all (the hand-written one: 60 states), and it has
  // the paper's bins whatever the preset's are (the default preset's front is close from 0.6 m).
  EXPECT_TRUE(
      stateConfigFromMetadata({ { "rule", "front close: hard_left" } }, with_heading, "t.yaml").heading_bounds.empty());
  StateConfig other_bins;
  other_bins.front_bounds = { 0.6, 0.75 };
  other_bins.heading_fit_radius = 0.3;
  const StateConfig hand = stateConfigFromMetadata({ { "rule", "front close: hard_left" } }, other_bins, "t.yaml");
  EXPECT_EQ(hand.front_bounds, StateConfig().front_bounds);
  EXPECT_TRUE(StateSpace(hand).isPaperLayout());
  // A table with a heading keeps it, bounds, sector and all.
  AgentConfig trained;
  trained.state.heading_bounds = { -20.0, -5.0, 5.0, 20.0 };
  trained.state.heading_sector = Sector{ 240.0, 300.0 };
  const StateConfig back = stateConfigFromMetadata(describeAgentConfig(trained), StateConfig(), "t.yaml");
  EXPECT_EQ(back.heading_bounds, trained.state.heading_bounds);
  EXPECT_DOUBLE_EQ(back.heading_sector.from_deg, 240.0);
  EXPECT_EQ(StateSpace(back).numStates(), 300);
  // The bearing (heading_fit_radius) is stored only when set: a heading table trained before it
  // keeps the line fit whatever the preset that loads it says, one trained with it keeps it.
  EXPECT_EQ(describeAgentConfig(trained).count("state.heading_fit_radius"), 0u);
  StateConfig with_bearing = trained.state;
  with_bearing.heading_fit_radius = 0.3;
  EXPECT_EQ(stateConfigFromMetadata(describeAgentConfig(trained), with_bearing, "t.yaml").heading_fit_radius, 0.0);
  trained.state.heading_fit_radius = 0.3;
  EXPECT_DOUBLE_EQ(stateConfigFromMetadata(describeAgentConfig(trained), StateConfig(), "t.yaml").heading_fit_radius,
                   0.3);
  EXPECT_DOUBLE_EQ(
      agentConfigFromYaml(YAML::Load("state: {heading_fit_radius: 0.25}"), "p.yaml").state.heading_fit_radius, 0.25);
}

TEST(AgentConfig, TheFrontLaneIsStoredOnlyWhenSet)
{
  // A table trained before state.front_width keeps the sector's minimum whatever the preset that
  // loads it says; one trained with it keeps its width, with or without a heading.
  AgentConfig before;
  EXPECT_EQ(describeAgentConfig(before).count("state.front_width"), 0u);
  StateConfig with_lane;
  with_lane.front_width = 0.4;
  EXPECT_EQ(stateConfigFromMetadata(describeAgentConfig(before), with_lane, "t.yaml").front_width, 0.0);
  AgentConfig trained;
  trained.state.front_width = 0.4;
  EXPECT_EQ(describeAgentConfig(trained).at("state.front_width"), "0.4");
  EXPECT_DOUBLE_EQ(stateConfigFromMetadata(describeAgentConfig(trained), StateConfig(), "t.yaml").front_width, 0.4);
  trained.state.heading_bounds = { -10.0, 10.0 };
  EXPECT_DOUBLE_EQ(stateConfigFromMetadata(describeAgentConfig(trained), StateConfig(), "t.yaml").front_width, 0.4);
  EXPECT_DOUBLE_EQ(agentConfigFromYaml(YAML::Load("state: {front_width: 0.5}"), "p.yaml").state.front_width, 0.5);
}

TEST(AgentConfig, MissingFileNamesIt)
{
  try
  {
    loadYamlFile("/nonexistent/preset.yaml");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/preset.yaml"), std::string::npos);
  }
  try
  {
    loadYamlFile("/tmp");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()), "learner configuration '/tmp': is a directory, not a preset file");
  }
}

AgentConfig presetConfig(const std::string& name)
{
  return agentConfigFromYaml(loadYamlFile(kConfigDir + name + ".yaml"), name, kStrategySections);
}

TEST(TableConflicts, AResumedCheckpointMustContinueWithEveryStoredSetting)
{
  const AgentConfig run = presetConfig("default");
  const std::map<std::string, std::string> strategy = { { "strategy.lambda", "0.9" } };
  std::map<std::string, std::string> stored = describeAgentConfig(run);
  stored["strategy.lambda"] = "0.9";
  EXPECT_TRUE(tableConflicts(stored, run, strategy, TableUse::kResume, "c.yaml").empty());

  AgentConfig other = run;
  other.strategy.alpha = 0.2;
  other.state.right_bounds = { 0.3, 0.4, 0.5, 0.6, 0.7 };
  const std::vector<std::string> c = tableConflicts(stored, other, strategy, TableUse::kResume, "c.yaml");
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(c[0], "alpha: the table has 0.1, this run asks for 0.2");
  EXPECT_EQ(c[1].rfind("state.right_bounds: the table has [0.35, 0.45, 0.55, 0.75], this run asks for [0.3, 0.4", 0),
            0U)
      << c[1];
  try
  {
    checkTableFits(stored, other, strategy, TableUse::kResume, "c.yaml");
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("c.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("alpha: the table has 0.1, this run asks for 0.2"), std::string::npos) << what;
  }
  // A setting the checkpoint lacks (the preset added a strategy parameter) conflicts too.
  EXPECT_EQ(
      tableConflicts(stored, run, { { "strategy.lambda", "0.9" }, { "strategy.x", "1" } }, TableUse::kResume, "c.yaml"),
      std::vector<std::string>{ "strategy.x: the table has none, this run asks for 1" });
}

TEST(TableConflicts, AnInvalidStoredStateSpaceIsAnError)
{
  const AgentConfig run = presetConfig("paper");
  for (const std::string bounds : { "[0.45, 0.35, 0.55, 0.75]", "[0.35, nan, 0.55, 0.75]", "[]" })
  {
    std::map<std::string, std::string> stored = describeAgentConfig(run);
    stored["state.right_bounds"] = bounds;
    EXPECT_THROW(tableConflicts(stored, run, {}, TableUse::kResume, "c.yaml"), std::runtime_error) << bounds;
    EXPECT_THROW(tableConflicts(stored, run, {}, TableUse::kStart, "c.yaml"), std::runtime_error) << bounds;
  }
  std::map<std::string, std::string> stored = describeAgentConfig(run);
  stored["state.front_bounds"] = "[0.5, 0.75, 0.9]";
  EXPECT_THROW(tableConflicts(stored, run, {}, TableUse::kResume, "c.yaml"), std::runtime_error);
}

TEST(TableConflicts, AStartTableNeedsItsStatesAndActionsButNotItsLearningSettings)
{
  const AgentConfig paper = presetConfig("paper");
  const AgentConfig heading = presetConfig("default");
  const std::map<std::string, std::string> paper_table = describeAgentConfig(paper);
  AgentConfig faster = paper;
  faster.strategy.alpha = 0.5;
  faster.reward.collision_reward = -100.0;
  EXPECT_TRUE(tableConflicts(paper_table, faster, {}, TableUse::kStart, "t.yaml").empty());
  // The default preset has a heading and a faster hard left: a paper table does not fit it.
  const std::vector<std::string> c = tableConflicts(paper_table, heading, {}, TableUse::kStart, "t.yaml");
  bool names_heading = false;
  bool names_hard_left = false;
  for (const std::string& line : c)
  {
    names_heading = names_heading || line.rfind("state.heading_bounds: the table has none, this run asks for", 0) == 0;
    names_hard_left = names_hard_left || line.rfind("actions.hard_left: the table has none", 0) == 0;
  }
  EXPECT_TRUE(names_heading && names_hard_left) << testing::PrintToString(c);
  // A hand-written table stores no settings: the 60 paper states and actions.
  EXPECT_TRUE(tableConflicts({}, paper, {}, TableUse::kStart, "hand.yaml").empty());
  EXPECT_FALSE(tableConflicts({}, heading, {}, TableUse::kStart, "hand.yaml").empty());
}

TEST(AgentConfig, APresetIsDataTagsAreRejected)
{
  char tmpl[] = "/tmp/wallfollow_rl_preset_XXXXXX";
  const int fd = ::mkstemp(tmpl);
  ASSERT_GE(fd, 0);
  ::close(fd);
  {
    std::ofstream out(tmpl);
    out << "alpha: 0.1\nactions:\n  hard_left: !radians pi/2\n";
  }
  try
  {
    loadYamlFile(tmpl);
    ADD_FAILURE() << "a tagged value was read";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 3: the tag !radians is not supported"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(tmpl);
    out << "alpha: 0.1\nname: !!str 12\n";  // a standard YAML tag is fine
  }
  EXPECT_EQ(loadYamlFile(tmpl)["name"].as<std::string>(), "12");
  std::remove(tmpl);
}

TEST(AgentConfig, ParametersOverlayThePresetKeyByKey)
{
  YAML::Node preset = YAML::Load("alpha: 0.1\ngamma: 0.8\nreward: {band: 0.1, collision_reward: -5}\n");
  overlayYaml(preset, YAML::Load("alpha: 0.2\nreward: {collision_reward: -100}\nmode: train\n"));
  const AgentConfig c = agentConfigFromYaml(preset, "p", { "mode" });
  EXPECT_DOUBLE_EQ(c.strategy.alpha, 0.2);
  EXPECT_DOUBLE_EQ(c.strategy.gamma, 0.8);
  EXPECT_DOUBLE_EQ(c.reward.band, 0.1);
  EXPECT_DOUBLE_EQ(c.reward.collision_reward, -100.0);
}

TEST(TrainingRecipe, EachShippedPresetSaysHowItIsTrained)
{
  // The paper's 1000 episodes and no selection; the package default's 3000 with a checkpoint every
  // 100 (docs/results.md); the 60-state set-up's 1000, as its results row.
  const TrainingRecipe paper = trainingRecipeFromYaml(loadYamlFile(kConfigDir + "paper.yaml"), "paper.yaml");
  EXPECT_EQ(paper.episodes, 1000);
  EXPECT_EQ(paper.select_every, 0);
  EXPECT_EQ(paper.select_margin, kDefaultSelectionMargin);
  const TrainingRecipe def = trainingRecipeFromYaml(loadYamlFile(kConfigDir + "default.yaml"), "default.yaml");
  EXPECT_EQ(def.episodes, 3000);
  EXPECT_EQ(def.select_every, 100);
  EXPECT_EQ(def.select_margin, 0.0);  // the most crash-free checkpoint wins
  const TrainingRecipe sixty =
      trainingRecipeFromYaml(loadYamlFile(kConfigDir + "sixty_states.yaml"), "sixty_states.yaml");
  EXPECT_EQ(sixty.episodes, 1000);
  EXPECT_EQ(sixty.select_every, 0);
  // The training section is not a learning setting: the agent's parser accepts it.
  EXPECT_NO_THROW(agentConfigFromYaml(loadYamlFile(kConfigDir + "default.yaml"), "default.yaml", kStrategySections));
}

TEST(TrainingRecipe, WithoutASectionTheOldDefaultsAndBadValuesAreErrors)
{
  const TrainingRecipe none = trainingRecipeFromYaml(YAML::Load("alpha: 0.1"), "p.yaml");
  EXPECT_EQ(none.episodes, kDefaultTrainingEpisodes);
  EXPECT_EQ(none.select_every, 0);
  const TrainingRecipe some = trainingRecipeFromYaml(YAML::Load("training: {episodes: 30}"), "p.yaml");
  EXPECT_EQ(some.episodes, 30);
  EXPECT_EQ(some.select_every, 0);
  auto error = [](const std::string& text) {
    try
    {
      trainingRecipeFromYaml(YAML::Load(text), "p.yaml");
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("training: {episodes: 0}").find("training.episodes"), std::string::npos);
  EXPECT_NE(error("training: {episodes: 2.5}").find("integer"), std::string::npos);
  EXPECT_NE(error("training: {select_every: -1}").find("training.select_every"), std::string::npos);
  EXPECT_NE(error("training: {select_margin: 1.5}").find("training.select_margin' must be between 0 and 1"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(trainingRecipeFromYaml(YAML::Load("training: {select_margin: 0.05}"), "p.yaml").select_margin, 0.05);
  EXPECT_NE(error("training: {episode: 10}").find("unknown key 'training.episode'"), std::string::npos);
  EXPECT_NE(error("training: 3000").find("must be a map"), std::string::npos);
  EXPECT_NE(error("training: {episodes: lots}").find("training.episodes"), std::string::npos);
}

}  // namespace
}  // namespace wallfollow_rl

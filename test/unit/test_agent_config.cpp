#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <cstdio>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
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
  EXPECT_NE(errorOf("seed: -3").find("'seed' must be an integer >= 0"), std::string::npos);
  // A boolean is no number, and a number no boolean.
  EXPECT_NE(errorOf("alpha: true").find("'alpha' must be a number, got 'true'"), std::string::npos);
  EXPECT_NE(errorOf("reward: {graded: 1}").find("'reward.graded' must be true or false"), std::string::npos);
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

TEST(AgentConfig, DescribeHasEverySettingWhetherSetOrNot)
{
  // Format 2 stores every setting: nothing is left out because it has its default.
  const auto d = describeAgentConfig(AgentConfig());
  for (const char* key : { "actions.hard_left", "actions.straight", "state.front_width", "state.heading_bounds",
                           "state.heading_fit_radius", "state.right_bounds_front_close", "reward.graded",
                           "reward.clearance" })
  {
    EXPECT_EQ(d.count(key), 1U) << key;
  }
  EXPECT_EQ(d.at("state.heading_bounds"), "[]");
  EXPECT_EQ(agentConfigFromYaml(YAML::Load("actions: {hard_left: 1.82}"), "p.yaml").action.angular[kHardLeft], 1.82);
  EXPECT_THROW(agentConfigFromYaml(YAML::Load("actions: {hard_up: 1.0}"), "p.yaml"), std::exception);
}

TEST(AgentConfig, ActionSpeedsOutsideTheRobotsLimitsAreErrors)
{
  // A NaN turn once livelocked train.launch; speeds the robot cannot drive were accepted.
  EXPECT_NE(errorOf("actions: {hard_left: .nan}").find("line 1: 'actions.hard_left' must be finite"),
            std::string::npos)
      << errorOf("actions: {hard_left: .nan}");
  EXPECT_NE(errorOf("actions: {hard_left: 100}").find("'actions.hard_left' must be within +-1.82 rad/s"),
            std::string::npos);
  EXPECT_NE(errorOf("actions: {hard_right: -1.83}").find("'actions.hard_right'"), std::string::npos);
  EXPECT_NE(errorOf("linear_speed: .nan").find("'linear_speed' must be finite"), std::string::npos);
  for (const char* speed : { "-0.2", "0", "5", "0.27" })
  {
    EXPECT_NE(errorOf(std::string("linear_speed: ") + speed).find("'linear_speed' must be in (0, 0.26] m/s"),
              std::string::npos)
        << speed;
  }
  EXPECT_EQ(errorOf("linear_speed: 0.26\nactions: {hard_left: 1.82, hard_right: -1.82}"), "");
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

TableConfig tableOf(const AgentConfig& agent)
{
  TableConfig t;
  t.agent = agent;
  return t;
}

TEST(TableConflicts, AResumedCheckpointMustContinueWithEveryStoredSetting)
{
  AgentConfig run = presetConfig("default");
  run.strategy.extra["lambda"] = 0.9;
  const TableConfig stored = tableOf(run);
  EXPECT_TRUE(tableConflicts(stored, run, TableUse::kResume, "c.yaml").empty());

  AgentConfig other = run;
  other.strategy.alpha = 0.2;
  other.state.right_bounds = { 0.3, 0.4, 0.5, 0.6, 0.7 };
  const std::vector<std::string> c = tableConflicts(stored, other, TableUse::kResume, "c.yaml");
  ASSERT_EQ(c.size(), 2U);
  EXPECT_EQ(c[0], "alpha: the table has 0.1, this run asks for 0.2");
  EXPECT_EQ(c[1].rfind("state.right_bounds: the table has [0.35, 0.45, 0.55, 0.75], this run asks for [0.3, 0.4", 0),
            0U)
      << c[1];
  try
  {
    checkTableFits(stored, other, TableUse::kResume, "c.yaml");
    ADD_FAILURE() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("c.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("alpha: the table has 0.1, this run asks for 0.2"), std::string::npos) << what;
  }
  // The seed is left to the run, which names it with what to do.
  AgentConfig reseeded = run;
  reseeded.seed = 7;
  EXPECT_TRUE(tableConflicts(stored, reseeded, TableUse::kResume, "c.yaml").empty());
  // A parameter the checkpoint's strategy lacks (the preset added one) conflicts too.
  AgentConfig more = run;
  more.strategy.extra["x"] = 1.0;
  EXPECT_EQ(tableConflicts(stored, more, TableUse::kResume, "c.yaml"),
            std::vector<std::string>{ "strategy.x: the table has none, this run asks for 1" });
}

TEST(TableConflicts, AnInvalidStoredStateSpaceIsAnError)
{
  const AgentConfig run = presetConfig("paper");
  for (const std::vector<double>& bounds : std::vector<std::vector<double>>{
           { 0.45, 0.35, 0.55, 0.75 }, { 0.35, std::nan(""), 0.55, 0.75 }, {} })
  {
    TableConfig stored = tableOf(run);
    stored.agent.state.right_bounds = bounds;
    EXPECT_THROW(tableConflicts(stored, run, TableUse::kResume, "c.yaml"), std::runtime_error);
    EXPECT_THROW(tableConflicts(stored, run, TableUse::kStart, "c.yaml"), std::runtime_error);
  }
}

TEST(TableConflicts, AStartTableNeedsItsStatesAndActionsButNotItsLearningSettings)
{
  const AgentConfig paper = presetConfig("paper");
  const AgentConfig heading = presetConfig("default");
  const TableConfig paper_table = tableOf(paper);
  AgentConfig faster = paper;
  faster.strategy.alpha = 0.5;
  faster.reward.collision_reward = -100.0;
  EXPECT_TRUE(tableConflicts(paper_table, faster, TableUse::kStart, "t.yaml").empty());
  // The default preset has a heading and a faster hard left: a paper table does not fit it.
  const std::vector<std::string> c = tableConflicts(paper_table, heading, TableUse::kStart, "t.yaml");
  bool names_heading = false;
  bool names_hard_left = false;
  for (const std::string& line : c)
  {
    names_heading = names_heading || line.rfind("state.heading_bounds: the table has [], this run asks for", 0) == 0;
    names_hard_left = names_hard_left || line.rfind("actions.hard_left: the table has 1.57", 0) == 0;
  }
  EXPECT_TRUE(names_heading && names_hard_left) << testing::PrintToString(c);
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
  // Of the candidates at most 1 start of 167 short of the safest, the most crash-free with the
  // robot's latency and acceleration limits wins.
  EXPECT_EQ(def.select_margin, 0.01);
  ASSERT_TRUE(def.select_robust_to.latency && def.select_robust_to.accel_limits);
  EXPECT_EQ(*def.select_robust_to.latency, 0.1);
  EXPECT_TRUE(*def.select_robust_to.accel_limits);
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
  EXPECT_NE(error("training: {select_margin: 1.5}").find("training.select_margin' must be a number between 0 and 1"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(trainingRecipeFromYaml(YAML::Load("training: {select_margin: 0.05}"), "p.yaml").select_margin, 0.05);
  EXPECT_NE(error("training: {episode: 10}").find("unknown key 'training.episode'"), std::string::npos);
  EXPECT_NE(error("training: 3000").find("must be a map"), std::string::npos);
  EXPECT_NE(error("training: {episodes: lots}").find("training.episodes"), std::string::npos);
}

TEST(TrainingRecipe, TheSelectionsSecondJudgeTakesLatencyLimitsAndDropoutButNoScanRate)
{
  const TrainingRecipe r = trainingRecipeFromYaml(
      YAML::Load("training: {select_margin: 0.01, select_robust_to: {latency: 0.1, accel_limits: true}}"), "p.yaml");
  ASSERT_TRUE(r.select_robust_to.latency && r.select_robust_to.accel_limits);
  EXPECT_EQ(*r.select_robust_to.latency, 0.1);
  EXPECT_FALSE(r.select_robust_to.dropout || r.select_robust_to.scan_rate);
  EXPECT_FALSE(r.conditions.any());  // a judge's conditions, not the training's
  EXPECT_FALSE(trainingRecipeFromYaml(YAML::Load("training: {episodes: 30}"), "p.yaml").select_robust_to.any());
  const auto error = [](const std::string& map) {
    try
    {
      trainingRecipeFromYaml(YAML::Load("training: {select_robust_to: " + map + "}"), "p.yaml");
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{scan_rate: 5}").find("scan_rate"), std::string::npos) << error("{scan_rate: 5}");
  EXPECT_NE(error("{latency: 2}").find("latency"), std::string::npos) << error("{latency: 2}");
  EXPECT_NE(error("{latncy: 0.1}").find("latncy"), std::string::npos) << error("{latncy: 0.1}");
}

TEST(TrainingRecipe, ConditionsAreHeldAsThePresetSaysWithTheirRangesAndNoOtherKey)
{
  const std::string text = "alpha: 0.1\n"
                           "training:\n"
                           "  episodes: 30\n"
                           "  conditions:\n"
                           "    latency: 0.1\n"
                           "    accel_limits: true\n"
                           "    dropout: 0.05\n"
                           "    scan_rate: 5\n";
  const TrainingRecipe r = trainingRecipeFromYaml(YAML::Load(text), "p.yaml");
  ASSERT_TRUE(r.conditions.latency && r.conditions.accel_limits && r.conditions.dropout && r.conditions.scan_rate);
  EXPECT_EQ(*r.conditions.latency, 0.1);
  EXPECT_TRUE(*r.conditions.accel_limits);
  EXPECT_EQ(*r.conditions.dropout, 0.05);
  EXPECT_EQ(*r.conditions.scan_rate, 5.0);
  // Absent: nothing held, as before the key existed; one given, only that one.
  EXPECT_FALSE(trainingRecipeFromYaml(YAML::Load("training: {episodes: 30}"), "p.yaml").conditions.any());
  const TrainingRecipe one =
      trainingRecipeFromYaml(YAML::Load("training: {conditions: {accel_limits: false}}"), "p.yaml");
  ASSERT_TRUE(one.conditions.accel_limits);
  EXPECT_FALSE(*one.conditions.accel_limits);
  EXPECT_FALSE(one.conditions.latency || one.conditions.dropout || one.conditions.scan_rate);
  auto error = [](const std::string& conditions) {
    try
    {
      trainingRecipeFromYaml(YAML::Load("training:\n  episodes: 30\n  conditions:\n" + conditions), "p.yaml");
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto expectError = [&error](const std::string& conditions, const std::string& what) {
    const std::string got = error(conditions);
    EXPECT_NE(got.find("'p.yaml': line 4: "), std::string::npos) << got;
    EXPECT_NE(got.find(what), std::string::npos) << got;
  };
  expectError("    latency: 1.5\n", "'training.conditions.latency' must be a number between 0 and 1");
  expectError("    latency: -0.1\n", "'training.conditions.latency' must be a number between 0 and 1");
  expectError("    dropout: 2\n", "'training.conditions.dropout' must be a number between 0 and 1");
  expectError("    scan_rate: 0\n", "'training.conditions.scan_rate' must be a number in (0, 1000]");
  expectError("    scan_rate: 1001\n", "'training.conditions.scan_rate' must be a number in (0, 1000]");
  expectError("    accel_limits: 0.5\n", "training.conditions.accel_limits");
  expectError("    latncy: 0.1\n", "unknown key 'training.conditions.latncy'");
  // The preset shipped with conditions holds the robot's latency and limits.
  const TrainingRecipe real = trainingRecipeFromYaml(
      loadYamlFile(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/experiments/presets/previous_action_real.yaml"),
      "previous_action_real.yaml");
  ASSERT_TRUE(real.conditions.latency && real.conditions.accel_limits);
  EXPECT_EQ(*real.conditions.latency, 0.1);
  EXPECT_TRUE(*real.conditions.accel_limits);
  EXPECT_FALSE(real.conditions.dropout || real.conditions.scan_rate);
}

}  // namespace
}  // namespace wallfollow_rl

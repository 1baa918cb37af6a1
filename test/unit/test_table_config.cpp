#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{
namespace
{
TableConfig migrated(const std::map<std::string, std::string>& hyperparameters)
{
  return migrateFormatOne(hyperparameters, "sarsa_lambda", "t.yaml");
}

TEST(FormatOneMigration, ATableWithoutStateKeysHasThePapersStatesAndActions)
{
  // The hand-written table stores only its rule.
  const TableConfig t = migrated({ { "rule", "front close: hard_left" } });
  EXPECT_TRUE(StateSpace(t.agent.state).isPaperLayout());
  EXPECT_TRUE(t.agent.state.heading_bounds.empty());
  EXPECT_EQ(t.agent.action.angular, ActionConfig().angular);
  EXPECT_DOUBLE_EQ(t.agent.action.linear_speed, 0.2);
  EXPECT_FALSE(t.agent.reward.graded);
  EXPECT_EQ(t.agent.reward.clearance, 0.0);
  EXPECT_EQ(t.scan_rate, 10.0);
  EXPECT_EQ(t.model, "waffle_pi");
  EXPECT_EQ(t.recipe.episodes, 2000);
  EXPECT_EQ(t.recipe.select_every, 0);
  EXPECT_TRUE(t.agent.strategy.extra.empty());
}

TEST(FormatOneMigration, KeysFormatOneWroteOnlyWhenSetMeanTheirOldDefaultWhenAbsent)
{
  // A heading table of format 1 before the bearing and the front lane: both absent, so off.
  const TableConfig t = migrated({ { "state.right_bounds", "[0.35, 0.45, 0.55, 0.75]" },
                                   { "state.front_bounds", "[0.6, 0.75]" },
                                   { "state.heading_bounds", "[-10, 10]" },
                                   { "state.heading_sector", "[240, 300]" },
                                   { "state.heading_when_front_close", "false" },
                                   { "actions.hard_left", "1.82" },
                                   { "linear_speed", "0.1" },
                                   { "decision", "on_state_change" },
                                   { "reward.collision_reward", "-100" },
                                   { "sarsa_lambda.lambda", "0.7" },
                                   { "strategy.lambda", "0.7" } });
  EXPECT_EQ(t.agent.state.heading_bounds, (std::vector<double>{ -10, 10 }));
  EXPECT_EQ(t.agent.state.heading_sector.from_deg, 240.0);
  EXPECT_FALSE(t.agent.state.heading_when_front_close);
  EXPECT_EQ(t.agent.state.heading_fit_radius, 0.0);
  EXPECT_EQ(t.agent.state.front_width, 0.0);
  EXPECT_TRUE(t.agent.state.right_bounds_front_close.empty());
  EXPECT_EQ(t.agent.state.front_bounds[0], 0.6);
  EXPECT_EQ(t.agent.action.angular[kHardLeft], 1.82);
  EXPECT_DOUBLE_EQ(t.agent.action.angular[kSlightLeft], M_PI / 4.0);
  EXPECT_EQ(t.agent.action.linear_speed, 0.1);
  EXPECT_EQ(t.agent.decision, DecisionMode::kOnStateChange);
  EXPECT_EQ(t.agent.reward.collision_reward, -100.0);
  EXPECT_EQ(t.agent.strategy.extra, (std::map<std::string, double>{ { "lambda", 0.7 } }));
}

TEST(FormatOneMigration, AValueThatDoesNotReadNamesTheFileAndTheKey)
{
  for (const auto& [key, value] : std::map<std::string, std::string>{ { "state.diag_bound", "[1, 2" },
                                                                      { "actions.hard_left", "100" },
                                                                      { "linear_speed", "nan" },
                                                                      { "gamma", "fast" } })
  {
    try
    {
      migrated({ { key, value } });
      ADD_FAILURE() << key << " accepted";
    }
    catch (const ConfigError& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("t.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(key), std::string::npos) << what;
    }
  }
}

TEST(FormatTwo, ATableStoresItsWholeConfigurationAndReadsItBack)
{
  QTableFile f;
  f.metadata.algorithm = "sarsa_lambda";
  f.metadata.note = "a test";
  TableConfig& c = f.metadata.config;
  c.agent.decision = DecisionMode::kOnStateChange;
  c.agent.state.front_width = 0.4;
  c.agent.action.angular[kHardLeft] = 1.82;
  c.agent.strategy.extra["lambda"] = 0.7;
  c.recipe.episodes = 30;
  c.recipe.select_every = 10;
  c.recipe.world = "training";
  c.recipe.randomise.scan_rate = ValueRange{ 5.0, 10.0 };
  c.scan_rate = 5.0;
  c.model = "burger";
  const std::string text = qTableToYaml(f);
  EXPECT_NE(text.find("format_version: 2"), std::string::npos);
  EXPECT_NE(text.find("\n  scan_rate: 5\n  model: burger\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  sarsa_lambda:\n    lambda: 0.7\n"), std::string::npos) << text;
  const QTableFile g = qTableFromYaml(text, "t.yaml");
  EXPECT_EQ(describeAgentConfig(g.metadata.config.agent), describeAgentConfig(c.agent));
  EXPECT_EQ(g.metadata.config.recipe.episodes, 30);
  EXPECT_EQ(g.metadata.config.recipe.select_every, 10);
  EXPECT_EQ(g.metadata.config.recipe.world, "training");
  EXPECT_EQ(g.metadata.config.recipe.randomise.scan_rate->max, 10.0);
  EXPECT_FALSE(g.metadata.config.recipe.randomise.latency);
  EXPECT_EQ(g.metadata.config.scan_rate, 5.0);
  EXPECT_EQ(g.metadata.config.model, "burger");
  EXPECT_EQ(g.metadata.note, "a test");
  EXPECT_EQ(g.metadata.format_version, 2);
}

// What reading `text` with `from` replaced by `to` throws ("" if it reads).
std::string errorAfterEdit(const std::string& text, const std::string& from, const std::string& to)
{
  std::string edited = text;
  const std::size_t at = edited.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  edited.replace(at, from.size(), to);
  try
  {
    qTableFromYaml(edited, "t.yaml");
  }
  catch (const ConfigError& e)
  {
    return std::string(e.what());
  }
  return std::string();
}

TEST(FormatTwo, NothingIsInferredFromAbsenceAndUnknownKeysAreErrors)
{
  QTableFile f;
  f.metadata.algorithm = "sarsa_lambda";
  const std::string text = qTableToYaml(f);
  const auto error = [&text](const std::string& from, const std::string& to) { return errorAfterEdit(text, from, to); };
  EXPECT_NE(error("    front_width: 0\n", "").find("missing 'config.state.front_width'"), std::string::npos);
  EXPECT_NE(error("  model: waffle_pi\n", "").find("missing 'config.model'"), std::string::npos);
  EXPECT_NE(error("  note: \"\"\n", "").find("missing 'metadata.note'"), std::string::npos);
  EXPECT_NE(error("    front_width: 0\n", "    front_width: 0\n    front_wdth: 0\n")
                .find("unknown key 'config.state.front_wdth'"),
            std::string::npos);
  EXPECT_NE(error("  model: waffle_pi\n", "  model: waffle_pi\n  colour: red\n").find("unknown key 'config.colour'"),
            std::string::npos);
  EXPECT_NE(error("  model: waffle_pi\n", "  model: tank\n").find("'config.model' must be a TurtleBot3 model"),
            std::string::npos);
  EXPECT_NE(error("format_version: 2", "format_version: 3").find("'format_version' must be 1 or 2, got 3"),
            std::string::npos);
}

TEST(FormatTwo, ATableRecordsItsSelectionsSecondJudge)
{
  QTableFile f;
  f.metadata.algorithm = "sarsa_lambda";
  EXPECT_EQ(qTableToYaml(f).find("select_robust_to"), std::string::npos);
  f.metadata.config.recipe.select_robust_to.latency = 0.1;
  f.metadata.config.recipe.select_robust_to.accel_limits = true;
  const std::string text = qTableToYaml(f);
  EXPECT_NE(text.find("\n    select_robust_to:\n      latency: 0.1\n      accel_limits: true\n"), std::string::npos)
      << text;
  const FixedConditions back = qTableFromYaml(text, "t.yaml").metadata.config.recipe.select_robust_to;
  ASSERT_TRUE(back.latency && back.accel_limits);
  EXPECT_EQ(*back.latency, 0.1);
  EXPECT_FALSE(qTableFromYaml(text, "t.yaml").metadata.config.recipe.conditions.any());
}

TEST(FormatTwo, ATableRecordsTheConditionsItWasTrainedUnderAndOneWithoutThemReadsAsBefore)
{
  QTableFile f;
  f.metadata.algorithm = "sarsa_lambda";
  const std::string none = qTableToYaml(f);
  // None held: no conditions key, the file as before they were recorded.
  EXPECT_EQ(none.find("conditions"), std::string::npos) << none;
  EXPECT_FALSE(qTableFromYaml(none, "t.yaml").metadata.config.recipe.conditions.any());
  f.metadata.config.recipe.conditions.latency = 0.1;
  f.metadata.config.recipe.conditions.accel_limits = true;
  f.metadata.config.recipe.conditions.scan_rate = 5.0;
  const std::string text = qTableToYaml(f);
  EXPECT_NE(text.find("\n    conditions:\n      latency: 0.1\n      accel_limits: true\n      scan_rate: 5\n"
                      "  scan_rate: 10\n"),
            std::string::npos)
      << text;
  const FixedConditions back = qTableFromYaml(text, "t.yaml").metadata.config.recipe.conditions;
  ASSERT_TRUE(back.latency && back.accel_limits && back.scan_rate);
  EXPECT_EQ(*back.latency, 0.1);
  EXPECT_TRUE(*back.accel_limits);
  EXPECT_EQ(*back.scan_rate, 5.0);
  EXPECT_FALSE(back.dropout);
  // Read as a preset's: out of range or unknown, an error naming the file, line and key.
  const auto error = [&text](const std::string& from, const std::string& to) { return errorAfterEdit(text, from, to); };
  const std::string range = error("      latency: 0.1\n", "      latency: 3\n");
  EXPECT_NE(range.find("t.yaml"), std::string::npos) << range;
  EXPECT_NE(range.find("line "), std::string::npos) << range;
  EXPECT_NE(range.find("'config.training.conditions.latency' must be a number between 0 and 1"), std::string::npos)
      << range;
  EXPECT_NE(error("      scan_rate: 5\n", "      scan_rate: 5\n      noise: 1\n")
                .find("unknown key 'config.training.conditions.noise'"),
            std::string::npos);
}

TEST(FormatOneMigration, ItsDefaultsAreTheSettingsOfToday)
{
  // When a default changes, this fails: the migration must keep the value format 1 meant.
  EXPECT_EQ(describeAgentConfig(migrated({}).agent), describeAgentConfig(AgentConfig()));
  // Format 1 recorded no conditions: none held (the literal lists the key, empty).
  EXPECT_FALSE(migrated({}).recipe.conditions.any());
  EXPECT_FALSE(migrated({}).recipe.randomise.any());
}

const std::string kFixtures = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/test/fixtures/";

TEST(FormatOneMigration, AFormatOneTableOfTheDefaultPresetComesBackWithItsConfiguration)
{
  // Trained by the format-1 train_fast --seed 3 --episodes 400 (the default preset).
  const QTableFile old = loadQTable(kFixtures + "q_table_format1_default.yaml");
  EXPECT_EQ(old.metadata.format_version, 1);
  AgentConfig preset = agentConfigFromYaml(loadYamlFile(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/default.yaml"),
                                           "default.yaml", { "sarsa_lambda" });
  preset.seed = 3;
  preset.strategy.extra = { { "lambda", 0.9 }, { "replacing_traces", 1.0 } };
  EXPECT_EQ(describeAgentConfig(old.metadata.config.agent), describeAgentConfig(preset));
  EXPECT_EQ(StateSpace(old.metadata.config.agent.state).numStates(), old.table.numStates());
  // Written again it is format 2, with the same values and configuration.
  const QTableFile again = qTableFromYaml(qTableToYaml(old), "again.yaml");
  EXPECT_EQ(again.metadata.format_version, 2);
  EXPECT_TRUE(again.table == old.table);
  EXPECT_EQ(describeAgentConfig(again.metadata.config.agent), describeAgentConfig(preset));
}

TEST(FormatOneMigration, TheFormatOneHandWrittenTableIsTheCommittedOne)
{
  const QTableFile old = loadQTable(kFixtures + "q_table_format1_hand.yaml");
  const QTableFile now = loadQTable(std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/config/hand_table.yaml");
  EXPECT_EQ(now.metadata.format_version, 2);
  EXPECT_TRUE(old.table == now.table);
  EXPECT_EQ(describeAgentConfig(old.metadata.config.agent), describeAgentConfig(now.metadata.config.agent));
  EXPECT_TRUE(StateSpace(old.metadata.config.agent.state).isPaperLayout());
}

}  // namespace
}  // namespace wallfollow_rl

// Reads an AgentConfig from YAML: the presets in config/ and the learner's private parameters (the
// node turns its parameter tree into YAML), so both paths share one parser with one set of names.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/sim_randomisation.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{

// Top level: decision, alpha, gamma, linear_speed, seed, and the maps state, reward,
// exploration, episode, training (see config/default.yaml). Missing keys keep the struct defaults.
// Any other top-level key must be in `also_allowed` (the caller's own keys and the update strategies'
// sections: strategySectionNames). Throws std::runtime_error naming `source` and the field.
AgentConfig agentConfigFromYaml(const YAML::Node& root, const std::string& source,
                                const std::set<std::string>& also_allowed = {});
// The same from a map of a file being read (a Q-table's `config`: complete(), every key needed);
// finishes `top`.
AgentConfig agentConfigFrom(YamlMap top, const std::set<std::string>& also_allowed);

// The margin train_fast --select-margin and the learner's ~select_margin use unless told: 3 % of
// the selection starts (4 of the 139 of gen:3000-3019), chosen on the validation worlds against 0
// and 2 % (docs/results.md). It keeps the time in band of a run whose safest checkpoint rides the
// corridor offset (seed 8 of the default: 23 % in band where a checkpoint 4 starts short keeps 74 %).
constexpr double kDefaultSelectionMargin = 0.03;

// The selection worlds of a preset without training.select_worlds: seeds that neither the
// training nor the validation or held-out worlds use.
constexpr const char* kDefaultSelectWorlds = "gen:3000-3019";

// How a preset is trained when the command line does not say (train.launch episodes:=,
// select_every:= and select_margin:=, train_fast --episodes, --select-every and --select-margin):
// its `training` map. A preset without one trains kDefaultTrainingEpisodes and keeps the last table.
constexpr int kDefaultTrainingEpisodes = 2000;
struct TrainingRecipe
{
  int episodes = kDefaultTrainingEpisodes;  // >= 1
  int select_every = 0;                     // checkpoint selection every N episodes; 0: none
  double select_margin = kDefaultSelectionMargin;  // chooseCheckpoint's margin, 0..1
  std::string world;          // the training world (a name or path); empty: the tool's default (paper)
  std::string select_worlds;  // the selection's world list; empty: the tool's default
  SimRandomisation randomise;  // conditions drawn at every training episode's reset; none by default
  FixedConditions conditions;  // conditions held for the training and its judging; none by default
  // The checkpoint selection's second judge: the candidates within select_margin of the most
  // crash-free compete on their starts crash-free under these conditions (latency, accel_limits,
  // dropout), then on time in band; none by default (they compete on time in band).
  FixedConditions select_robust_to;
};

// root["training"]: the keys episodes and select_every (integers), select_margin (0..1), world and
// select_worlds (strings), randomise (a map of latency, dropout, scan_rate: [MIN, MAX], and
// accel_limits: a chance) and conditions (a map of latency: s in [0, 1], accel_limits: a bool,
// dropout: 0..1, scan_rate: Hz in (0, 1000]; optional even in a complete map, a table's: absent,
// nothing is held) and select_robust_to (the same map without scan_rate; optional likewise), nothing
// else. Throws std::runtime_error naming `source` and the field.
TrainingRecipe trainingRecipeFromYaml(const YAML::Node& root, const std::string& source);
// The same from the map `training` itself; finishes it.
TrainingRecipe trainingRecipeFrom(YamlMap training);

// The extra parameters of strategy `algorithm`: the map at root[algorithm] (numbers; booleans
// become 1 and 0). Empty when there is no such section.
std::map<std::string, double> strategyExtraFromYaml(const YAML::Node& root, const std::string& algorithm,
                                                    const std::string& source);

// The top-level keys of the strategies `names` (for "my_pkg/td_zero" the section my_pkg).
std::set<std::string> strategySectionNames(const std::vector<std::string>& names);

// Applies a command-line override "a.b=value" to a preset tree (the value is parsed as YAML, so
// numbers, booleans and lists keep their type). Throws std::invalid_argument without a "=" or with
// an empty key part (".gamma", "a..b").
void applyYamlOverride(YAML::Node root, const std::string& assignment);

// Parses a YAML file; throws std::runtime_error naming it, also for a tag such as `!radians`
// (presets are data: nothing in them is evaluated).
YAML::Node loadYamlFile(const std::string& path);

// Copies every key of the map `overlay` into `base`, merging nested maps (an overlay key wins).
void overlayYaml(YAML::Node base, const YAML::Node& overlay);

// Every setting, flattened ("reward.collision_reward" -> "-100", "strategy.lambda" for the
// strategy's section), to compare a table's configuration with a run's.
std::map<std::string, std::string> describeAgentConfig(const AgentConfig& config);

const char* decisionModeName(DecisionMode mode);
const char* discountModeName(DiscountMode mode);

}  // namespace wallfollow_rl

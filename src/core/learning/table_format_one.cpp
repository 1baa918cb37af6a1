// The one migration of a format-1 table: its flattened hyperparameters over format 1's defaults,
// read as format 2 is (q_table_file.hpp, migrateFormatOne; docs/design.md, "Q-table files").
#include <set>
#include <string>

#include "wallfollow_rl/q_table_file.hpp"

#include "table_config.hpp"

namespace wallfollow_rl
{
namespace
{
// What a format-1 table meant by a key it did not store; every key of a configuration is here,
// so that the migrated configuration is complete (it is read as format 2 is, every key needed).
const char* const kFormatOneDefaults = R"(
decision: every_step
discount: per_scan
alpha: 0.1
gamma: 0.8
linear_speed: 0.2
seed: 0
state:
  right_sector: [245, 335]
  front_sector: [-30, 30]
  diag_sector: [-90, 0]
  left_sector: [45, 135]
  right_bounds: [0.35, 0.45, 0.55, 0.75]
  right_bounds_front_close: []
  front_bounds: [0.5, 0.75]
  front_width: 0
  diag_bound: 0.5
  left_bound: 0.75
  heading_bounds: []
  heading_sector: [230, 310]
  heading_max_range: 1.2
  heading_min_points: 6
  heading_fit_radius: 0
  heading_when_front_close: true
  previous_action: false
actions:
  hard_left: 1.5707963267948966
  slight_left: 0.7853981633974483
  straight: 0
  slight_right: -0.7853981633974483
  hard_right: -1.5707963267948966
reward:
  desired_distance: 0.5
  band: 0.1
  in_band_reward: 5
  sine_amplitude: 5
  sine_offset: 0.5
  sine_divisor: 6
  front_weight: 1
  mirror_close: false
  graded: false
  clearance: 0
  clearance_weight: 0
  hard_turn_weight: 0.5
  collision_reward: -5
exploration:
  epsilon_start: 0.9
  epsilon_end: 0.1
  temperature: 10
episode:
  end_on_collision: true
  stuck_time: 30
  time_limit: 120
  good_band: 0.05
training:
  episodes: 2000
  select_every: 0
  select_margin: 0.03
  world: ""
  select_worlds: ""
  randomise: {}
  conditions: {}
scan_rate: 10
model: waffle_pi
)";

}  // namespace

TableConfig migrateFormatOne(const std::map<std::string, std::string>& hyperparameters, const std::string& algorithm,
                             const std::string& source)
{
  YAML::Node root = YAML::Load(kFormatOneDefaults);
  // A table that stores no state key at all (the hand-written one) has the paper's 60 states: the
  // defaults above. The strategy's section holds its `ALGORITHM.key` entries.
  YAML::Node parameters(YAML::NodeType::Map);
  const std::string prefix = algorithm + ".";
  static const std::set<std::string> sections = { "state", "actions", "reward", "exploration", "episode" };
  for (const auto& kv : hyperparameters)
  {
    const std::size_t dot = kv.first.find('.');
    const std::string head = kv.first.substr(0, dot);
    const bool setting = dot == std::string::npos && root[head] && !root[head].IsMap();  // decision, alpha, ...
    const bool in_section = dot != std::string::npos && sections.count(head) > 0;
    const bool parameter = kv.first.rfind(prefix, 0) == 0;
    if (!setting && !in_section && !parameter)
    {
      // A copy format 1 also kept ("strategy.lambda" of the preset's section, beside the
      // strategy's own "sarsa_lambda.lambda") or free text (the hand-written table's "rule").
      continue;
    }
    YAML::Node value;
    try
    {
      value = YAML::Load(kv.second);
    }
    catch (const YAML::Exception&)
    {
      throw ConfigError("Q-table file '" + source + "': metadata.hyperparameters." + kv.first + ": not YAML: '" +
                            kv.second + "'",
                        source, 0, "metadata.hyperparameters." + kv.first);
    }
    if (setting)
    {
      root[head] = value;
    }
    else if (in_section)
    {
      root[head][kv.first.substr(dot + 1)] = value;
    }
    else
    {
      parameters[kv.first.substr(prefix.size())] = value;
    }
  }
  putStrategySection(root, algorithm, parameters);
  return tableConfigFrom(YamlMap(tableReader(source + " (format 1, metadata.hyperparameters)"), root), algorithm);
}

}  // namespace wallfollow_rl

// Every setting of an AgentConfig, named once: a preset is read, a Q-table's configuration is
// written and a configuration is flattened for comparison by walking this one list with a
// visitor (ConfigReadVisit in agent_config.cpp, the writer and describer in table_config.cpp).
// A new setting is one line here.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/agent.hpp"

namespace wallfollow_rl
{

inline const std::vector<std::pair<std::string, DecisionMode>>& decisionOptions()
{
  static const std::vector<std::pair<std::string, DecisionMode>> options{
    { "every_step", DecisionMode::kEveryStep }, { "on_state_change", DecisionMode::kOnStateChange }
  };
  return options;
}

inline const std::vector<std::pair<std::string, DiscountMode>>& discountOptions()
{
  static const std::vector<std::pair<std::string, DiscountMode>> options{
    { "per_scan", DiscountMode::kPerScan }, { "per_decision", DiscountMode::kPerDecision }
  };
  return options;
}

// `Config` is AgentConfig or const AgentConfig; `v` has number, integer, boolean, list (any
// length of at least N), array, sector, choice, seed and section(name, body).
template <typename Visit, typename Config>
void visitAgentConfig(Visit& v, Config& c)
{
  v.choice("decision", c.decision, decisionOptions());
  v.choice("discount", c.discount, discountOptions());
  v.number("alpha", c.strategy.alpha);
  v.number("gamma", c.strategy.gamma);
  v.number("linear_speed", c.action.linear_speed);
  v.seed("seed", c.seed);
  v.section("state", [&c](auto& s) {
    s.sector("right_sector", c.state.right);
    s.sector("front_sector", c.state.front);
    s.sector("diag_sector", c.state.diag);
    s.sector("left_sector", c.state.left);
    s.list("right_bounds", c.state.right_bounds, 1);
    s.list("right_bounds_front_close", c.state.right_bounds_front_close, 0);
    s.array("front_bounds", c.state.front_bounds);
    s.number("front_width", c.state.front_width);
    s.number("diag_bound", c.state.diag_bound);
    s.number("left_bound", c.state.left_bound);
    s.list("heading_bounds", c.state.heading_bounds, 0);
    s.sector("heading_sector", c.state.heading_sector);
    s.number("heading_max_range", c.state.heading_max_range);
    s.integer("heading_min_points", c.state.heading_min_points);
    s.number("heading_fit_radius", c.state.heading_fit_radius);
    s.boolean("heading_when_front_close", c.state.heading_when_front_close);
    s.boolean("previous_action", c.state.previous_action);
  });
  v.section("actions", [&c](auto& s) {
    for (int a = 0; a < kNumActions; ++a)
    {
      s.number(actionName(a), c.action.angular[static_cast<std::size_t>(a)]);
    }
  });
  v.section("reward", [&c](auto& s) {
    s.number("desired_distance", c.reward.desired_distance);
    s.number("band", c.reward.band);
    s.number("in_band_reward", c.reward.in_band_reward);
    s.number("sine_amplitude", c.reward.sine_amplitude);
    s.number("sine_offset", c.reward.sine_offset);
    s.number("sine_divisor", c.reward.sine_divisor);
    s.number("front_weight", c.reward.front_weight);
    s.boolean("mirror_close", c.reward.mirror_close);
    s.boolean("graded", c.reward.graded);
    s.number("clearance", c.reward.clearance);
    s.number("clearance_weight", c.reward.clearance_weight);
    s.number("hard_turn_weight", c.reward.hard_turn_weight);
    s.number("collision_reward", c.reward.collision_reward);
  });
  v.section("exploration", [&c](auto& s) {
    s.number("epsilon_start", c.exploration.epsilon_start);
    s.number("epsilon_end", c.exploration.epsilon_end);
    s.number("temperature", c.exploration.temperature);
  });
  v.section("episode", [&c](auto& s) {
    s.boolean("end_on_collision", c.episode.end_on_collision);
    s.number("stuck_time", c.episode.stuck_time);
    s.number("time_limit", c.episode.time_limit);
    s.number("good_band", c.episode.good_band);
  });
}

}  // namespace wallfollow_rl

// A format-2 table's `config` map, written and read (table_config.cpp, for q_table_file.cpp).
#pragma once

#include <string>
#include <vector>

#include "wallfollow_rl/q_table_file.hpp"

namespace wallfollow_rl
{

// Every setting of `config`, laid out as a preset (the strategy's parameters under its name).
YAML::Node tableConfigToYaml(const TableConfig& config, const std::string& algorithm);

// `config` read with every key needed (YamlMap::complete) and finished.
TableConfig tableConfigFrom(YamlMap config, const std::string& algorithm);

// The key of a strategy's section at the top level and the path below it ("my_pkg/td_zero").
std::vector<std::string> strategyPath(const std::string& algorithm);

// Sets `parameters` as `algorithm`'s section of `root`, nested along strategyPath.
void putStrategySection(YAML::Node& root, const std::string& algorithm, YAML::Node parameters);

// Errors "Q-table file 'SOURCE': ...".
YamlReader tableReader(const std::string& source);

}  // namespace wallfollow_rl

// Many worlds as one: each placed in a cell of a grid, far enough from its neighbours that no beam
// and no robot can cross from one to the next. A simulator (node or in-process) that loads one
// world then trains on all of them, its starts taken in turn, with no world switching anywhere.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

struct TilingConfig
{
  std::string name = "tiled";
  // Free space between the bounding boxes of neighbouring worlds (m): more than the LDS-01's
  // 3.5 m range, so even a world that is not closed cannot see or reach its neighbour.
  double gap = 4.0;
};

// The worlds side by side in rows (about as many columns as rows), in the order given. Every wall,
// circle, start and region is moved with its world and renamed "<k>_<name>" (k = its world's
// 0-based index), so names stay unique; the laps and tasks of the parts do not carry over (a lap
// of the whole has no meaning). The description lists the parts by the names given (a path by its
// world's name). Throws
// std::invalid_argument for an empty list or a gap that is not positive and finite, and
// WorldError (from parseWorld) when the result breaks a world rule.
World tileWorlds(const std::vector<std::pair<std::string, World>>& worlds, const TilingConfig& config = TilingConfig());

}  // namespace wallfollow_rl

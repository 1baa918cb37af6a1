// A list of worlds as the tools and the learner take it on the command line or as a parameter.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// The worlds of a comma-separated list, each item
// - a name (worlds_dir/NAME.yaml) or a path to a world file;
// - dir:DIR: every DIR/*.yaml, sorted by path;
// - gen:A-B (or gen:A): the generated worlds of seeds A..B, exactly as generate_world writes and
//   the loader reads them back;
// - FAMILY:A-B (or FAMILY:A), FAMILY a world family of world_families.hpp (polygon, pillars,
//   clutter, furniture, floorplan, curved): that family's worlds of seeds A..B;
// - families:A-B: every family's world for each seed A..B, seed by seed;
// with the name each is known by (its path, gen:SEED or FAMILY:SEED). Throws std::invalid_argument for an
// empty list or a bad item, and the loader's error for a bad world file.
std::vector<std::pair<std::string, World>> loadWorldList(const std::string& list, const std::string& worlds_dir);

}  // namespace wallfollow_rl

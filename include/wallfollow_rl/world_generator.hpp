// Seeded random training worlds (worlds/README.md "Generated worlds"): a rectangular room with wall
// stubs (I-turns), thick walls, blocks (outside corners), an optional notch (L-shaped room) and at
// least one dead-end corridor (U-turn), rotated and translated at random, with starts and lap
// checkpoints along the path of a right-wall follower at 0.5 m. ROS-free and clock-free: the world
// depends on the seed and the config only, so a seed names a world.
#pragma once

#include <cstdint>
#include <string>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// Ranges are [min, max], drawn uniformly. Lengths in m. The defaults give rooms a PD wall follower
// (pd_wall_follower.hpp) laps without a collision; tighter gaps or corridors may not.
struct WorldGeneratorConfig
{
  // Room interior, before rotation: x extent (length) and y extent (width).
  double room_length_min = 5.0;
  double room_length_max = 9.0;
  double room_width_min = 4.0;
  double room_width_max = 7.0;
  double outer_wall_thickness = 0.1;  // as the shipped worlds

  // Free space kept between any two features and between a feature and every wall it does not
  // stand on: a follower at 0.5 m from both sides of a gap needs about 1 m plus its width.
  double min_gap = 1.2;

  // Features standing on one side wall (stubs, thick walls, blocks), drawn in [min, max]; each
  // that cannot be placed without breaking min_gap after `placement_attempts` draws is dropped.
  int side_features_min = 2;
  int side_features_max = 4;
  double thick_wall_probability = 0.25;  // of a stub being a thick wall instead of a thin one
  double block_probability = 0.35;       // of a side feature being a block
  double stub_length_min = 1.2;          // out of the wall; the I-turn is around its free end
  double stub_length_max = 2.5;
  double stub_thickness_min = 0.05;
  double stub_thickness_max = 0.1;
  double thick_wall_thickness_min = 0.15;
  double thick_wall_thickness_max = 0.3;
  double block_length_min = 1.0;  // along the wall
  double block_length_max = 2.5;
  double block_depth_min = 0.6;  // out of the wall
  double block_depth_max = 1.2;

  // Dead ends: a thin wall parallel to a side wall, hanging from the wall at the corner the
  // follower reaches next, as paper.yaml's corridor. At least corridors_min (>= 1) per world.
  int corridors_min = 1;
  int corridors_max = 2;
  // Free width between the side wall and the corridor wall. Not below 0.95: with 0.90 - 0.95 m
  // the PD baseline touched the corridor wall in 7 of 500 worlds (its U-turn needs the room).
  double corridor_width_min = 0.95;
  double corridor_width_max = 1.3;
  double corridor_depth_min = 0.8;  // length of the corridor wall
  double corridor_depth_max = 2.0;
  double corridor_wall_thickness_min = 0.05;
  double corridor_wall_thickness_max = 0.1;

  // A notch cuts a rectangle out of one free corner (an L-shaped room: one more inside corner
  // and an outside corner).
  double notch_probability = 0.4;
  double notch_size_min = 1.0;
  double notch_size_max = 2.0;

  // Starts: 0.5 m from the wall on the robot's right, heading along it (counter-clockwise lap),
  // on straight stretches at least start_end_margin from their ends, with the whole footprint
  // at least start_clearance from every wall.
  int starts_min = 6;
  int starts_max = 8;
  double wall_distance = 0.5;  // the paper's d_w
  double start_clearance = 0.15;
  double start_end_margin = 0.6;

  // The room is rotated by a uniform angle in [-pi, pi) when `rotate` and translated by up to
  // max_translation in x and y.
  bool rotate = true;
  double max_translation = 5.0;

  // Whole-world re-draws before generateWorld gives up (std::runtime_error).
  int world_attempts = 50;
  int placement_attempts = 200;
};

// Throws std::invalid_argument naming the first bad field: a range with min > max or min <= 0, a
// count range that is empty (corridors_min must be >= 1), a non-positive distance.
void validateWorldGeneratorConfig(const WorldGeneratorConfig& config);

// Distance (m) from the robot's footprint (RobotConfig's rectangle in base_footprint) at `pose`
// to the nearest wall of `world`; 0 when they overlap. The generator keeps it >= start_clearance
// for every start.
double footprintClearance(const World& world, const Pose2D& pose);

// Throws std::invalid_argument for inconsistent ranges (min > max, non-positive sizes, ...), and
// std::runtime_error when no world meeting the constraints was found in world_attempts draws.
World generateWorld(std::uint64_t seed, const WorldGeneratorConfig& config = WorldGeneratorConfig());

}  // namespace wallfollow_rl

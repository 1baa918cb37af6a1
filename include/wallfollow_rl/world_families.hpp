// Seeded world families beside the generated rooms of world_generator.hpp (worlds/README.md "World
// families"): polygonal rooms, pillars, clutter near walls, furniture as a scanner 0.13 m above the
// floor sees it, multi-room floor plans and curved walls. A family name and a seed name one world;
// ROS-free and clock-free. Every world has at least starts_min starts 0.5 m from a wall on the
// robot's right, heading along it, with the whole footprint clear of every wall and circle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

enum class WorldFamily
{
  polygon,
  pillars,
  clutter,
  furniture,
  floorplan,
  curved
};

// Every family's name, in the order above ("polygon", "pillars", ...).
const std::vector<std::string>& worldFamilyNames();
std::string worldFamilyName(WorldFamily family);
// Throws std::invalid_argument naming the known families for an unknown name.
WorldFamily worldFamilyFromName(const std::string& name);

// Ranges are [min, max], drawn uniformly; lengths in m, angles in degrees. Shared by every family.
struct FamilyRoomConfig
{
  double wall_thickness = 0.1;
  double wall_distance = 0.5;     // the paper's d_w: starts are this far from the wall on their right
  double start_clearance = 0.15;  // footprint to every wall and circle at a start
  double start_end_margin = 0.6;  // free straight wall behind and ahead of a start, and free space ahead
  int starts_min = 6;
  int starts_max = 8;
  // Free space between two features (groups) and between a feature and every wall it does not
  // stand against.
  double min_gap = 1.2;
  bool rotate = true;  // by a uniform angle about the room's centre
  double max_translation = 5.0;
  int world_attempts = 100;      // whole-world draws before std::runtime_error
  int placement_attempts = 200;  // draws of one feature before it is dropped
};

// Polygonal rooms: a star-shaped polygon around the centre (regular hexagons and octagons among
// them), every convex interior angle in [convex_angle_min, convex_angle_max] and every reflex one
// (a corner pulled in) in [reflex_angle_min, reflex_angle_max].
struct PolygonFamilyConfig
{
  int vertices_min = 5;
  int vertices_max = 8;
  double radius_min = 3.0;  // centre to a vertex
  double radius_max = 4.5;
  double regular_probability = 0.25;  // a regular hexagon or octagon
  double angle_jitter = 0.15;         // of a vertex's bearing, as a fraction of 360 deg / vertices
  double reflex_probability = 0.3;    // of a vertex being pulled in
  double reflex_radius_min = 0.2;     // as a fraction of the room's radius
  double reflex_radius_max = 0.5;
  double convex_angle_min = 60.0;
  double convex_angle_max = 150.0;
  double reflex_angle_min = 200.0;
  double reflex_angle_max = 270.0;
  double edge_length_min = 1.5;
};

// A rectangular room with free-standing pillars: round (a circle) or square, alone or in rows,
// in the open (at least min_gap from every wall) or near a wall.
struct PillarsFamilyConfig
{
  double room_length_min = 6.0;
  double room_length_max = 10.0;
  double room_width_min = 5.0;
  double room_width_max = 8.0;
  int groups_min = 3;  // single pillars and rows
  int groups_max = 6;
  double size_min = 0.1;  // diameter or side
  double size_max = 0.4;
  double round_probability = 0.5;
  double row_probability = 0.4;  // of a group after the first (a row) being a row
  double near_wall_probability = 0.5;
  int row_pillars_min = 3;
  int row_pillars_max = 5;
  double row_spacing_min = 1.2;  // centre to centre
  double row_spacing_max = 2.0;
  double near_wall_gap_min = 0.05;  // pillar to wall
  double near_wall_gap_max = 1.0;
};

// A rectangular room with small obstacles near the walls, clusters with gaps narrower than the
// robot (0.31 m: followed round as wall) and short free-standing walls.
struct ClutterFamilyConfig
{
  double room_length_min = 5.0;
  double room_length_max = 9.0;
  double room_width_min = 4.0;
  double room_width_max = 7.0;
  double size_min = 0.05;  // an obstacle's diameter or side
  double size_max = 0.3;
  double round_probability = 0.5;
  int obstacles_min = 3;  // single obstacles
  int obstacles_max = 7;
  double wall_gap_min = 0.15;  // obstacle to wall
  double wall_gap_max = 1.0;
  int clusters_min = 1;  // rows of 2-4 obstacles along a wall, every gap narrow
  int clusters_max = 2;
  double narrow_gap_min = 0.05;  // between the obstacles of a cluster and from it to the wall
  double narrow_gap_max = 0.28;
  int short_walls_min = 1;
  int short_walls_max = 2;
  double short_wall_length_min = 0.4;
  double short_wall_length_max = 1.2;
  double short_wall_thickness = 0.05;
};

// A rectangular room with furniture as a scanner 0.13 m up sees it: tables and chairs as their
// legs, shelves and cabinets as boxes standing off the wall, beds and sofas as boxes against it.
struct FurnitureFamilyConfig
{
  double room_length_min = 5.0;
  double room_length_max = 9.0;
  double room_width_min = 4.0;
  double room_width_max = 7.0;
  int pieces_min = 3;
  int pieces_max = 6;
  double table_length_min = 0.8;
  double table_length_max = 1.8;
  double table_width_min = 0.6;
  double table_width_max = 1.0;
  double leg_size_min = 0.03;  // diameter or side of a leg
  double leg_size_max = 0.08;
  double chair_size_min = 0.4;
  double chair_size_max = 0.5;
  int chairs_max = 4;                // around a table
  double table_wall_gap_min = 0.05;  // a table against a wall: its legs to the wall
  double table_wall_gap_max = 0.3;
  double shelf_length_min = 0.6;
  double shelf_length_max = 2.0;
  double shelf_depth_min = 0.3;
  double shelf_depth_max = 0.6;
  double shelf_wall_gap_min = 0.05;  // the gap behind a shelf: its back never touches the wall
  double shelf_wall_gap_max = 0.5;
  double bed_length_min = 1.4;  // along the wall
  double bed_length_max = 2.2;
  double bed_depth_min = 0.8;
  double bed_depth_max = 2.1;
};

// Floor plans: a rectangular outline split into two to four rooms by thin partitions, each with
// one doorway.
struct FloorplanFamilyConfig
{
  double length_min = 8.0;
  double length_max = 12.0;
  double width_min = 6.5;
  double width_max = 9.0;
  double split_min = 0.35;  // where a partition stands, as a fraction of the side it splits
  double split_max = 0.65;
  double second_split_probability = 0.6;  // of each half being split again
  double partition_thickness = 0.1;
  double door_width_min = 0.8;
  double door_width_max = 1.0;
  double jamb_min = 0.6;  // a doorway to the end of its partition or to a junction
};

// A rectangular room (or a stadium: a round room with two straight sides) with curved walls:
// bays bulging out, bumps bulging in, rounded and chamfered (angled) corners, arcs as chains of
// short segments, and angled stubs.
struct CurvedFamilyConfig
{
  double room_length_min = 6.0;
  double room_length_max = 10.0;
  double room_width_min = 5.0;
  double room_width_max = 8.0;
  double stadium_probability = 0.25;
  double segment_length = 0.25;  // of the chains that draw an arc
  double bay_probability = 0.5;  // per side
  double bay_chord_min = 1.5;
  double bay_chord_max = 3.0;
  double bay_depth_min = 0.4;  // sagitta; a bay bulges out, a bump (half of them) in
  double bay_depth_max = 0.75;
  double corner_probability = 0.5;  // per corner: rounded or chamfered
  double corner_size_min = 1.0;
  double corner_size_max = 2.0;
  int angled_stubs_max = 2;
  double stub_length_min = 1.0;
  double stub_length_max = 2.0;
  double stub_angle_min = 45.0;  // between the stub and its wall
  double stub_angle_max = 135.0;
};

struct WorldFamiliesConfig
{
  FamilyRoomConfig room;
  PolygonFamilyConfig polygon;
  PillarsFamilyConfig pillars;
  ClutterFamilyConfig clutter;
  FurnitureFamilyConfig furniture;
  FloorplanFamilyConfig floorplan;
  CurvedFamilyConfig curved;
};

// Throws std::invalid_argument naming the first bad field (e.g. "WorldFamiliesConfig:
// pillars.size_min must be > 0 and <= pillars.size_max").
void validateWorldFamiliesConfig(const WorldFamiliesConfig& config);

// The world of `family` and `seed`, named "<family>_<seed>". Throws std::invalid_argument for a
// bad config and std::runtime_error when no world met the constraints in world_attempts draws.
World generateFamilyWorld(WorldFamily family, std::uint64_t seed,
                          const WorldFamiliesConfig& config = WorldFamiliesConfig());

// Length (m) of the beam from `origin` along `yaw` to the nearest wall or circle of `world`, exact;
// `max_range` when nothing is nearer: one ray, for placing shapes and starts (the generator's
// clearance check is footprintClearance, world_generator.hpp, which counts circles too).
double rayToShapes(const World& world, const Vec2& origin, double yaw, double max_range);

}  // namespace wallfollow_rl

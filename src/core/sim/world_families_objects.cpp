// The families that furnish a rectangular room: pillars, clutter and furniture. Each object is
// placed against one wall of the room (its host: a set gap, or touching it) or in the open, and
// keeps min_gap from every other object and every other wall (Builder::tryPlace). A follower may
// go round such an island for ever, so these worlds have no lap.
#include <cmath>
#include <string>
#include <vector>

#include "world_families_builder.hpp"

namespace wallfollow_rl
{
namespace families
{
namespace
{
// A frame on edge k of the room: u along the follower's way, n into the room, origin at the
// edge's start. at(t, v) is t along the wall and v from its face.
struct WallFrame
{
  Vec2 a, u, n;
  double length = 0.0;
  double yaw = 0.0;
  std::size_t wall = 0;
  Vec2 at(double t, double v) const
  {
    return add(add(a, u, t), n, v);
  }
};

WallFrame frameOf(const Builder& b, std::size_t k)
{
  const Edge& e = b.edges()[k];
  WallFrame f;
  f.a = e.a;
  f.u = unit(sub(e.b, e.a));
  f.n = leftOf(f.u);
  f.length = std::hypot(e.b.x - e.a.x, e.b.y - e.a.y);
  f.yaw = std::atan2(f.u.y, f.u.x);
  f.wall = e.wall;
  return f;
}

WallFrame anyWall(Builder& b)
{
  return frameOf(b, static_cast<std::size_t>(b.integer(0, static_cast<int>(b.edges().size()) - 1)));
}

// A pillar, an obstacle or a leg of `size` (diameter or side) at `centre`.
Shape post(const std::string& name, const Vec2& centre, double size, bool round, double yaw)
{
  return round ? disc(name, centre, 0.5 * size) : box(name, centre, { size, size }, yaw);
}

// Four legs at the corners of a length x width rectangle (inset so the legs are inside it).
void legs(std::vector<Shape>& out, const std::string& name, const Vec2& centre, double yaw, double length, double width,
          double leg, bool round)
{
  const Vec2 u = direction(yaw);
  const Vec2 n = leftOf(u);
  const double x = 0.5 * length - 0.5 * leg - 0.02;
  const double y = 0.5 * width - 0.5 * leg - 0.02;
  int k = 0;
  for (const double sx : { -1.0, 1.0 })
    for (const double sy : { -1.0, 1.0 })
      out.push_back(post(name + "_leg" + std::to_string(++k), add(add(centre, u, sx * x), n, sy * y), leg, round, yaw));
}
std::vector<Vec2> roomOf(Builder& b, double lmin, double lmax, double wmin, double wmax, std::string& headline)
{
  const double length = round2(b.uniform(lmin, lmax));
  const double width = round2(b.uniform(wmin, wmax));
  headline = "A " + fmt(length) + " x " + fmt(width) + " m room";
  return rectangle(length, width);
}
}  // namespace

bool buildPillars(Builder& b, const PillarsFamilyConfig& c)
{
  std::string head;
  b.setOutline(roomOf(b, c.room_length_min, c.room_length_max, c.room_width_min, c.room_width_max, head));
  const int groups = b.integer(c.groups_min, c.groups_max);
  int placed = 0, pillars = 0;
  for (int g = 0; g < groups; ++g)
  {
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const WallFrame f = anyWall(b);
      const double size = round2(b.uniform(c.size_min, c.size_max));
      const bool round = b.chance(c.round_probability);
      const bool near = b.chance(c.near_wall_probability);
      // The first group is a row; the others are rows or single pillars.
      const bool row = g == 0 || b.chance(c.row_probability);
      const int count = row ? b.integer(c.row_pillars_min, c.row_pillars_max) : 1;
      const double spacing = round2(b.uniform(c.row_spacing_min, c.row_spacing_max));
      const double gap = round2(near ? b.uniform(c.near_wall_gap_min, c.near_wall_gap_max)
                                     : b.uniform(b.room().min_gap, b.room().min_gap + 2.0));
      const double span = (count - 1) * spacing;
      // Clear of the walls at either end of this one.
      const double end = b.room().min_gap + 0.5 * size;
      if (span + 2.0 * end > f.length)
        continue;
      const double t0 = b.uniform(end, f.length - span - end);
      const double yaw = count == 1 && !near ? b.uniform(0.0, M_PI / 2) : f.yaw;
      std::vector<Shape> group;
      for (int i = 0; i < count; ++i)
        group.push_back(post("pillar" + std::to_string(pillars + i + 1), f.at(t0 + i * spacing, gap + 0.5 * size), size,
                             round, yaw));
      if (!b.tryPlace(group, near ? std::vector<std::size_t>{ f.wall } : std::vector<std::size_t>{}))
        continue;
      pillars += count;
      ++placed;
      b.describe(std::string(count > 1 ? "a row of " + std::to_string(count) + " " : "a ") +
                 (round ? "round" : "square") + (count > 1 ? " pillars " : " pillar ") + fmt(size) + " m" +
                 (count > 1 ? ", " + fmt(spacing) + " m apart," : "") +
                 (near ? " " + fmt(gap) + " m from a wall" : " in the open"));
      break;
    }
  }
  b.headline(head + " with " + std::to_string(pillars) + " pillars.");
  return placed >= c.groups_min;
}

bool buildClutter(Builder& b, const ClutterFamilyConfig& c)
{
  std::string head;
  b.setOutline(roomOf(b, c.room_length_min, c.room_length_max, c.room_width_min, c.room_width_max, head));
  int obstacles = 0;
  auto size = [&] { return round2(b.uniform(c.size_min, c.size_max)); };
  // Clusters first (every world needs its narrow gaps), then single obstacles, then walls.
  const int clusters = b.integer(c.clusters_min, c.clusters_max);
  int placed_clusters = 0;
  for (int k = 0; k < clusters; ++k)
  {
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const WallFrame f = anyWall(b);
      const int count = b.integer(2, 4);
      std::vector<Shape> group;
      double t = b.uniform(0.5, f.length - 2.0);
      double widest = 0.0;
      for (int i = 0; i < count; ++i)
      {
        const double s = size();
        const double gap = round2(b.uniform(c.narrow_gap_min, c.narrow_gap_max));
        group.push_back(post("obstacle" + std::to_string(obstacles + i + 1), f.at(t + 0.5 * s, gap + 0.5 * s), s,
                             b.chance(c.round_probability), f.yaw));
        t += s + round2(b.uniform(c.narrow_gap_min, c.narrow_gap_max));
        widest = std::max(widest, gap);
      }
      if (t > f.length - 0.5 || !b.tryPlace(group, { f.wall }))
        continue;
      obstacles += count;
      ++placed_clusters;
      b.describe("a cluster of " + std::to_string(count) + " obstacles along a wall, every gap under " +
                 fmt(c.narrow_gap_max) + " m");
      break;
    }
  }
  const int singles = b.integer(c.obstacles_min, c.obstacles_max);
  for (int k = 0; k < singles; ++k)
  {
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const WallFrame f = anyWall(b);
      const double s = size();
      const double gap = round2(b.uniform(c.wall_gap_min, c.wall_gap_max));
      const bool round = b.chance(c.round_probability);
      if (!b.tryPlace(
              { post("obstacle" + std::to_string(obstacles + 1), f.at(b.uniform(0.5, f.length - 0.5), gap + 0.5 * s), s,
                     round, f.yaw + b.uniform(0.0, M_PI / 2)) },
              { f.wall }))
        continue;
      ++obstacles;
      b.describe(std::string("a ") + (round ? "round" : "square") + " obstacle " + fmt(s) + " m, " + fmt(gap) +
                 " m from a wall");
      break;
    }
  }
  const int walls = b.integer(c.short_walls_min, c.short_walls_max);
  int placed_walls = 0;
  for (int k = 0; k < walls; ++k)
  {
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const WallFrame f = anyWall(b);
      const double l = round2(b.uniform(c.short_wall_length_min, c.short_wall_length_max));
      const bool near = b.chance(0.5);
      const double gap = round2(near ? b.uniform(c.wall_gap_min, c.wall_gap_max)
                                     : b.uniform(b.room().min_gap, b.room().min_gap + 1.5));
      const double yaw = near ? f.yaw : b.uniform(0.0, M_PI);
      const Shape w = box("short_wall" + std::to_string(placed_walls + 1),
                          f.at(b.uniform(0.5 * l, f.length - 0.5 * l), gap + 0.5 * c.short_wall_thickness),
                          { l, c.short_wall_thickness }, yaw);
      if (!b.tryPlace({ w }, near ? std::vector<std::size_t>{ f.wall } : std::vector<std::size_t>{}))
        continue;
      ++placed_walls;
      b.describe("a free-standing wall " + fmt(l) + " m long" +
                 (near ? ", " + fmt(gap) + " m from a wall" : " in the open"));
      break;
    }
  }
  b.headline(head + " with " + std::to_string(obstacles) + " small obstacles and " + std::to_string(placed_walls) +
             " short walls.");
  return placed_clusters >= c.clusters_min;
}

bool buildFurniture(Builder& b, const FurnitureFamilyConfig& c)
{
  std::string head;
  b.setOutline(roomOf(b, c.room_length_min, c.room_length_max, c.room_width_min, c.room_width_max, head));
  const int pieces = b.integer(c.pieces_min, c.pieces_max);
  int count[4] = { 0, 0, 0, 0 };  // shelves, tables, beds, chairs
  bool have_shelf = false, have_table = false;
  for (int p = 0; p < pieces; ++p)
  {
    // A shelf standing off a wall and a table in every room; then any piece.
    const int kind = p == 0 ? 0 : (p == 1 ? 1 : b.integer(0, 3));
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const WallFrame f = anyWall(b);
      std::vector<Shape> group;
      std::vector<std::size_t> hosts{ f.wall };
      bool touch = false;
      std::string text;
      const std::string name = std::string(kind == 0   ? "shelf"
                                           : kind == 1 ? "table"
                                           : kind == 2 ? "bed"
                                                       : "chair") +
                               std::to_string(count[kind] + 1);
      if (kind == 0)
      {
        const double l = round2(b.uniform(c.shelf_length_min, c.shelf_length_max));
        const double d = round2(b.uniform(c.shelf_depth_min, c.shelf_depth_max));
        const double gap = round2(b.uniform(c.shelf_wall_gap_min, c.shelf_wall_gap_max));
        if (l > f.length - 1.0)
          continue;
        group.push_back(box(name, f.at(b.uniform(0.5 * l, f.length - 0.5 * l), gap + 0.5 * d), { l, d }, f.yaw));
        text = "a shelf " + fmt(l) + " x " + fmt(d) + " m standing " + fmt(gap) + " m off a wall";
      }
      else if (kind == 2)
      {
        const double l = round2(b.uniform(c.bed_length_min, c.bed_length_max));
        const double d = round2(b.uniform(c.bed_depth_min, c.bed_depth_max));
        const double into = 0.5 * b.room().wall_thickness;
        if (l > f.length - 1.0)
          continue;
        group.push_back(
            box(name, f.at(b.uniform(0.5 * l, f.length - 0.5 * l), 0.5 * (d - into)), { l, d + into }, f.yaw));
        touch = true;
        text = std::string(d < 1.2 ? "a sofa " : "a bed ") + fmt(l) + " x " + fmt(d) + " m against a wall";
      }
      else
      {
        const bool table = kind == 1;
        const double l = table ? round2(b.uniform(c.table_length_min, c.table_length_max))
                               : round2(b.uniform(c.chair_size_min, c.chair_size_max));
        const double w = table ? round2(b.uniform(c.table_width_min, c.table_width_max)) : l;
        const double leg = table ? round2(b.uniform(c.leg_size_min, c.leg_size_max)) : round2(c.leg_size_min);
        const bool round = b.chance(0.5);
        const bool against = !table || b.chance(0.5);
        Vec2 centre;
        double yaw = f.yaw;
        if (against)
        {
          const double gap = round2(b.uniform(c.table_wall_gap_min, c.table_wall_gap_max));
          if (l > f.length - 1.0)
            continue;
          centre = f.at(b.uniform(0.5 * l, f.length - 0.5 * l), gap + 0.5 * w);
        }
        else
        {
          hosts.clear();
          yaw = b.uniform(0.0, M_PI);
          centre = f.at(b.uniform(0.5, f.length - 0.5), b.room().min_gap + 0.5 * l + b.uniform(0.0, 1.5));
        }
        legs(group, name, centre, yaw, l, w, leg, round);
        int chairs = 0;
        if (table)
        {
          // Chairs on the long sides away from the wall, their front legs under the table's edge.
          const Vec2 u = direction(yaw);
          const Vec2 n = leftOf(u);
          const int wanted = b.integer(0, c.chairs_max);
          const double cs = round2(b.uniform(c.chair_size_min, c.chair_size_max));
          for (int k = 0; k < wanted && l >= cs + 0.1; ++k)
          {
            const double side = against ? 1.0 : (k % 2 ? -1.0 : 1.0);
            const int on_side = against ? k : k / 2;
            if (on_side >= (l >= 2.0 * cs + 0.2 ? 2 : 1))
              break;
            const double x = (l >= 2.0 * cs + 0.2) ? (on_side ? 1.0 : -1.0) * 0.25 * l : 0.0;
            const Vec2 cc = add(add(centre, u, x), n, side * (0.5 * w + 0.5 * cs + b.uniform(0.0, 0.25)));
            legs(group, name + "_chair" + std::to_string(k + 1), cc, yaw, cs, cs, round2(c.leg_size_min), round);
            ++chairs;
          }
        }
        text = table ? "a table " + fmt(l) + " x " + fmt(w) + " m (" + (round ? "round" : "square") + " legs " +
                           fmt(leg) + " m) " + (against ? "against a wall" : "in the open") +
                           (chairs ? " with " + std::to_string(chairs) + " chairs" : "")
                     : "a chair " + fmt(l) + " m against a wall";
      }
      if (!b.tryPlace(group, hosts, touch))
        continue;
      ++count[kind];
      have_shelf = have_shelf || kind == 0;
      have_table = have_table || kind == 1;
      b.describe(text);
      break;
    }
  }
  b.headline(head + " with furniture as a scanner 0.13 m above the floor sees it.");
  return have_shelf && have_table;
}

}  // namespace families
}  // namespace wallfollow_rl

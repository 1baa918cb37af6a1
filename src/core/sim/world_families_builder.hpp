// Internal to world_families*.cpp: the pieces every family builds its world from. A family lays
// out its room in a local frame centred near the origin: an outline (a simple polygon, CCW, so a
// follower going round it has the wall on its right) whose edges become wall boxes outside it,
// structural walls (partitions, stubs), and groups of obstacles placed only where they keep
// min_gap from everything else. finish() rotates and shifts the lot and draws the starts.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/world_families.hpp"

namespace wallfollow_rl
{
namespace families
{
// A box (an oriented rectangle, a Wall) or a disc (a Circle).
struct Shape
{
  bool round = false;
  std::string name;
  Vec2 center;
  Vec2 size;  // box: full extents along its own axes
  double yaw = 0.0;
  double radius = 0.0;  // disc

  Wall wall() const;
  Circle circle() const;
};

Shape box(const std::string& name, const Vec2& center, const Vec2& size, double yaw);
Shape disc(const std::string& name, const Vec2& center, double radius);
// A box whose one face runs along the segment a -> b with the box on the segment's right.
Shape boxRightOf(const std::string& name, const Vec2& a, const Vec2& b, double thickness, double extend_a,
                 double extend_b);

// Shortest distance between two shapes; 0 when they overlap.
double distance(const Shape& a, const Shape& b);
bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p);

inline Vec2 add(const Vec2& a, const Vec2& b, double k = 1.0)
{
  return { a.x + k * b.x, a.y + k * b.y };
}
inline Vec2 sub(const Vec2& a, const Vec2& b)
{
  return { a.x - b.x, a.y - b.y };
}
inline Vec2 leftOf(const Vec2& d)
{
  return { -d.y, d.x };
}
inline Vec2 unit(const Vec2& d)
{
  const double n = std::hypot(d.x, d.y);
  return { d.x / n, d.y / n };
}
inline Vec2 direction(double yaw)
{
  return { std::cos(yaw), std::sin(yaw) };
}
inline double round2(double x)
{
  return std::round(x * 100.0) / 100.0;
}
std::string fmt(double x);

// Interior angle (degrees, in (0, 360)) at vertex i of a CCW polygon.
double interiorAngle(const std::vector<Vec2>& polygon, std::size_t i);

// A wall of the outline as a follower sees it: the edge a -> b, interior on its left.
struct Edge
{
  Vec2 a, b;
  std::size_t wall;  // index in walls()
};

class Builder
{
public:
  Builder(const FamilyRoomConfig& config, Rng& rng) : c_(config), rng_(rng) {}

  double uniform(double lo, double hi);
  int integer(int lo, int hi);
  bool chance(double p)
  {
    return uniform(0.0, 1.0) < p;
  }
  const FamilyRoomConfig& room() const
  {
    return c_;
  }

  // The room's outline, CCW; every edge becomes a wall `<prefix><k>` outside it, lengthened at
  // convex corners so the boxes close the corner.
  void setOutline(const std::vector<Vec2>& ccw, const std::string& prefix = "wall");
  const std::vector<Vec2>& outline() const
  {
    return outline_;
  }
  const std::vector<Edge>& edges() const
  {
    return edges_;
  }
  // A structural wall placed as given (partitions, stubs): no gap checks.
  std::size_t addWall(const Shape& s);

  // Places a group of obstacles when every shape lies inside the outline, keeps min_gap from the
  // shapes of every other group and from every wall not in `hosts`, and overlaps none of `hosts`
  // unless `may_touch_hosts`. Returns false (and places nothing) otherwise.
  bool tryPlace(const std::vector<Shape>& group, const std::vector<std::size_t>& hosts, bool may_touch_hosts = false);

  // The first sentence of the description, and the features after it.
  void headline(const std::string& text)
  {
    headline_ = text;
  }
  void describe(const std::string& what)
  {
    described_.push_back(what);
  }
  // A lap checkpoint (local frame), in the order a right-wall follower meets them.
  void addCheckpoint(const std::string& name, const std::vector<Vec2>& polygon);
  // A checkpoint on edge k: 1 m along its middle, 1 m into the room.
  void addEdgeCheckpoint(std::size_t k);

  // Rotates and shifts everything, draws the starts; false when fewer than starts_min fit.
  bool finish(const std::string& name, World& out);

private:
  bool startIsGood(const World& w, const std::vector<Vec2>& outline, const Pose2D& p) const;

  const FamilyRoomConfig& c_;
  Rng& rng_;
  std::vector<Vec2> outline_;
  std::vector<Edge> edges_;
  std::vector<Shape> walls_;
  std::vector<std::vector<Shape>> groups_;
  std::vector<std::pair<std::string, std::vector<Vec2>>> checkpoints_;
  std::string headline_;
  std::vector<std::string> described_;
};

// The family generators (world_families_rooms.cpp, world_families_objects.cpp): each lays out one
// world with `b` and returns false when this draw does not work out.
bool buildPolygon(Builder& b, const PolygonFamilyConfig& c);
bool buildPillars(Builder& b, const PillarsFamilyConfig& c);
bool buildClutter(Builder& b, const ClutterFamilyConfig& c);
bool buildFurniture(Builder& b, const FurnitureFamilyConfig& c);
bool buildFloorplan(Builder& b, const FloorplanFamilyConfig& c);
bool buildCurved(Builder& b, const CurvedFamilyConfig& c);

// A rectangular outline [-L/2, L/2] x [-W/2, W/2], CCW from the south-west corner.
std::vector<Vec2> rectangle(double length, double width);

}  // namespace families
}  // namespace wallfollow_rl

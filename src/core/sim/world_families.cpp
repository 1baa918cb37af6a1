// The family registry, the shared geometry (exact distances and rays between boxes and discs, so
// the checks do not depend on what the ray caster or the simulator know about circles) and the
// Builder every family lays its world out with (world_families_builder.hpp).
#include "wallfollow_rl/world_families.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/world_generator.hpp"
#include "world_families_builder.hpp"

namespace wallfollow_rl
{
namespace families
{
namespace
{
double pointSegment(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

double pointBox(const Vec2& p, const Wall& w)
{
  if (w.contains(p.x, p.y))
    return 0.0;
  const std::array<Vec2, 4> c = w.corners();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i)
    d = std::min(d, pointSegment(p, c[i], c[(i + 1) % 4]));
  return d;
}

// Beam from `o` along unit `d` to the box `w`: the entry distance, or +inf.
double rayBox(const Vec2& o, const Vec2& d, const Wall& w)
{
  const double c = std::cos(w.yaw);
  const double s = std::sin(w.yaw);
  const Vec2 rel = sub(o, w.center);
  const double ox = c * rel.x + s * rel.y;
  const double oy = -s * rel.x + c * rel.y;
  const double dx = c * d.x + s * d.y;
  const double dy = -s * d.x + c * d.y;
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  const double o3[2] = { ox, oy };
  const double d3[2] = { dx, dy };
  const double h[2] = { 0.5 * w.size.x, 0.5 * w.size.y };
  for (int k = 0; k < 2; ++k)
  {
    if (std::abs(d3[k]) < 1e-15)
    {
      if (std::abs(o3[k]) > h[k])
        return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (-h[k] - o3[k]) / d3[k];
    double b = (h[k] - o3[k]) / d3[k];
    if (a > b)
      std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

double rayDisc(const Vec2& o, const Vec2& d, const Circle& c)
{
  const Vec2 rel = sub(o, c.center);
  const double b = rel.x * d.x + rel.y * d.y;
  const double q = rel.x * rel.x + rel.y * rel.y - c.radius * c.radius;
  if (q <= 0.0)
    return 0.0;
  const double disc = b * b - q;
  if (disc < 0.0 || b > 0.0)
    return std::numeric_limits<double>::infinity();
  return -b - std::sqrt(disc);
}
}  // namespace

Wall Shape::wall() const
{
  Wall w;
  w.name = name;
  w.center = center;
  w.size = size;
  w.yaw = yaw;
  return w;
}

Circle Shape::circle() const
{
  Circle c;
  c.name = name;
  c.center = center;
  c.radius = radius;
  return c;
}

Shape box(const std::string& name, const Vec2& center, const Vec2& size, double yaw)
{
  Shape s;
  s.name = name;
  s.center = center;
  s.size = size;
  s.yaw = yaw;
  return s;
}

Shape disc(const std::string& name, const Vec2& center, double radius)
{
  Shape s;
  s.round = true;
  s.name = name;
  s.center = center;
  s.radius = radius;
  return s;
}

Shape boxRightOf(const std::string& name, const Vec2& a, const Vec2& b, double thickness, double extend_a,
                 double extend_b)
{
  const Vec2 u = unit(sub(b, a));
  const Vec2 right{ u.y, -u.x };
  const double length = std::hypot(b.x - a.x, b.y - a.y) + extend_a + extend_b;
  const Vec2 mid = add(add(a, u, 0.5 * (length)-extend_a), right, 0.5 * thickness);
  return box(name, mid, { length, thickness }, std::atan2(u.y, u.x));
}

double distance(const Shape& a, const Shape& b)
{
  if (a.round && b.round)
    return std::max(0.0, std::hypot(a.center.x - b.center.x, a.center.y - b.center.y) - a.radius - b.radius);
  if (a.round || b.round)
  {
    const Shape& d = a.round ? a : b;
    const Shape& r = a.round ? b : a;
    return std::max(0.0, pointBox(d.center, r.wall()) - d.radius);
  }
  const Wall wa = a.wall();
  const Wall wb = b.wall();
  if (wa.overlaps(wb))
    return 0.0;
  const std::array<Vec2, 4> ca = wa.corners();
  const std::array<Vec2, 4> cb = wb.corners();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i)
  {
    for (std::size_t j = 0; j < 4; ++j)
      d = std::min({ d, pointSegment(ca[i], cb[j], cb[(j + 1) % 4]), pointSegment(cb[j], ca[i], ca[(i + 1) % 4]) });
  }
  return d;
}

bool insidePolygon(const std::vector<Vec2>& polygon, const Vec2& p)
{
  Region r;
  r.polygon = polygon;
  return r.contains(p.x, p.y);
}

std::string fmt(double x)
{
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", x);
  return b;
}

double interiorAngle(const std::vector<Vec2>& p, std::size_t i)
{
  const std::size_t n = p.size();
  const Vec2 in = sub(p[i], p[(i + n - 1) % n]);
  const Vec2 out = sub(p[(i + 1) % n], p[i]);
  // Turning left (CCW) by `turn` leaves an interior angle of 180 - turn.
  const double turn = std::atan2(in.x * out.y - in.y * out.x, in.x * out.x + in.y * out.y);
  return 180.0 - turn * 180.0 / M_PI;
}

std::vector<Vec2> rectangle(double length, double width)
{
  const double x = 0.5 * length;
  const double y = 0.5 * width;
  return { { -x, -y }, { x, -y }, { x, y }, { -x, y } };
}

double Builder::uniform(double lo, double hi)
{
  return lo + (hi - lo) * uniform01(rng_);
}

int Builder::integer(int lo, int hi)
{
  return std::min(hi, lo + static_cast<int>(std::floor(uniform01(rng_) * (hi - lo + 1))));
}

void Builder::setOutline(const std::vector<Vec2>& ccw, const std::string& prefix)
{
  outline_ = ccw;
  const std::size_t n = ccw.size();
  const double t = c_.wall_thickness;
  for (std::size_t i = 0; i < n; ++i)
  {
    // Outside a convex corner the two boxes leave a wedge; each is lengthened by t tan(turn / 2)
    // so their outer corners meet. At a reflex corner they overlap outside the room already.
    auto extension = [&](std::size_t v) {
      const double angle = interiorAngle(ccw, v);
      return angle < 180.0 ? t * std::tan(0.5 * (180.0 - angle) * M_PI / 180.0) : 0.0;
    };
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % n];
    const std::size_t index =
        addWall(boxRightOf(prefix + std::to_string(i + 1), a, b, t, extension(i), extension((i + 1) % n)));
    edges_.push_back({ a, b, index });
  }
}

std::size_t Builder::addWall(const Shape& s)
{
  walls_.push_back(s);
  return walls_.size() - 1;
}

bool Builder::tryPlace(const std::vector<Shape>& group, const std::vector<std::size_t>& hosts, bool may_touch_hosts)
{
  for (const Shape& s : group)
  {
    if (!insidePolygon(outline_, s.center))
      return false;
    for (std::size_t i = 0; i < walls_.size(); ++i)
    {
      const bool host = std::find(hosts.begin(), hosts.end(), i) != hosts.end();
      const double d = distance(s, walls_[i]);
      if (host ? (!may_touch_hosts && d <= 0.0) : d < c_.min_gap)
        return false;
    }
    for (const std::vector<Shape>& g : groups_)
    {
      for (const Shape& o : g)
      {
        if (distance(s, o) < c_.min_gap)
          return false;
      }
    }
  }
  groups_.push_back(group);
  return true;
}

void Builder::addCheckpoint(const std::string& name, const std::vector<Vec2>& polygon)
{
  checkpoints_.emplace_back(name, polygon);
}

void Builder::addEdgeCheckpoint(std::size_t k)
{
  const Edge& e = edges_[k];
  const Vec2 u = unit(sub(e.b, e.a));
  const Vec2 in = leftOf(u);
  const Vec2 mid = add(e.a, sub(e.b, e.a), 0.5);
  const Vec2 p0 = add(mid, u, -0.5);
  const Vec2 p1 = add(mid, u, 0.5);
  addCheckpoint("cp_" + walls_[e.wall].name, { p0, p1, add(p1, in, 1.0), add(p0, in, 1.0) });
}

bool Builder::startIsGood(const World& w, const std::vector<Vec2>& outline, const Pose2D& p) const
{
  if (!insidePolygon(outline, { p.x, p.y }) || footprintClearance(w, p) < c_.start_clearance)
    return false;
  const Vec2 ahead = direction(p.yaw);
  if (rayToShapes(w, { p.x, p.y }, p.yaw, 100.0) < c_.start_end_margin)
    return false;
  for (const double d : { -0.3, -0.1, 0.0, 0.1, 0.3 })
  {
    const double r = rayToShapes(w, add({ p.x, p.y }, ahead, d), p.yaw - M_PI / 2, 100.0);
    if (std::abs(r - c_.wall_distance) > 1e-9)
      return false;
  }
  for (const Start& s : w.starts)
  {
    if (std::hypot(s.pose.x - p.x, s.pose.y - p.y) < 1.0)
      return false;
  }
  return true;
}

bool Builder::finish(const std::string& name, World& out)
{
  const double yaw = c_.rotate ? uniform(-M_PI, M_PI) : 0.0;
  const double cy = std::cos(yaw);
  const double sy = std::sin(yaw);
  const Vec2 shift{ round2(uniform(-c_.max_translation, c_.max_translation)),
                    round2(uniform(-c_.max_translation, c_.max_translation)) };
  auto place = [&](const Vec2& p) { return Vec2{ shift.x + cy * p.x - sy * p.y, shift.y + sy * p.x + cy * p.y }; };
  World w;
  w.name = name;
  auto emit = [&](const Shape& s) {
    Shape t = s;
    t.center = place(s.center);
    t.yaw = s.yaw + yaw;
    if (s.round)
      w.circles.push_back(t.circle());
    else
      w.walls.push_back(t.wall());
  };
  for (const Shape& s : walls_)
    emit(s);
  for (const std::vector<Shape>& g : groups_)
    for (const Shape& s : g)
      emit(s);
  for (const auto& [cp, polygon] : checkpoints_)
  {
    Region r;
    r.name = cp;
    for (const Vec2& p : polygon)
      r.polygon.push_back(place(p));
    w.regions.push_back(r);
  }
  if (checkpoints_.size() >= 2)
    for (const auto& cp : checkpoints_)
      w.lap.push_back(cp.first);
  std::vector<Vec2> outline;
  for (const Vec2& p : outline_)
    outline.push_back(place(p));

  // Faces long enough for a start, in random order; each wall face is used once per round so the
  // starts spread over the world.
  struct Face
  {
    Vec2 from, to;  // the follower's direction along it, the wall on its right
    std::string wall;
  };
  std::vector<Face> faces;
  for (const Wall& wall : w.walls)
  {
    const std::array<Vec2, 4> c = wall.corners();
    for (std::size_t i = 0; i < 4; ++i)
    {
      const Vec2& a = c[i];
      const Vec2& b = c[(i + 1) % 4];
      if (std::hypot(b.x - a.x, b.y - a.y) >= 2.0 * c_.start_end_margin + 0.1)
        faces.push_back({ b, a, wall.name });
    }
  }
  for (std::size_t i = faces.size(); i > 1; --i)
    std::swap(faces[i - 1], faces[static_cast<std::size_t>(integer(0, static_cast<int>(i) - 1))]);
  const int wanted = integer(c_.starts_min, c_.starts_max);
  for (int round = 0; round < 4 && static_cast<int>(w.starts.size()) < wanted; ++round)
  {
    for (const Face& f : faces)
    {
      if (static_cast<int>(w.starts.size()) >= wanted)
        break;
      const double length = std::hypot(f.to.x - f.from.x, f.to.y - f.from.y);
      const Vec2 u = unit(sub(f.to, f.from));
      for (int k = 0; k < 5; ++k)
      {
        const double s = uniform(c_.start_end_margin, length - c_.start_end_margin);
        // The wall is on the right of the direction `u`: the start stands on its left.
        const Vec2 pos = add(add(f.from, u, s), leftOf(u), c_.wall_distance);
        const Pose2D pose{ pos.x, pos.y, std::atan2(u.y, u.x) };
        if (!startIsGood(w, outline, pose))
          continue;
        std::string start = f.wall;
        for (int n = 2; w.findStart(start); ++n)
          start = f.wall + "_" + std::to_string(n);
        w.starts.push_back({ start, pose });
        break;
      }
    }
  }
  if (static_cast<int>(w.starts.size()) < c_.starts_min)
    return false;
  char head[160];
  std::snprintf(head, sizeof(head),
                " Rotated by %.1f deg about the room's centre, centred at (%.2f, %.2f); %zu starts%s.",
                yaw * 180.0 / M_PI, shift.x, shift.y, w.starts.size(),
                w.lap.empty() ? ", no lap" : (", a " + std::to_string(w.lap.size()) + "-checkpoint lap").c_str());
  w.description = headline_ + head;
  if (!described_.empty())
  {
    w.description += " Features: ";
    for (std::size_t i = 0; i < described_.size(); ++i)
      w.description += (i ? "; " : "") + described_[i];
    w.description += ".";
  }
  w.source = w.name;
  out = w;
  return true;
}

}  // namespace families

namespace
{
void check(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument("WorldFamiliesConfig: " + what);
}

void range(double lo, double hi, const std::string& name)
{
  check(lo > 0.0 && lo <= hi, name + "_min must be > 0 and <= " + name + "_max");
}

void counts(int lo, int hi, int least, const std::string& name)
{
  check(lo >= least && lo <= hi, "need " + std::to_string(least) + " <= " + name + "_min <= " + name + "_max");
}

void probability(double p, const std::string& name)
{
  check(p >= 0.0 && p <= 1.0, name + " must be in [0, 1]");
}

constexpr std::uint64_t kFamilySalt = 0x9E3779B97F4A7C15ULL;
}  // namespace

const std::vector<std::string>& worldFamilyNames()
{
  static const std::vector<std::string> names = { "polygon", "pillars", "clutter", "furniture", "floorplan", "curved" };
  return names;
}

std::string worldFamilyName(WorldFamily family)
{
  return worldFamilyNames()[static_cast<std::size_t>(family)];
}

WorldFamily worldFamilyFromName(const std::string& name)
{
  const std::vector<std::string>& names = worldFamilyNames();
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    if (names[i] == name)
      return static_cast<WorldFamily>(i);
  }
  std::string known;
  for (const std::string& n : names)
    known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown world family '" + name + "' (known: " + known + ")");
}

void validateWorldFamiliesConfig(const WorldFamiliesConfig& c)
{
  const FamilyRoomConfig& r = c.room;
  check(r.wall_thickness > 0.0, "room.wall_thickness must be > 0");
  check(r.wall_distance > 0.0, "room.wall_distance must be > 0");
  check(r.start_clearance >= 0.0, "room.start_clearance must be >= 0");
  check(r.start_end_margin >= 0.0, "room.start_end_margin must be >= 0");
  counts(r.starts_min, r.starts_max, 1, "room.starts");
  check(r.min_gap > 0.0, "room.min_gap must be > 0");
  check(r.max_translation >= 0.0, "room.max_translation must be >= 0");
  check(r.world_attempts >= 1, "room.world_attempts must be >= 1");
  check(r.placement_attempts >= 1, "room.placement_attempts must be >= 1");

  const PolygonFamilyConfig& p = c.polygon;
  counts(p.vertices_min, p.vertices_max, 3, "polygon.vertices");
  range(p.radius_min, p.radius_max, "polygon.radius");
  probability(p.regular_probability, "polygon.regular_probability");
  check(p.angle_jitter >= 0.0 && p.angle_jitter < 0.5, "polygon.angle_jitter must be in [0, 0.5)");
  probability(p.reflex_probability, "polygon.reflex_probability");
  range(p.reflex_radius_min, p.reflex_radius_max, "polygon.reflex_radius");
  check(p.reflex_radius_max < 1.0, "polygon.reflex_radius_max must be < 1");
  range(p.convex_angle_min, p.convex_angle_max, "polygon.convex_angle");
  check(p.convex_angle_max < 180.0, "polygon.convex_angle_max must be < 180");
  range(p.reflex_angle_min, p.reflex_angle_max, "polygon.reflex_angle");
  check(p.reflex_angle_min > 180.0 && p.reflex_angle_max <= 270.0,
        "polygon.reflex_angle_min must be > 180 and polygon.reflex_angle_max <= 270");
  check(p.edge_length_min > 0.0, "polygon.edge_length_min must be > 0");

  const PillarsFamilyConfig& q = c.pillars;
  range(q.room_length_min, q.room_length_max, "pillars.room_length");
  range(q.room_width_min, q.room_width_max, "pillars.room_width");
  counts(q.groups_min, q.groups_max, 1, "pillars.groups");
  range(q.size_min, q.size_max, "pillars.size");
  probability(q.round_probability, "pillars.round_probability");
  probability(q.row_probability, "pillars.row_probability");
  probability(q.near_wall_probability, "pillars.near_wall_probability");
  counts(q.row_pillars_min, q.row_pillars_max, 2, "pillars.row_pillars");
  range(q.row_spacing_min, q.row_spacing_max, "pillars.row_spacing");
  check(q.row_spacing_min > q.size_max, "pillars.row_spacing_min must be > pillars.size_max");
  range(q.near_wall_gap_min, q.near_wall_gap_max, "pillars.near_wall_gap");

  const ClutterFamilyConfig& k = c.clutter;
  range(k.room_length_min, k.room_length_max, "clutter.room_length");
  range(k.room_width_min, k.room_width_max, "clutter.room_width");
  range(k.size_min, k.size_max, "clutter.size");
  probability(k.round_probability, "clutter.round_probability");
  counts(k.obstacles_min, k.obstacles_max, 0, "clutter.obstacles");
  range(k.wall_gap_min, k.wall_gap_max, "clutter.wall_gap");
  counts(k.clusters_min, k.clusters_max, 0, "clutter.clusters");
  range(k.narrow_gap_min, k.narrow_gap_max, "clutter.narrow_gap");
  check(k.narrow_gap_max < 0.31, "clutter.narrow_gap_max must be < 0.31 (the robot's width)");
  counts(k.short_walls_min, k.short_walls_max, 0, "clutter.short_walls");
  range(k.short_wall_length_min, k.short_wall_length_max, "clutter.short_wall_length");
  check(k.short_wall_thickness > 0.0, "clutter.short_wall_thickness must be > 0");

  const FurnitureFamilyConfig& f = c.furniture;
  range(f.room_length_min, f.room_length_max, "furniture.room_length");
  range(f.room_width_min, f.room_width_max, "furniture.room_width");
  counts(f.pieces_min, f.pieces_max, 2, "furniture.pieces");
  range(f.table_length_min, f.table_length_max, "furniture.table_length");
  range(f.table_width_min, f.table_width_max, "furniture.table_width");
  range(f.leg_size_min, f.leg_size_max, "furniture.leg_size");
  check(2.0 * f.leg_size_max < f.table_width_min && 2.0 * f.leg_size_max < f.chair_size_min,
        "furniture.leg_size_max must be < half of furniture.table_width_min and furniture.chair_size_min");
  range(f.chair_size_min, f.chair_size_max, "furniture.chair_size");
  check(f.chairs_max >= 0 && f.chairs_max <= 4, "furniture.chairs_max must be in [0, 4]");
  range(f.table_wall_gap_min, f.table_wall_gap_max, "furniture.table_wall_gap");
  range(f.shelf_length_min, f.shelf_length_max, "furniture.shelf_length");
  range(f.shelf_depth_min, f.shelf_depth_max, "furniture.shelf_depth");
  range(f.shelf_wall_gap_min, f.shelf_wall_gap_max, "furniture.shelf_wall_gap");
  range(f.bed_length_min, f.bed_length_max, "furniture.bed_length");
  range(f.bed_depth_min, f.bed_depth_max, "furniture.bed_depth");

  const FloorplanFamilyConfig& g = c.floorplan;
  range(g.length_min, g.length_max, "floorplan.length");
  range(g.width_min, g.width_max, "floorplan.width");
  range(g.split_min, g.split_max, "floorplan.split");
  check(g.split_max < 1.0, "floorplan.split_max must be < 1");
  probability(g.second_split_probability, "floorplan.second_split_probability");
  check(g.partition_thickness > 0.0, "floorplan.partition_thickness must be > 0");
  range(g.door_width_min, g.door_width_max, "floorplan.door_width");
  check(g.jamb_min > 0.0, "floorplan.jamb_min must be > 0");

  const CurvedFamilyConfig& v = c.curved;
  range(v.room_length_min, v.room_length_max, "curved.room_length");
  range(v.room_width_min, v.room_width_max, "curved.room_width");
  probability(v.stadium_probability, "curved.stadium_probability");
  check(v.segment_length > 0.0, "curved.segment_length must be > 0");
  probability(v.bay_probability, "curved.bay_probability");
  range(v.bay_chord_min, v.bay_chord_max, "curved.bay_chord");
  range(v.bay_depth_min, v.bay_depth_max, "curved.bay_depth");
  check(2.0 * v.bay_depth_max <= v.bay_chord_min, "curved.bay_depth_max must be <= half of curved.bay_chord_min");
  probability(v.corner_probability, "curved.corner_probability");
  range(v.corner_size_min, v.corner_size_max, "curved.corner_size");
  check(v.angled_stubs_max >= 0, "curved.angled_stubs_max must be >= 0");
  range(v.stub_length_min, v.stub_length_max, "curved.stub_length");
  range(v.stub_angle_min, v.stub_angle_max, "curved.stub_angle");
  check(v.stub_angle_max < 180.0, "curved.stub_angle_max must be < 180");
}

World generateFamilyWorld(WorldFamily family, std::uint64_t seed, const WorldFamiliesConfig& c)
{
  validateWorldFamiliesConfig(c);
  const std::string name = worldFamilyName(family);
  // Each family draws from its own stream, so polygon_7 and pillars_7 share nothing.
  Rng rng(seed ^ (kFamilySalt * (static_cast<std::uint64_t>(family) + 1)));
  for (int a = 0; a < c.room.world_attempts; ++a)
  {
    families::Builder b(c.room, rng);
    bool ok = false;
    switch (family)
    {
      case WorldFamily::polygon:
        ok = families::buildPolygon(b, c.polygon);
        break;
      case WorldFamily::pillars:
        ok = families::buildPillars(b, c.pillars);
        break;
      case WorldFamily::clutter:
        ok = families::buildClutter(b, c.clutter);
        break;
      case WorldFamily::furniture:
        ok = families::buildFurniture(b, c.furniture);
        break;
      case WorldFamily::floorplan:
        ok = families::buildFloorplan(b, c.floorplan);
        break;
      case WorldFamily::curved:
        ok = families::buildCurved(b, c.curved);
        break;
    }
    World w;
    if (ok && b.finish(name + "_" + std::to_string(seed), w))
      return w;
  }
  throw std::runtime_error("generateFamilyWorld(" + name + ", seed " + std::to_string(seed) +
                           "): no world met the constraints in " + std::to_string(c.room.world_attempts) +
                           " attempts; loosen the config");
}

double rayToShapes(const World& world, const Vec2& origin, double yaw, double max_range)
{
  const Vec2 d = families::direction(yaw);
  double r = max_range;
  for (const Wall& w : world.walls)
    r = std::min(r, families::rayBox(origin, d, w));
  for (const Circle& c : world.circles)
    r = std::min(r, families::rayDisc(origin, d, c));
  return r;
}

}  // namespace wallfollow_rl

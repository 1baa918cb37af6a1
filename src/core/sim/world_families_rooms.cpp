// The families whose walls are the room itself: polygonal rooms, floor plans and curved rooms.
#include <algorithm>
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
double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  auto ps = [](const Vec2& p, const Vec2& s0, const Vec2& s1) {
    const Vec2 v = sub(s1, s0);
    const double t = std::clamp(((p.x - s0.x) * v.x + (p.y - s0.y) * v.y) / (v.x * v.x + v.y * v.y), 0.0, 1.0);
    return std::hypot(s0.x + t * v.x - p.x, s0.y + t * v.y - p.y);
  };
  return std::min({ ps(a, c, d), ps(b, c, d), ps(c, a, b), ps(d, a, b) });
}

double length(const Vec2& a, const Vec2& b)
{
  return std::hypot(b.x - a.x, b.y - a.y);
}

// Every pair of edges at least `gap` apart, but for neighbours: edges that share a vertex, or
// that are less than `along` apart round the outline (the segments of one arc). The room is
// nowhere narrower than a follower at 0.5 m from both sides needs.
bool wideEverywhere(const std::vector<Vec2>& p, double gap, double along = 0.0)
{
  const std::size_t n = p.size();
  std::vector<double> at(n + 1, 0.0);  // outline length to vertex i
  for (std::size_t i = 0; i < n; ++i)
    at[i + 1] = at[i] + std::hypot(p[(i + 1) % n].x - p[i].x, p[(i + 1) % n].y - p[i].y);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
        continue;
      const double between = at[j] - at[i + 1];  // from the end of edge i to the start of edge j
      if (std::min(between, at[n] - (at[j + 1] - at[i])) < along)
        continue;
      if (segmentDistance(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]) < gap)
        return false;
    }
  }
  return true;
}

// Points of an arc from `from` (excluded) to `to` (included) about `centre`, turning `sweep` rad
// (positive CCW), with segments of at most `segment` m.
void appendArc(std::vector<Vec2>& out, const Vec2& centre, const Vec2& from, double sweep, double segment)
{
  const double radius = length(centre, from);
  const double start = std::atan2(from.y - centre.y, from.x - centre.x);
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * radius / segment)));
  for (int i = 1; i <= n; ++i)
  {
    const double a = start + sweep * i / n;
    out.push_back({ centre.x + radius * std::cos(a), centre.y + radius * std::sin(a) });
  }
}
}  // namespace

bool buildPolygon(Builder& b, const PolygonFamilyConfig& c)
{
  for (int attempt = 0; attempt < 500; ++attempt)
  {
    const double radius = b.uniform(c.radius_min, c.radius_max);
    std::vector<Vec2> v;
    const bool regular = b.chance(c.regular_probability);
    const int n = regular ? (b.chance(0.5) ? 6 : 8) : b.integer(c.vertices_min, c.vertices_max);
    const double step = 2.0 * M_PI / n;
    const double phase = b.uniform(0.0, step);
    int reflex = 0;
    for (int i = 0; i < n; ++i)
    {
      const double a = phase + i * step + (regular ? 0.0 : b.uniform(-c.angle_jitter, c.angle_jitter) * step);
      double r = regular ? radius : radius * b.uniform(0.8, 1.0);
      if (!regular && b.chance(c.reflex_probability))
        r = radius * b.uniform(c.reflex_radius_min, c.reflex_radius_max);
      v.push_back({ r * std::cos(a), r * std::sin(a) });
    }
    bool ok = true;
    double lo = 360.0, hi = 0.0;
    for (std::size_t i = 0; i < v.size() && ok; ++i)
    {
      const double angle = interiorAngle(v, i);
      if (angle < 180.0)
      {
        ok = angle >= c.convex_angle_min && angle <= c.convex_angle_max;
        lo = std::min(lo, angle);
        hi = std::max(hi, angle);
      }
      else
      {
        ok = angle >= c.reflex_angle_min && angle <= c.reflex_angle_max;
        ++reflex;
      }
      ok = ok && length(v[i], v[(i + 1) % v.size()]) >= c.edge_length_min;
    }
    if (!ok || !wideEverywhere(v, b.room().min_gap))
      continue;
    b.setOutline(v);
    for (std::size_t k = 0; k < b.edges().size(); ++k)
      b.addEdgeCheckpoint(k);
    b.headline(std::string(regular ? "A regular " : "An irregular ") + std::to_string(n) + "-sided polygonal room (" +
               fmt(radius) + " m to its corners), convex corners of " + fmt(lo) + "-" + fmt(hi) + " deg, " +
               std::to_string(reflex) + " reflex.");
    return true;
  }
  return false;
}

bool buildFloorplan(Builder& b, const FloorplanFamilyConfig& c)
{
  const double length_ = round2(b.uniform(c.length_min, c.length_max));
  const double width = round2(b.uniform(c.width_min, c.width_max));
  b.setOutline(rectangle(length_, width));
  const double x0 = -0.5 * length_, x1 = 0.5 * length_, y0 = -0.5 * width, y1 = 0.5 * width;
  const double t = c.partition_thickness;
  const double into = 0.5 * b.room().wall_thickness;  // partitions reach into the walls they meet
  const double xv = round2(x0 + b.uniform(c.split_min, c.split_max) * length_);
  double ys[2] = { NAN, NAN };  // the left and right halves' partitions, if any
  for (double& y : ys)
  {
    if (b.chance(c.second_split_probability))
      y = round2(y0 + b.uniform(c.split_min, c.split_max) * width);
  }
  std::vector<std::string> doors;
  int pieces = 0;
  // A partition from `from` to `to` along axis `along_x`, with a doorway at least jamb_min from
  // its ends and from every junction in `junctions`.
  auto partition = [&](const Vec2& from, const Vec2& to, const std::vector<double>& junctions) {
    const bool along_x = from.y == to.y;
    const double a = along_x ? from.x : from.y;
    const double z = along_x ? to.x : to.y;
    const double w = round2(b.uniform(c.door_width_min, c.door_width_max));
    for (int k = 0; k < 100; ++k)
    {
      const double d = round2(b.uniform(a + c.jamb_min, z - c.jamb_min - w));
      bool clear = d >= a + c.jamb_min && d + w <= z - c.jamb_min;
      for (const double j : junctions)
        clear = clear && (j + 0.5 * t + c.jamb_min <= d || j - 0.5 * t - c.jamb_min >= d + w);
      if (!clear)
        continue;
      auto piece = [&](double p, double q) {
        const double mid = 0.5 * (p + q);
        const Vec2 centre = along_x ? Vec2{ mid, from.y } : Vec2{ from.x, mid };
        b.addWall(
            box("partition" + std::to_string(++pieces), centre, along_x ? Vec2{ q - p, t } : Vec2{ t, q - p }, 0.0));
      };
      piece(a - into, d);
      piece(d + w, z + into);
      doors.push_back(fmt(w));
      return true;
    }
    return false;
  };
  std::vector<double> junctions;
  for (const double y : ys)
    if (!std::isnan(y))
      junctions.push_back(y);
  if (!partition({ xv, y0 }, { xv, y1 }, junctions))
    return false;
  // The halves' partitions end on the vertical one's faces.
  if (!std::isnan(ys[0]) && !partition({ x0, ys[0] }, { xv - 0.5 * t - into, ys[0] }, {}))
    return false;
  if (!std::isnan(ys[1]) && !partition({ xv + 0.5 * t + into, ys[1] }, { x1, ys[1] }, {}))
    return false;
  std::string list;
  for (const std::string& d : doors)
    list += (list.empty() ? "" : ", ") + d;
  b.headline("A " + fmt(length_) + " x " + fmt(width) + " m floor plan of " + std::to_string(doors.size() + 1) +
             " rooms, partitions " + fmt(t) + " m thick with doorways of " + list + " m.");
  return true;
}

bool buildCurved(Builder& b, const CurvedFamilyConfig& c)
{
  double length_ = round2(b.uniform(c.room_length_min, c.room_length_max));
  double width = round2(b.uniform(c.room_width_min, c.room_width_max));
  const double margin = 2.0 * b.room().start_end_margin + 0.1;
  std::vector<Vec2> v;
  std::vector<std::string> what;
  // The inner points of the side from `from` (already in v) to `to` (added by the caller): a bay
  // (bulging out) or a bump (bulging in) in its middle, with straight wall either side.
  auto side = [&](const Vec2& from, const Vec2& to) {
    const double l = length(from, to);
    const Vec2 u = unit(sub(to, from));
    const Vec2 out{ u.y, -u.x };
    const double chord = round2(b.uniform(c.bay_chord_min, c.bay_chord_max));
    if (l < chord + 2.0 * margin || !b.chance(c.bay_probability))
      return;
    const double depth = round2(b.uniform(c.bay_depth_min, c.bay_depth_max));
    const bool bay = b.chance(0.5);
    const Vec2 a = add(from, u, b.uniform(margin, l - margin - chord));
    const double rho = (0.25 * chord * chord + depth * depth) / (2.0 * depth);
    const double half = std::asin(0.5 * chord / rho);
    const Vec2 n = bay ? out : Vec2{ -out.x, -out.y };
    const Vec2 centre = add(add(a, u, 0.5 * chord), n, -(rho - depth));
    v.push_back(a);
    // About its centre a bay's arc turns CCW from a to the chord's end, a bump's clockwise.
    appendArc(v, centre, a, (bay ? 2.0 : -2.0) * half, c.segment_length);
    v.back() = add(a, u, chord);
    what.push_back(std::string(bay ? "a bay " : "a bump ") + fmt(chord) + " m wide, " + fmt(depth) + " m deep");
  };
  if (b.chance(c.stadium_probability))
  {
    // Straight sides of at least 4.5 m: room for six starts a metre apart.
    width = std::min(width, 5.5);
    length_ = std::max(length_, width + 4.5);
    const double r = 0.5 * width;
    const double x = 0.5 * length_ - r;
    v.push_back({ -x, -r });
    side({ -x, -r }, { x, -r });
    v.push_back({ x, -r });
    appendArc(v, { x, 0.0 }, { x, -r }, M_PI, c.segment_length);
    v.back() = { x, r };
    side({ x, r }, { -x, r });
    v.push_back({ -x, r });
    appendArc(v, { -x, 0.0 }, { -x, r }, M_PI, c.segment_length);
    v.pop_back();  // back at the first point
    b.headline("A stadium-shaped room " + fmt(length_) + " x " + fmt(width) + " m (round ends of " + fmt(r) + " m).");
  }
  else
  {
    const std::vector<Vec2> corners = rectangle(length_, width);
    // Each corner is plain, rounded (a quarter arc) or chamfered (an angled wall), trimmed by
    // `cut` along both of its sides.
    double cut[4];
    int kind[4];  // 0 plain, 1 rounded, 2 chamfered
    for (int k = 0; k < 4; ++k)
    {
      kind[k] = b.chance(c.corner_probability) ? (b.chance(0.5) ? 1 : 2) : 0;
      cut[k] = kind[k] ? round2(b.uniform(c.corner_size_min, c.corner_size_max)) : 0.0;
    }
    auto at = [&](int k) { return corners[static_cast<std::size_t>(k % 4)]; };
    auto entry = [&](int k) { return add(at(k), unit(sub(at(k), at(k + 3))), -cut[k % 4]); };
    auto exit = [&](int k) { return add(at(k), unit(sub(at(k + 1), at(k))), cut[k % 4]); };
    for (int k = 0; k < 4; ++k)
    {
      const Vec2 a = entry(k);
      const Vec2 z = exit(k);
      v.push_back(a);
      if (kind[k] == 1)
      {
        appendArc(v, add(a, unit(sub(at(k + 1), at(k))), cut[k]), a, M_PI / 2, c.segment_length);
        v.back() = z;
        what.push_back("a rounded corner (" + fmt(cut[k]) + " m radius)");
      }
      else if (kind[k] == 2)
      {
        v.push_back(z);
        what.push_back("a chamfered corner (an angled wall cutting " + fmt(cut[k]) + " m off both sides)");
      }
      side(z, entry(k + 1));
    }
    b.headline("A " + fmt(length_) + " x " + fmt(width) + " m room with curved and angled walls.");
  }
  // Drop repeated points (a zero-length cut or side).
  std::vector<Vec2> clean;
  for (const Vec2& p : v)
    if (clean.empty() || length(clean.back(), p) > 1e-9)
      clean.push_back(p);
  while (clean.size() > 1 && length(clean.back(), clean.front()) <= 1e-9)
    clean.pop_back();
  if (!wideEverywhere(clean, b.room().min_gap, 2.0 * b.room().min_gap))
    return false;
  b.setOutline(clean);

  // Angled stubs on long straight edges; those edges get no checkpoint.
  std::vector<std::size_t> long_edges;
  for (std::size_t k = 0; k < b.edges().size(); ++k)
    if (length(b.edges()[k].a, b.edges()[k].b) >= 3.0)
      long_edges.push_back(k);
  std::vector<bool> hosts_stub(b.edges().size(), false);
  const int stubs = long_edges.empty() ? 0 : b.integer(0, c.angled_stubs_max);
  for (int s = 0; s < stubs; ++s)
  {
    for (int a = 0; a < b.room().placement_attempts; ++a)
    {
      const std::size_t k = long_edges[static_cast<std::size_t>(b.integer(0, static_cast<int>(long_edges.size()) - 1))];
      const Edge& e = b.edges()[k];
      const Vec2 u = unit(sub(e.b, e.a));
      const double l = length(e.a, e.b);
      const double angle = b.uniform(c.stub_angle_min, c.stub_angle_max) * M_PI / 180.0;
      const double stub = round2(b.uniform(c.stub_length_min, c.stub_length_max));
      const Vec2 dir = add(Vec2{ u.x * std::cos(angle), u.y * std::cos(angle) }, leftOf(u), std::sin(angle));
      const Vec2 base = add(e.a, u, b.uniform(1.0, l - 1.0));
      const Vec2 root = add(base, dir, -0.5 * b.room().wall_thickness / std::sin(angle));
      const Vec2 tip = add(base, dir, stub);
      const Vec2 mid = add(root, sub(tip, root), 0.5);
      const Shape wall =
          box("angled_stub" + std::to_string(s + 1), mid, { length(root, tip), 0.1 }, std::atan2(dir.y, dir.x));
      if (b.tryPlace({ wall }, { e.wall }, true))
      {
        hosts_stub[k] = true;
        what.push_back("an angled stub " + fmt(stub) + " m long at " + fmt(angle * 180.0 / M_PI) + " deg to its wall");
        break;
      }
    }
  }
  for (std::size_t k = 0; k < b.edges().size(); ++k)
    if (!hosts_stub[k] && length(b.edges()[k].a, b.edges()[k].b) >= 1.5)
      b.addEdgeCheckpoint(k);
  for (const std::string& w : what)
    b.describe(w);
  return true;
}

}  // namespace families
}  // namespace wallfollow_rl

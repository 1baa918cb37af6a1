// The room is laid out in its own axis-aligned frame (interior [0, L] x [0, W]) side by side in the
// order a right-wall follower meets them: south (east-bound), east, north, west, i.e. counter-
// clockwise with the wall on the robot's right. On each side a point is (u, v): u along the side
// in the travel direction, v into the room. A feature stands on one side (or, in a corner, on the
// side it ends and the next); keeping min_gap between features and every other wall means the
// follower's path visits them one after the other, so starts and checkpoints can be put on the
// straight stretches of that path per side. Everything is rotated and shifted at the end, and the
// starts are checked in the final frame with the same ray caster the tests use.
#include "wallfollow_rl/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/exploration.hpp"
#include "wallfollow_rl/ray_caster.hpp"
#include "world_generator_layout.hpp"

namespace wallfollow_rl
{
namespace
{
using namespace layout;

class Generator
{
public:
  Generator(std::uint64_t seed, const WorldGeneratorConfig& c) : c_(c), rng_(seed), seed_(seed) {}

  bool tryWorld(World& out)
  {
    features_.clear();
    runs_.clear();
    checkpoints_.clear();
    described_.clear();
    room_walls_.clear();
    std::fill(std::begin(count_), std::end(count_), 0);
    length_ = round2(uniform(c_.room_length_min, c_.room_length_max));
    width_ = round2(uniform(c_.room_width_min, c_.room_width_max));
    sides_[0] = { "south", "south-east", { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 }, length_ };
    sides_[1] = { "east", "north-east", { length_, 0.0 }, { 0.0, 1.0 }, { -1.0, 0.0 }, width_ };
    sides_[2] = { "north", "north-west", { length_, width_ }, { -1.0, 0.0 }, { 0.0, -1.0 }, length_ };
    sides_[3] = { "west", "south-west", { 0.0, width_ }, { 0.0, -1.0 }, { 1.0, 0.0 }, width_ };

    const int corridors = integer(c_.corridors_min, c_.corridors_max);
    for (int i = 0; i < corridors; ++i)
    {
      if (!placeSome([this] { return drawCorner(Kind::corridor); }) && i < c_.corridors_min)
        return false;
    }
    if (uniform(0.0, 1.0) < c_.notch_probability)
      placeSome([this] { return drawCorner(Kind::notch); });
    const int side_features = integer(c_.side_features_min, c_.side_features_max);
    int placed = 0;
    for (int i = 0; i < side_features; ++i)
    {
      placed += placeSome([this] { return drawSideFeature(); }) ? 1 : 0;
    }
    if (placed < c_.side_features_min)
      return false;

    for (int s = 0; s < 4; ++s)
      traverseSide(s);
    out = World();
    transform(out);
    return placeStarts(out);
  }

private:
  double uniform(double lo, double hi)
  {
    return lo + (hi - lo) * uniform01(rng_);
  }
  int integer(int lo, int hi)
  {
    return std::min(hi, lo + static_cast<int>(std::floor(uniform01(rng_) * (hi - lo + 1))));
  }

  template <typename Draw>
  bool placeSome(Draw draw)
  {
    for (int a = 0; a < c_.placement_attempts; ++a)
    {
      Feature f = draw();
      if (fits(f))
      {
        features_.push_back(f);
        return true;
      }
    }
    return false;
  }

  // min_gap to every other feature and to every wall the feature does not stand on.
  bool fits(const Feature& f) const
  {
    const int next = (f.side + 1) % 4;
    const double face[4] = { f.rect.y0, length_ - f.rect.x1, width_ - f.rect.y1, f.rect.x0 };
    for (int s = 0; s < 4; ++s)
    {
      const bool host = s == f.side || (isCorner(f.kind) && s == next);
      if (!host && face[s] < c_.min_gap)
        return false;
    }
    for (const Feature& g : features_)
    {
      if ((isCorner(f.kind) && isCorner(g.kind) && g.side == f.side) || distance(f.rect, g.rect) < c_.min_gap)
        return false;
    }
    return true;
  }

  Feature drawCorner(Kind kind)
  {
    Feature f;
    f.kind = kind;
    f.side = integer(0, 3);
    const Side& s = sides_[f.side];
    double along = 0.0;
    if (kind == Kind::corridor)
    {
      f.width = round2(uniform(c_.corridor_width_min, c_.corridor_width_max));
      f.thickness = round2(uniform(c_.corridor_wall_thickness_min, c_.corridor_wall_thickness_max));
      along = round2(uniform(c_.corridor_depth_min, c_.corridor_depth_max));
      f.depth = f.width + f.thickness;
    }
    else
    {
      along = round2(uniform(c_.notch_size_min, c_.notch_size_max));
      f.depth = round2(uniform(c_.notch_size_min, c_.notch_size_max));
    }
    f.u0 = s.length - along;
    f.u1 = s.length;
    f.rect = rectOf(s, f.u0, f.u1, 0.0, f.depth);
    return f;
  }

  Feature drawSideFeature()
  {
    Feature f;
    f.side = integer(0, 3);
    const Side& s = sides_[f.side];
    double along = 0.0;
    if (uniform(0.0, 1.0) < c_.block_probability)
    {
      f.kind = Kind::block;
      along = round2(uniform(c_.block_length_min, c_.block_length_max));
      f.depth = round2(uniform(c_.block_depth_min, c_.block_depth_max));
    }
    else
    {
      const bool thick = uniform(0.0, 1.0) < c_.thick_wall_probability;
      f.kind = thick ? Kind::thick_wall : Kind::stub;
      f.thickness = thick ? round2(uniform(c_.thick_wall_thickness_min, c_.thick_wall_thickness_max))
                          : round2(uniform(c_.stub_thickness_min, c_.stub_thickness_max));
      along = f.thickness;
      f.depth = round2(uniform(c_.stub_length_min, c_.stub_length_max));
    }
    f.u0 = round2(uniform(0.0, s.length - along));
    f.u1 = f.u0 + along;
    f.rect = rectOf(s, f.u0, f.u1, 0.0, f.depth);
    return f;
  }

  void addRun(const std::string& name, const Vec2& p, const Vec2& dir, double length)
  {
    runs_.push_back({ name, p, dir, length });
  }

  void addCheckpoint(const std::string& name, const Side& s, double u0, double u1, double v0, double v1)
  {
    checkpoints_.push_back({ "cp_" + name, rectOf(s, u0, u1, v0, v1) });
  }

  void addWall(const std::string& name, const Rect& r)
  {
    room_walls_.push_back({ name, r });
  }

  // Runs, checkpoints and walls of side `s` and of the corner at its end, in traversal order.
  void traverseSide(int s)
  {
    const Side& side = sides_[s];
    std::vector<const Feature*> on;
    double cursor = 0.0;
    for (const Feature& f : features_)
    {
      if (f.side == s)
        on.push_back(&f);
      if (isCorner(f.kind) && (f.side + 1) % 4 == s)
        cursor = f.depth;  // the previous corner's
    }
    std::sort(on.begin(), on.end(), [](const Feature* a, const Feature* b) { return a->u0 < b->u0; });
    // The side's own checkpoint goes on its longest free stretch.
    double best = 0.0;
    double best_u = -1.0;
    for (std::size_t i = 0; i <= on.size(); ++i)
    {
      const double a = i == 0 ? cursor : on[i - 1]->u1;
      const double b = i == on.size() ? side.length : on[i]->u0;
      if (b - a > best)
        best = b - a, best_u = 0.5 * (a + b);
    }
    const bool side_checkpoint = best >= 1.0;
    for (std::size_t i = 0; i <= on.size(); ++i)
    {
      const double a = i == 0 ? cursor : on[i - 1]->u1;
      const double b = i == on.size() ? side.length : on[i]->u0;
      if (b > a)
        addRun(side.name, at(side, a, 0.0), side.u, b - a);
      if (side_checkpoint && best_u > a && best_u < b)
        addCheckpoint(side.name, side, best_u - 0.5, best_u + 0.5, 0.0, 1.0);
      if (i < on.size())
        addFeature(*on[i]);
    }
  }

  void addFeature(const Feature& f)
  {
    const Side& s = sides_[f.side];
    const Vec2 back{ -s.u.x, -s.u.y };
    const Vec2 down{ -s.v.x, -s.v.y };
    const double t = 0.5 * c_.outer_wall_thickness;  // features reach into the walls they stand on
    std::string name;
    if (f.kind == Kind::corridor)
    {
      name = "corridor" + std::to_string(++count_[3]);
      const double d = f.u1 - f.u0;
      addRun(name + "_in", at(s, f.u0, 0.0), s.u, d);
      addCheckpoint(name, s, f.u1 - std::min(d, std::max(0.5 * d, 0.6)), f.u1, 0.0, f.width);
      addRun(name + "_back", at(s, f.u1, f.width), back, d);
      addRun(name + "_out", at(s, f.u0, f.depth), s.u, d);
      addWall(name, rectOf(s, f.u0, f.u1 + t, f.width, f.depth));
      described_.push_back("dead-end corridor " + name + " (" + fmt(f.width) + " m wide, " + fmt(d) + " m deep, " +
                           fmt(f.thickness) + " m wall) in the " + s.end_corner + " corner");
      return;
    }
    if (f.kind == Kind::notch)
    {
      name = "notch" + std::to_string(++count_[4]);
      addRun(name + "_side", at(s, f.u0, 0.0), s.v, f.depth);
      addRun(name + "_top", at(s, f.u0, f.depth), s.u, f.u1 - f.u0);
      addCheckpoint(name, s, f.u0, f.u1, f.depth, f.depth + 0.9);
      addWall(name, rectOf(s, f.u0, f.u1 + t, -t, f.depth));
      described_.push_back("notch " + name + " (" + fmt(f.u1 - f.u0) + " x " + fmt(f.depth) +
                           " m, L-shaped room) in the " + s.end_corner + " corner");
      return;
    }
    const int k = f.kind == Kind::stub ? 0 : (f.kind == Kind::thick_wall ? 1 : 2);
    static const char* const kNames[3] = { "stub", "thick_wall", "block" };
    name = kNames[k] + std::to_string(++count_[k]);
    addRun(name + "_up", at(s, f.u0, 0.0), s.v, f.depth);
    addRun(name + "_top", at(s, f.u0, f.depth), s.u, f.u1 - f.u0);
    addRun(name + "_down", at(s, f.u1, f.depth), down, f.depth);
    const double mid = 0.5 * (f.u0 + f.u1);
    addCheckpoint(name, s, std::min(f.u0, mid - 0.7), std::max(f.u1, mid + 0.7), f.depth, f.depth + 0.9);
    addWall(name, rectOf(s, f.u0, f.u1, -t, f.depth));
    if (f.kind == Kind::block)
      described_.push_back("block " + name + " (" + fmt(f.u1 - f.u0) + " x " + fmt(f.depth) + " m) on the " + s.name +
                           " wall");
    else
      described_.push_back(std::string(f.kind == Kind::stub ? "thin" : "thick") + " wall " + name + " (" +
                           fmt(f.depth) + " m long, " + fmt(f.thickness) + " m thick) standing out from the " + s.name +
                           " wall");
  }

  Vec2 place(const Vec2& p) const
  {
    const double x = p.x - 0.5 * length_;
    const double y = p.y - 0.5 * width_;
    return { shift_.x + cos_ * x - sin_ * y, shift_.y + sin_ * x + cos_ * y };
  }
  Vec2 turn(const Vec2& d) const
  {
    return { cos_ * d.x - sin_ * d.y, sin_ * d.x + cos_ * d.y };
  }

  void transform(World& w)
  {
    yaw_ = c_.rotate ? uniform(-M_PI, M_PI) : 0.0;
    cos_ = std::cos(yaw_);
    sin_ = std::sin(yaw_);
    shift_ = { round2(uniform(-c_.max_translation, c_.max_translation)),
               round2(uniform(-c_.max_translation, c_.max_translation)) };
    const double t = c_.outer_wall_thickness;
    std::vector<std::pair<std::string, Rect>> walls = {
      { "south", { -t, -t, length_ + t, 0.0 } },
      { "east", { length_, -t, length_ + t, width_ + t } },
      { "north", { -t, width_, length_ + t, width_ + t } },
      { "west", { -t, -t, 0.0, width_ + t } },
    };
    walls.insert(walls.end(), room_walls_.begin(), room_walls_.end());
    room_walls_.clear();
    for (const auto& [name, r] : walls)
    {
      Wall wall;
      wall.name = name;
      wall.center = place({ 0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1) });
      // The sizes are differences of cm values: rounded so 5.84 is not written as 5.8399999999999990.
      wall.size = { std::round((r.x1 - r.x0) * 1e6) / 1e6, std::round((r.y1 - r.y0) * 1e6) / 1e6 };
      wall.yaw = yaw_;
      w.walls.push_back(wall);
    }
    for (const Checkpoint& cp : checkpoints_)
    {
      const Rect& b = cp.box;
      w.regions.push_back(
          { cp.name, { place({ b.x0, b.y0 }), place({ b.x1, b.y0 }), place({ b.x1, b.y1 }), place({ b.x0, b.y1 }) } });
      w.lap.push_back(cp.name);
    }
    w.name = "gen_" + std::to_string(seed_);
  }

  bool startIsGood(const RayCaster& right, const World& w, const Pose2D& p) const
  {
    if (footprintClearance(w, p) < c_.start_clearance)
      return false;
    std::vector<double> r;
    for (const double d : { 0.0, -0.1, 0.1 })
    {
      right.cast({ p.x + d * std::cos(p.yaw), p.y + d * std::sin(p.yaw), p.yaw }, 100.0, r);
      if (std::abs(r[0] - c_.wall_distance) > 1e-9)
        return false;
    }
    return true;
  }

  // The first start on the first stretch long enough (the lap begins there), the others on
  // stretches drawn at random, each used once while there are unused ones.
  bool placeStarts(World& w)
  {
    const RayCaster right(w, BeamLayout{ 1, -M_PI / 2, 1.0 });
    std::vector<std::size_t> usable;
    for (std::size_t i = 0; i < runs_.size(); ++i)
    {
      if (runs_[i].length >= 2.0 * c_.start_end_margin + 0.1)
        usable.push_back(i);
    }
    if (usable.empty())
      return false;
    for (std::size_t i = usable.size() - 1; i > 1; --i)  // shuffle all but the first
    {
      std::swap(usable[i], usable[1 + static_cast<std::size_t>(integer(0, static_cast<int>(i) - 1))]);
    }
    const int wanted = integer(c_.starts_min, c_.starts_max);
    for (int k = 0, tries = 0; static_cast<int>(w.starts.size()) < wanted && tries < 20 * wanted; ++tries)
    {
      const Run& run = runs_[usable[static_cast<std::size_t>(k) % usable.size()]];
      const double x = uniform(c_.start_end_margin, run.length - c_.start_end_margin);
      const Vec2 pos = place(add(add(run.p, run.dir, x), left(run.dir), c_.wall_distance));
      const Vec2 dir = turn(run.dir);
      const Pose2D pose{ pos.x, pos.y, std::atan2(dir.y, dir.x) };
      if (!startIsGood(right, w, pose))
        continue;
      std::string name = run.name;
      for (int n = 2; w.findStart(name); ++n)
        name = run.name + "_" + std::to_string(n);
      w.starts.push_back({ name, pose });
      ++k;
    }
    if (static_cast<int>(w.starts.size()) < c_.starts_min)
      return false;
    char head[200];
    std::snprintf(head, sizeof(head),
                  "Generated (seed %llu): a %.2f x %.2f m room (room frame: south wall along x), rotated by %.1f deg "
                  "about its centre and centred at (%.2f, %.2f); %zu starts, a %zu-checkpoint lap. Features in lap "
                  "order: ",
                  static_cast<unsigned long long>(seed_), length_, width_, yaw_ * 180.0 / M_PI, shift_.x, shift_.y,
                  w.starts.size(), w.lap.size());
    w.description = head;
    for (std::size_t i = 0; i < described_.size(); ++i)
      w.description += (i ? "; " : "") + described_[i];
    w.description += ".";
    return w.lap.size() >= 2;
  }

  const WorldGeneratorConfig& c_;
  Rng rng_;
  std::uint64_t seed_;
  double length_ = 0.0, width_ = 0.0;
  Side sides_[4];
  std::vector<Feature> features_;
  std::vector<Run> runs_;
  std::vector<Checkpoint> checkpoints_;
  std::vector<std::pair<std::string, Rect>> room_walls_;
  std::vector<std::string> described_;
  int count_[5] = { 0, 0, 0, 0, 0 };
  double yaw_ = 0.0, cos_ = 1.0, sin_ = 0.0;
  Vec2 shift_;
};

}  // namespace

World generateWorld(std::uint64_t seed, const WorldGeneratorConfig& c)
{
  validateWorldGeneratorConfig(c);
  Generator g(seed, c);
  World w;
  for (int a = 0; a < c.world_attempts; ++a)
  {
    if (g.tryWorld(w))
    {
      w.source = w.name;
      return w;
    }
  }
  throw std::runtime_error("generateWorld(seed " + std::to_string(seed) + "): no world met the constraints in " +
                           std::to_string(c.world_attempts) + " attempts; loosen the config");
}

}  // namespace wallfollow_rl

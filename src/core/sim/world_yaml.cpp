// Reading and validating world YAML (format in worlds/README.md). Every error names the file
// and the field, and carries the line where the fault is at one node (ConfigError::line).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "wallfollow_rl/sim_world.hpp"  // RobotConfig: the footprint every start must leave clear
#include "wallfollow_rl/text_file.hpp"
#include "wallfollow_rl/world.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{
namespace
{
const std::set<std::string> kBehaviours = { "straight", "inside_corner", "outside_corner", "i_turn", "u_turn" };
// A wall's size or thickness: at most the whole coordinate range.
constexpr double kMaxExtent = 2.0 * kMaxWorldCoordinate;

std::string show(double v)
{
  std::ostringstream out;
  out << std::setprecision(10) << v;
  return out.str();
}

const std::string kRange = "+-" + show(kMaxWorldCoordinate) + " m";

// Reads one YAML document, always knowing which field it is at, so every error names it: the
// package's one reader (yaml_reader.hpp) in the world's wording ("x.yaml: walls[0].box: must be
// a mapping", the line in the ConfigError), with the world's own values (coordinates, lengths).
class Reader
{
public:
  explicit Reader(std::string source)
    : yaml_(source, "world", source + ": ", kMaxWorldFileBytes, Wording::kFieldFirst)
    , values_(yaml_, YAML::Node(YAML::NodeType::Undefined))
  {
  }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const
  {
    yaml_.problem(YAML::Node(YAML::NodeType::Undefined), field, problem);
  }
  // The same at a node: the error carries its line.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& problem) const
  {
    yaml_.problem(at, field, problem);
  }

  // The map at `node`, named `field`, whose keys must be among `allowed`: the first other one is
  // an error before any value is read (a misspelt key is named, not reported missing).
  YamlMap map(const YAML::Node& node, const std::string& field, const std::set<std::string>& allowed) const
  {
    if (!node.IsMap())
    {
      yaml_.notMap(node, field);
    }
    const YAML::Node key = YamlReader::unknownKey(node, allowed);
    if (key.IsDefined())
    {
      yaml_.unknown(key, join(field, key.as<std::string>()), "");
    }
    return YamlMap(yaml_, node, field);
  }

  // A finite number (YamlMap::numberAt).
  double number(const YAML::Node& n, const std::string& field) const
  {
    return values_.numberAt(n, field);
  }

  // A position (m): a number within +-kMaxWorldCoordinate.
  double coordinate(const YAML::Node& n, const std::string& field) const
  {
    const double v = number(n, field);
    if (std::abs(v) > kMaxWorldCoordinate)
    {
      fail(n, field, show(v) + " is outside the world's coordinate range " + kRange);
    }
    return v;
  }

  // A length (m): a number no larger than the whole coordinate range (its sign is checked by the caller).
  double length(const YAML::Node& n, const std::string& field) const
  {
    const double v = number(n, field);
    if (std::abs(v) > kMaxExtent)
    {
      fail(n, field, show(v) + " is longer than the world's coordinate range " + kRange + " allows");
    }
    return v;
  }

  std::vector<double> coordinates(const YAML::Node& n, const std::string& field, std::size_t count) const
  {
    return list(n, field, count, &Reader::coordinate);
  }

  std::vector<double> lengths(const YAML::Node& n, const std::string& field, std::size_t count) const
  {
    return list(n, field, count, &Reader::length);
  }

  std::string text(const YAML::Node& n, const std::string& field) const
  {
    if (!n.IsScalar() || n.Scalar().empty())
    {
      fail(n, field, "must be a non-empty string");
    }
    return n.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t count) const
  {
    return list(n, field, count, &Reader::number);
  }

  static std::string join(const std::string& field, const std::string& key)
  {
    return field.empty() ? key : field + "." + key;
  }

  static std::string item(const std::string& field, std::size_t i)
  {
    return field + "[" + std::to_string(i) + "]";
  }

private:
  using Element = double (Reader::*)(const YAML::Node&, const std::string&) const;

  std::vector<double> list(const YAML::Node& n, const std::string& field, std::size_t count, Element element) const
  {
    if (!n.IsSequence() || n.size() != count)
    {
      fail(n, field, "must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
    {
      out.push_back((this->*element)(n[i], item(field, i)));
    }
    return out;
  }

  YamlReader yaml_;
  YamlMap values_;
};

// The segment's end points are in range, but half the thickness beyond them, or a box's size and
// yaw, can still reach outside.
void checkExtent(const Reader& r, const Wall& w, const std::string& f)
{
  for (const Vec2& c : w.corners())
  {
    if (std::abs(c.x) > kMaxWorldCoordinate || std::abs(c.y) > kMaxWorldCoordinate)
    {
      r.fail(f, "reaches (" + show(c.x) + ", " + show(c.y) + "), outside the world's coordinate range " + kRange);
    }
  }
}

Wall readRectangle(const Reader& r, YamlMap& n, const std::string& f, Wall w)
{
  if (n.has("segment"))
  {
    const auto s = r.coordinates(n.node("segment"), f + ".segment", 4);
    const double thickness = r.length(n.need("thickness"), f + ".thickness");
    if (!(thickness > 0.0))
    {
      r.fail(f + ".thickness", "must be > 0");
    }
    const double length = std::hypot(s[2] - s[0], s[3] - s[1]);
    if (!(length > 0.0))
    {
      r.fail(f + ".segment", "end points must differ");
    }
    // Half the thickness beyond each end, so walls whose centre lines meet close their corner.
    w.center = { 0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3]) };
    w.size = { length + thickness, thickness };
    w.yaw = std::atan2(s[3] - s[1], s[2] - s[0]);
    checkExtent(r, w, f);
    return w;
  }
  if (n.has("thickness"))
  {
    r.fail(f + ".thickness", "only allowed with 'segment'");
  }
  const std::string bf = f + ".box";
  YamlMap b = r.map(n.node("box"), bf, { "center", "size", "yaw" });
  const auto c = r.coordinates(b.need("center"), bf + ".center", 2);
  const auto s = r.lengths(b.need("size"), bf + ".size", 2);
  if (!(s[0] > 0.0) || !(s[1] > 0.0))
  {
    r.fail(bf + ".size", "both sizes must be > 0");
  }
  w.center = { c[0], c[1] };
  w.size = { s[0], s[1] };
  w.yaw = b.has("yaw") ? r.number(b.node("yaw"), bf + ".yaw") : 0.0;
  b.node("yaw");
  b.finish();
  checkExtent(r, w, f);
  return w;
}

// A circle's centre is in range, but its radius can still reach outside.
void checkExtent(const Reader& r, const Circle& c, const std::string& f)
{
  const auto reach = [&](double x, double y) {
    r.fail(f, "reaches (" + show(x) + ", " + show(y) + "), outside the world's coordinate range " + kRange);
  };
  if (std::abs(c.center.x) + c.radius > kMaxWorldCoordinate)
  {
    reach(c.center.x + std::copysign(c.radius, c.center.x), c.center.y);
  }
  if (std::abs(c.center.y) + c.radius > kMaxWorldCoordinate)
  {
    reach(c.center.x, c.center.y + std::copysign(c.radius, c.center.y));
  }
}

Circle readCircle(const Reader& r, YamlMap& n, const std::string& f, std::string name)
{
  if (n.has("thickness"))
  {
    r.fail(f + ".thickness", "only allowed with 'segment'");
  }
  const std::string cf = f + ".circle";
  YamlMap c = r.map(n.node("circle"), cf, { "center", "radius" });
  const auto xy = r.coordinates(c.need("center"), cf + ".center", 2);
  const YAML::Node radius = c.need("radius");
  Circle out;
  out.name = std::move(name);
  out.center = { xy[0], xy[1] };
  out.radius = r.length(radius, cf + ".radius");
  if (!(out.radius > 0.0))
  {
    r.fail(radius, cf + ".radius", "must be > 0");
  }
  c.finish();
  checkExtent(r, out, f);
  return out;
}

// One entry of `walls:`: a rectangle (segment or box) goes to w.walls, a circle to w.circles.
// Returns the entry's name.
std::string readWall(const Reader& r, const YAML::Node& entry, const std::string& f, World& world)
{
  YamlMap n = r.map(entry, f, { "name", "segment", "thickness", "box", "circle" });
  Wall w;
  w.name = r.text(n.need("name"), f + ".name");
  const bool has_segment = n.has("segment");
  const bool has_box = n.has("box");
  const bool has_circle = n.has("circle");
  if (int{ has_segment } + int{ has_box } + int{ has_circle } != 1)
  {
    r.fail(f, "needs exactly one of 'segment', 'box' or 'circle'");
  }
  if (has_circle)
  {
    world.circles.push_back(readCircle(r, n, f, w.name));
    n.finish();
    return w.name;
  }
  world.walls.push_back(readRectangle(r, n, f, std::move(w)));
  n.finish();
  return world.walls.back().name;
}

Region readRegion(const Reader& r, const YAML::Node& entry, const std::string& f)
{
  YamlMap n = r.map(entry, f, { "name", "box", "polygon" });
  Region g;
  g.name = r.text(n.need("name"), f + ".name");
  const bool has_box = n.has("box");
  if (has_box == n.has("polygon"))
  {
    r.fail(f, "needs exactly one of 'box' or 'polygon'");
  }
  if (has_box)
  {
    const std::string bf = f + ".box";
    YamlMap box = r.map(n.node("box"), bf, { "min", "max" });
    const auto lo = r.coordinates(box.need("min"), bf + ".min", 2);
    const auto hi = r.coordinates(box.need("max"), bf + ".max", 2);
    if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
    {
      r.fail(bf + ".max", "must be greater than min in x and y");
    }
    g.polygon = { { lo[0], lo[1] }, { hi[0], lo[1] }, { hi[0], hi[1] }, { lo[0], hi[1] } };
    box.finish();
    n.finish();
    return g;
  }
  const YAML::Node p = n.node("polygon");
  const std::string pf = f + ".polygon";
  if (!p.IsSequence() || p.size() < 3)
  {
    r.fail(pf, "must be a list of at least 3 [x, y] points");
  }
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const auto xy = r.coordinates(p[i], Reader::item(pf, i), 2);
    g.polygon.push_back({ xy[0], xy[1] });
  }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < g.polygon.size(); ++i)
  {
    const Vec2& a = g.polygon[i];
    const Vec2& b = g.polygon[(i + 1) % g.polygon.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  if (std::abs(twice_area) < 1e-12)
  {
    r.fail(pf, "has zero area");
  }
  n.finish();
  return g;
}

void checkUnique(const Reader& r, const std::vector<std::string>& names, const std::string& field)
{
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    if (!seen.insert(names[i]).second)
    {
      r.fail(Reader::item(field, i) + ".name", "duplicate name '" + names[i] + "'");
    }
  }
}

template <typename T>
void checkUnique(const Reader& r, const std::vector<T>& items, const std::string& field)
{
  std::vector<std::string> names;
  for (const T& item : items)
  {
    names.push_back(item.name);
  }
  checkUnique(r, names, field);
}

World readWorld(const Reader& r, const YAML::Node& document)
{
  if (!document || document.IsNull())
  {
    r.fail("(document)", "is empty");
  }
  YamlMap root = r.map(document, "", { "name", "description", "walls", "starts", "regions", "lap", "task" });
  World w;
  w.name = r.text(root.need("name"), "name");
  w.description = root.string("description", "");

  const YAML::Node walls = root.need("walls");
  if (!walls.IsSequence() || walls.size() == 0)
  {
    r.fail("walls", "must be a non-empty list");
  }
  // Names in file order, so a duplicate is named at its own entry whatever its shape.
  std::vector<std::string> wall_names;
  for (std::size_t i = 0; i < walls.size(); ++i)
  {
    wall_names.push_back(readWall(r, walls[i], Reader::item("walls", i), w));
  }
  checkUnique(r, wall_names, "walls");

  const YAML::Node starts = root.need("starts");
  if (!starts.IsSequence() || starts.size() == 0)
  {
    r.fail("starts", "must be a non-empty list");
  }
  for (std::size_t i = 0; i < starts.size(); ++i)
  {
    const std::string f = Reader::item("starts", i);
    YamlMap entry = r.map(starts[i], f, { "name", "pose" });
    Start s;
    s.name = r.text(entry.need("name"), f + ".name");
    const YAML::Node pose = entry.need("pose");
    entry.finish();
    const auto p = r.numbers(pose, f + ".pose", 3);
    s.pose = { r.coordinate(pose[0], f + ".pose[0]"), r.coordinate(pose[1], f + ".pose[1]"), p[2] };
    for (const Wall& wall : w.walls)
    {
      if (wall.contains(s.pose.x, s.pose.y))
      {
        r.fail(f + ".pose", "lies inside wall '" + wall.name + "'");
      }
    }
    for (const Circle& circle : w.circles)
    {
      if (circle.contains(s.pose.x, s.pose.y))
      {
        r.fail(f + ".pose", "lies inside wall '" + circle.name + "'");
      }
    }
    // The centre being clear is not enough: a start the footprint already overlaps would begin in
    // contact with the wall.
    const RobotConfig robot;
    const Wall footprint =
        footprintAt(s.pose, robot.footprint_x_min, robot.footprint_x_max, robot.footprint_half_width);
    const auto overlapping = [&](const std::string& wall) {
      r.fail(f + ".pose", "the robot's footprint there (x from " + show(robot.footprint_x_min) + " to " +
                              show(robot.footprint_x_max) + " m, y within +-" + show(robot.footprint_half_width) +
                              " m of the pose) overlaps wall '" + wall + "'");
    };
    for (const Wall& wall : w.walls)
    {
      if (footprint.overlaps(wall))
      {
        overlapping(wall.name);
      }
    }
    for (const Circle& circle : w.circles)
    {
      if (circle.overlaps(footprint))
      {
        overlapping(circle.name);
      }
    }
    w.starts.push_back(s);
  }
  checkUnique(r, w.starts, "starts");

  if (root.has("regions"))
  {
    const YAML::Node regions = root.node("regions");
    if (!regions.IsSequence())
    {
      r.fail("regions", "must be a list");
    }
    for (std::size_t i = 0; i < regions.size(); ++i)
    {
      w.regions.push_back(readRegion(r, regions[i], Reader::item("regions", i)));
    }
    checkUnique(r, w.regions, "regions");
  }

  if (root.has("lap"))
  {
    const YAML::Node lap = root.node("lap");
    if (!lap.IsSequence() || lap.size() < 2)
    {
      r.fail("lap", "must be a list of at least 2 region names");
    }
    for (std::size_t i = 0; i < lap.size(); ++i)
    {
      const std::string name = r.text(lap[i], Reader::item("lap", i));
      if (!w.findRegion(name))
      {
        r.fail(Reader::item("lap", i), "no region named '" + name + "'");
      }
      w.lap.push_back(name);
    }
  }

  if (root.has("task"))
  {
    YamlMap t = r.map(root.node("task"), "task", { "behaviour", "start", "goal", "time_limit" });
    Task task;
    task.behaviour = r.text(t.need("behaviour"), "task.behaviour");
    if (kBehaviours.count(task.behaviour) == 0)
    {
      r.fail("task.behaviour", "must be one of straight, inside_corner, outside_corner, i_turn, u_turn");
    }
    task.start = r.text(t.need("start"), "task.start");
    if (!w.findStart(task.start))
    {
      r.fail("task.start", "no start named '" + task.start + "'");
    }
    task.goal = r.text(t.need("goal"), "task.goal");
    if (!w.findRegion(task.goal))
    {
      r.fail("task.goal", "no region named '" + task.goal + "'");
    }
    task.time_limit = r.number(t.need("time_limit"), "task.time_limit");
    if (!(task.time_limit > 0.0))
    {
      r.fail("task.time_limit", "must be > 0");
    }
    t.finish();
    w.task = task;
  }
  root.finish();
  return w;
}

}  // namespace

World parseWorld(const std::string& yaml_text, const std::string& source)
{
  const Reader reader(source);
  const std::string problem = textProblem(yaml_text, kMaxWorldFileBytes, "world");
  if (!problem.empty())
  {
    reader.fail("(document)", problem);
  }
  const YAML::Node root = YamlReader(source, "world", source + ": ", kMaxWorldFileBytes).parse(yaml_text);
  World w;
  try
  {
    w = readWorld(reader, root);
  }
  catch (const YAML::Exception& e)
  {
    // Safety net for shapes the reader does not anticipate (e.g. a mapping where a key was expected).
    throw WorldError(source + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg, source, e.mark.line + 1);
  }
  w.source = source;
  return w;
}

World loadWorld(const std::string& path)
{
  // Checked before parsing: YAML of tens of megabytes takes minutes and gigabytes to parse.
  return parseWorld(YamlReader(path, "world", path + ": (file): ", kMaxWorldFileBytes).readText(), path);
}

}  // namespace wallfollow_rl

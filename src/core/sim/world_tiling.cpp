#include "wallfollow_rl/world_tiling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
struct Box
{
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void add(double x, double y)
  {
    min_x = std::min(min_x, x);
    min_y = std::min(min_y, y);
    max_x = std::max(max_x, x);
    max_y = std::max(max_y, y);
  }
};

Box boundsOf(const World& world)
{
  Box box;
  for (const Wall& wall : world.walls)
    for (const Vec2& c : wall.corners())
      box.add(c.x, c.y);
  for (const Circle& circle : world.circles)
  {
    box.add(circle.center.x - circle.radius, circle.center.y - circle.radius);
    box.add(circle.center.x + circle.radius, circle.center.y + circle.radius);
  }
  for (const Start& start : world.starts)
    box.add(start.pose.x, start.pose.y);
  for (const Region& region : world.regions)
    for (const Vec2& p : region.polygon)
      box.add(p.x, p.y);
  return box;
}
}  // namespace

World tileWorlds(const std::vector<std::pair<std::string, World>>& worlds, const TilingConfig& config)
{
  if (worlds.empty())
    throw std::invalid_argument("tileWorlds: no world given");
  if (!std::isfinite(config.gap) || config.gap <= 0.0)
    throw std::invalid_argument("tileWorlds: the gap must be > 0 m");
  const std::size_t columns = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(worlds.size()))));

  World tiled;
  tiled.name = config.name;
  std::ostringstream gap;
  gap << config.gap;
  tiled.description = "Tiled from " + std::to_string(worlds.size()) + " worlds, " + gap.str() + " m apart, in rows of " +
                      std::to_string(columns) + " (part k's names start with k_):";
  double row_y = 0.0;
  double row_height = 0.0;
  double x = 0.0;
  for (std::size_t k = 0; k < worlds.size(); ++k)
  {
    if (k % columns == 0 && k > 0)
    {
      row_y += row_height + config.gap;
      row_height = 0.0;
      x = 0.0;
    }
    const World& part = worlds[k].second;
    const Box box = boundsOf(part);
    const double dx = x - box.min_x;
    const double dy = row_y - box.min_y;
    const std::string prefix = std::to_string(k) + "_";
    // A file is named by its world's name, so the description does not depend on where it lies.
    const std::string& label = worlds[k].first.find('/') == std::string::npos ? worlds[k].first : part.name;
    tiled.description += " " + std::to_string(k) + " " + label + ";";
    for (Wall wall : part.walls)
    {
      wall.name = prefix + wall.name;
      wall.center.x += dx;
      wall.center.y += dy;
      tiled.walls.push_back(wall);
    }
    for (Circle circle : part.circles)
    {
      circle.name = prefix + circle.name;
      circle.center.x += dx;
      circle.center.y += dy;
      tiled.circles.push_back(circle);
    }
    for (Start start : part.starts)
    {
      start.name = prefix + start.name;
      start.pose.x += dx;
      start.pose.y += dy;
      tiled.starts.push_back(start);
    }
    for (Region region : part.regions)
    {
      region.name = prefix + region.name;
      for (Vec2& p : region.polygon)
      {
        p.x += dx;
        p.y += dy;
      }
      tiled.regions.push_back(region);
    }
    x += (box.max_x - box.min_x) + config.gap;
    row_height = std::max(row_height, box.max_y - box.min_y);
  }
  // Through the writer and the reader, so the result obeys every rule a world file does.
  return parseWorld(worldToYaml(tiled), tiled.name);
}

}  // namespace wallfollow_rl

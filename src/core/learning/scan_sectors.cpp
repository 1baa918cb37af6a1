#include "wallfollow_rl/scan_sectors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
// Half a micro-degree: beam angles computed as angle_min + i * increment carry rounding error, and
// a beam sitting exactly on a sector bound (e.g. 335°) must be counted inside.
constexpr double kAngleToleranceDeg = 5e-7;
constexpr double kRadToDeg = 180.0 / M_PI;

// deg mod 360 in [0, 360). fmod's result for the angles a scan gives (within a turn or two of 0),
// without its call: there fmod(deg, 360) is deg, deg - 360 or deg + 360 exactly (Sterbenz), so
// the shortcuts return the same bits; anything else (and NaN) goes through fmod.
double wrap360(double deg)
{
  if (deg >= 0.0 && deg < 360.0)
  {
    return deg;
  }
  if (deg >= 360.0 && deg < 720.0)
  {
    return deg - 360.0;
  }
  if (deg > -360.0 && deg < 0.0)
  {
    return deg + 360.0;
  }
  if (deg > -720.0 && deg < -360.0)
  {
    return (deg + 360.0) + 360.0;
  }
  double w = std::fmod(deg, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

std::string num(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

void checkScan(const ScanView& scan)
{
  if (!(scan.angle_increment > 0.0) || !std::isfinite(scan.angle_increment))
  {
    throw std::invalid_argument("scan angle_increment must be positive and finite");
  }
  if (!(scan.range_max > 0.0) || !std::isfinite(scan.range_max))
  {
    throw std::invalid_argument("scan range_max must be positive and finite");
  }
  if (scan.size > 0 && scan.ranges == nullptr)
  {
    throw std::invalid_argument("scan has beams but no range data");
  }
}
}  // namespace

bool isReturn(float range, double range_min, double range_max)
{
  return std::isfinite(range) && range > 0.0F && range >= range_min && range <= range_max;
}

bool inSector(double beam_deg, const Sector& sector)
{
  const double width = sector.to_deg - sector.from_deg;
  if (width >= 360.0 - kAngleToleranceDeg)
  {
    return true;
  }
  // Offset of the beam CCW from the sector start, in [0, 360).
  const double offset = wrap360(beam_deg - sector.from_deg + kAngleToleranceDeg) - kAngleToleranceDeg;
  return offset <= wrap360(width) + kAngleToleranceDeg;
}

std::string scanProblem(const ScanView& scan, const std::vector<Sector>& sectors, int min_returns)
{
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) || !(scan.angle_increment > 0.0))
  {
    return "angle_min " + num(scan.angle_min) + " and angle_increment " + num(scan.angle_increment) +
           " must be finite, the increment positive";
  }
  if (!std::isfinite(scan.range_max) || !(scan.range_max > 0.0) || !std::isfinite(scan.range_min) ||
      !(scan.range_min >= 0.0) || !(scan.range_min < scan.range_max))
  {
    return "range_min " + num(scan.range_min) + " and range_max " + num(scan.range_max) +
           " must be finite with 0 <= range_min < range_max";
  }
  if (scan.size > 0 && scan.ranges == nullptr)
  {
    return "the scan has beams but no range data";
  }
  // Runs on every scan of every driver, so it stops as soon as the scan is known to be usable. A scan
  // of a full turn puts a beam in every sector at least one increment wide; other sectors (and
  // scans) are checked beam by beam.
  const double increment_deg = scan.angle_increment * kRadToDeg;
  const bool full_turn = static_cast<double>(scan.size) * increment_deg >= 360.0 - kAngleToleranceDeg;
  std::vector<bool> covered(sectors.size(), false);
  std::size_t uncovered = 0;
  for (std::size_t k = 0; k < sectors.size(); ++k)
  {
    covered[k] = full_turn && sectors[k].to_deg - sectors[k].from_deg >= increment_deg;
    uncovered += covered[k] ? 0 : 1;
  }
  int returns = 0;
  for (std::size_t i = 0; i < scan.size && (returns < min_returns || uncovered > 0); ++i)
  {
    if (isReturn(scan.ranges[i], scan.range_min, scan.range_max))
    {
      ++returns;
    }
    const double beam_deg = (scan.angle_min + static_cast<double>(i) * scan.angle_increment) * kRadToDeg;
    for (std::size_t k = 0; k < sectors.size() && uncovered > 0; ++k)
    {
      if (!covered[k] && inSector(beam_deg, sectors[k]))
      {
        covered[k] = true;
        --uncovered;
      }
    }
  }
  for (std::size_t k = 0; k < sectors.size(); ++k)
  {
    if (!covered[k])
    {
      return "no beam of the " + std::to_string(scan.size) + " lies in the sector [" + num(sectors[k].from_deg) + ", " +
             num(sectors[k].to_deg) + "] deg";
    }
  }
  if (returns < min_returns)
  {
    return std::to_string(returns) + " of " + std::to_string(scan.size) + " beams are real returns (at least " +
           std::to_string(min_returns) + " needed; 0, NaN, inf, negative and out-of-range readings are none)";
  }
  return std::string();
}

std::vector<std::size_t> sectorBeams(const ScanView& scan, const Sector& sector)
{
  checkScan(scan);
  std::vector<std::size_t> beams;
  for (std::size_t i = 0; i < scan.size; ++i)
  {
    const double beam_deg = (scan.angle_min + static_cast<double>(i) * scan.angle_increment) * kRadToDeg;
    if (inSector(beam_deg, sector))
    {
      beams.push_back(i);
    }
  }
  return beams;
}

const std::vector<std::uint32_t>& sectorBeamIndices(const ScanView& scan, const Sector& sector, DegreesOf how)
{
  struct Entry
  {
    double angle_min;
    double increment;
    std::size_t size;
    double from_deg;
    double to_deg;
    DegreesOf how;
    std::vector<std::uint32_t> beams;
  };
  // A driver sees one layout and a handful of sectors: a short list, searched in order. A deque keeps
  // the entries where they are as it grows; past kMaxEntries (a thread fed many layouts) it starts
  // afresh.
  constexpr std::size_t kMaxEntries = 64;
  thread_local std::deque<Entry> entries;
  for (const Entry& e : entries)
  {
    // Exact comparisons: another bit of angle_min or the increment is another layout.
    if (e.size == scan.size && e.angle_min == scan.angle_min && e.increment == scan.angle_increment &&
        e.from_deg == sector.from_deg && e.to_deg == sector.to_deg && e.how == how)
      return e.beams;
  }
  if (entries.size() >= kMaxEntries)
    entries.clear();
  Entry e{ scan.angle_min, scan.angle_increment, scan.size, sector.from_deg, sector.to_deg, how, {} };
  for (std::size_t i = 0; i < scan.size; ++i)
  {
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double deg = how == DegreesOf::kScaled ? angle * kRadToDeg : angle * 180.0 / M_PI;
    if (inSector(deg, sector))
      e.beams.push_back(static_cast<std::uint32_t>(i));
  }
  entries.push_back(std::move(e));
  return entries.back().beams;
}

namespace
{
// The smallest range among the real returns of `sector` that keep(range, angle in rad) accepts,
// range_max when there is none: over the sector's beams (sectorBeamIndices), in their order.
template <class Keep>
double minReturnInSector(const ScanView& scan, const Sector& sector, Keep keep)
{
  checkScan(scan);
  double best = scan.range_max;
  for (const std::uint32_t i : sectorBeamIndices(scan, sector))
  {
    const float r = scan.ranges[i];
    if (!isReturn(r, scan.range_min, scan.range_max) || !(r < best))
    {
      continue;
    }
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    if (keep(r, angle))
    {
      best = r;
    }
  }
  return best;
}
}  // namespace

double sectorMin(const ScanView& scan, const Sector& sector)
{
  return minReturnInSector(scan, sector, [](float, double) { return true; });
}

double sectorMinInLane(const ScanView& scan, const Sector& sector, double half_width)
{
  return minReturnInSector(
      scan, sector, [half_width](float r, double angle) { return std::fabs(r * std::sin(angle)) <= half_width; });
}

double bodyClearance(const ScanView& scan, const BodyBox& body)
{
  checkScan(scan);
  const auto clearance = [&](std::size_t i) {
    const double r = scan.ranges[i];
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double x = r * std::cos(angle);
    const double y = r * std::sin(angle);
    const double dx = std::max({ body.x_min - x, x - body.x_max, 0.0 });
    const double dy = std::max({ body.y_min - y, y - body.y_max, 0.0 });
    return std::hypot(dx, dy);
  };
  // The closest return first, then only the beams that can beat it: no point of the body is
  // farther than `reach` from the scanner, so a return at range r is at least r - reach from the
  // body (a scan beside a wall computes a few dozen beams' cos and sin instead of all of them).
  std::size_t closest = scan.size;
  for (std::size_t i = 0; i < scan.size; ++i)
  {
    if (isReturn(scan.ranges[i], scan.range_min, scan.range_max) &&
        (closest == scan.size || scan.ranges[i] < scan.ranges[closest]))
    {
      closest = i;
    }
  }
  if (closest == scan.size)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double reach = std::max({ std::hypot(body.x_min, body.y_min), std::hypot(body.x_min, body.y_max),
                                  std::hypot(body.x_max, body.y_min), std::hypot(body.x_max, body.y_max) });
  double best = clearance(closest);
  for (std::size_t i = 0; i < scan.size; ++i)
  {
    if (isReturn(scan.ranges[i], scan.range_min, scan.range_max) && scan.ranges[i] - reach < best)
    {
      best = std::min(best, clearance(i));
    }
  }
  return best;
}

Vec2 nearestOnWallSegment(const std::vector<Vec2>& pts, bool* is_end)
{
  double cx = 0.0;
  double cy = 0.0;
  for (const Vec2& p : pts)
  {
    cx += p.x;
    cy += p.y;
  }
  cx /= static_cast<double>(pts.size());
  cy /= static_cast<double>(pts.size());
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (const Vec2& p : pts)
  {
    sxx += (p.x - cx) * (p.x - cx);
    syy += (p.y - cy) * (p.y - cy);
    sxy += (p.x - cx) * (p.y - cy);
  }
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double ux = std::cos(theta);
  const double uy = std::sin(theta);
  double t_min = 0.0;
  double t_max = 0.0;
  for (const Vec2& p : pts)
  {
    const double t = (p.x - cx) * ux + (p.y - cy) * uy;
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
  }
  const double t_foot = -(cx * ux + cy * uy);
  const double t = std::clamp(t_foot, t_min, t_max);
  *is_end = t != t_foot;
  return Vec2{ cx + t * ux, cy + t * uy };
}

NearestWall nearestWall(const ScanView& scan, const Sector& sector, double max_range, double fit_radius,
                        std::size_t min_points)
{
  // Called on every scan by a state space with a bearing: the buffers are kept between calls.
  thread_local std::vector<Vec2> returns;
  thread_local std::vector<Vec2> segment;
  returns.clear();
  segment.clear();
  std::size_t nearest = 0;
  double nearest_range = std::numeric_limits<double>::infinity();
  for (const std::uint32_t i : sectorBeamIndices(scan, sector))
  {
    const float r = scan.ranges[i];
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    if (!isReturn(r, scan.range_min, scan.range_max) || r > max_range)
    {
      continue;
    }
    if (r < nearest_range)
    {
      nearest_range = r;
      nearest = returns.size();
    }
    returns.push_back(Vec2{ r * std::cos(a), r * std::sin(a) });
  }
  NearestWall wall;
  if (returns.size() < min_points || returns.empty())
  {
    return wall;
  }
  wall.found = true;
  wall.nearest_range = nearest_range;
  const Vec2 p0 = returns[nearest];
  for (const Vec2& p : returns)
  {
    if (std::hypot(p.x - p0.x, p.y - p0.y) <= fit_radius)
    {
      segment.push_back(p);
    }
  }
  wall.point = segment.size() >= kMinSegmentPoints ? nearestOnWallSegment(segment, &wall.is_end) : p0;
  return wall;
}

}  // namespace wallfollow_rl

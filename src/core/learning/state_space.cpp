#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/pose2d.hpp"

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
const std::array<const char*, kRightBins> kRightNames = { "close", "tilted_close", "good", "tilted_far", "far" };
const std::array<const char*, kFrontBins> kFrontNames = { "close", "medium", "far" };
const std::array<const char*, 2> kCloseFar = { "close", "far" };
const std::array<const char*, 3> kHeadingNames = { "away", "parallel", "toward" };
constexpr double kPi = 3.14159265358979323846;

// Bins are closed above (paper: close = [0, 0.35], tilted close = (0.35, 0.45], ...), so the bin
// is the number of bounds the value exceeds.
template <typename Bounds>
int binOf(double d, const Bounds& bounds)
{
  int b = 0;
  for (double bound : bounds)
  {
    if (d > bound)
    {
      ++b;
    }
  }
  return b;
}

template <typename Bounds>
void checkBounds(const Bounds& bounds, const char* name, bool positive = true)
{
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    if (!std::isfinite(bounds[i]) || (positive && !(bounds[i] > 0.0)) || (i > 0 && !(bounds[i] > bounds[i - 1])))
    {
      throw std::invalid_argument(std::string("state bounds '") + name + "' must be " +
                                  (positive ? "positive and " : "finite and ") + "strictly increasing");
    }
  }
}

void checkPrevious(int action)
{
  if (action < 0 || action >= kNumActions)
  {
    throw std::out_of_range("previous action " + std::to_string(action) + " is not in [0, " +
                            std::to_string(kNumActions) + ")");
  }
}

// "45-50": the bin's range in cm, for right bins other than the paper's five.
std::string rangeName(const std::vector<double>& bounds, int bin)
{
  char text[48];
  if (bin == 0)
  {
    std::snprintf(text, sizeof text, "0-%.0f", bounds[0] * 100.0);
  }
  else if (bin == static_cast<int>(bounds.size()))
  {
    std::snprintf(text, sizeof text, "%.0f+", bounds.back() * 100.0);
  }
  else
  {
    std::snprintf(text, sizeof text, "%.0f-%.0f", bounds[static_cast<std::size_t>(bin) - 1] * 100.0,
                  bounds[static_cast<std::size_t>(bin)] * 100.0);
  }
  return text;
}
}  // namespace

StateSpace::StateSpace(const StateConfig& config) : config_(config)
{
  if (config_.right_bounds.empty())
  {
    throw std::invalid_argument("state bounds 'right' need at least one bound");
  }
  checkBounds(config_.right_bounds, "right");
  checkBounds(config_.right_bounds_front_close, "right_front_close");
  for (double b : config_.right_bounds_front_close)
  {
    if (std::find(config_.right_bounds.begin(), config_.right_bounds.end(), b) == config_.right_bounds.end())
    {
      throw std::invalid_argument("state bounds 'right_front_close' must each be one of the right bounds; " +
                                  std::to_string(b) + " is not");
    }
  }
  checkBounds(config_.front_bounds, "front");
  checkBounds(std::array<double, 1>{ config_.diag_bound }, "diag");
  checkBounds(std::array<double, 1>{ config_.left_bound }, "left");
  checkBounds(config_.heading_bounds, "heading", false);
  if (hasHeading() && (!(config_.heading_max_range > 0.0) || config_.heading_min_points < 2))
  {
    throw std::invalid_argument("state heading needs heading_max_range > 0 and heading_min_points >= 2");
  }
  if (!(config_.front_width >= 0.0) || !std::isfinite(config_.front_width))
  {
    throw std::invalid_argument("state front_width must be finite and not negative");
  }
  if (!(config_.heading_fit_radius >= 0.0) || !std::isfinite(config_.heading_fit_radius))
  {
    throw std::invalid_argument("state heading_fit_radius must be finite and not negative");
  }
  num_states_ = rightBins() * kFrontBins * kDiagBins * kLeftBins * headingBins() * previousBins();
  labels_.reserve(static_cast<std::size_t>(num_states_));
  for (int s = 0; s < num_states_; ++s)
  {
    labels_.push_back(makeLabel(s));
  }
}

int StateSpace::previousBins() const
{
  return config_.previous_action ? kNumActions : 1;
}

std::vector<Sector> StateSpace::sectors() const
{
  std::vector<Sector> s = { config_.right, config_.front, config_.diag, config_.left };
  if (hasHeading())
  {
    s.push_back(config_.heading_sector);
  }
  return s;
}

SectorDistances StateSpace::distances(const ScanView& scan) const
{
  SectorDistances d;
  d.right = sectorMin(scan, config_.right);
  d.front = config_.front_width > 0.0 ? sectorMinInLane(scan, config_.front, 0.5 * config_.front_width)
                                      : sectorMin(scan, config_.front);
  d.diag = sectorMin(scan, config_.diag);
  d.left = sectorMin(scan, config_.left);
  if (hasHeading())
  {
    d.heading = config_.heading_fit_radius > 0.0
                    ? wallBearing(scan, config_.heading_sector, config_.heading_max_range, config_.heading_fit_radius,
                                  config_.heading_min_points)
                    : wallHeading(scan, config_.heading_sector, config_.heading_max_range, config_.heading_min_points);
  }
  return d;
}

StateComponents StateSpace::bin(const SectorDistances& d, int previous_action) const
{
  StateComponents c;
  if (config_.previous_action)
  {
    checkPrevious(previous_action);
    c.previous = previous_action;
  }
  c.right = binOf(d.right, config_.right_bounds);
  c.front = binOf(d.front, config_.front_bounds);
  c.diag = d.diag > config_.diag_bound ? 1 : 0;
  c.left = d.left > config_.left_bound ? 1 : 0;
  c.heading = hasHeading() ? binOf(d.heading, config_.heading_bounds) : 0;
  if (c.front == 0 && !config_.right_bounds_front_close.empty())
  {
    // The fine bin that starts where the coarse bin does.
    const int coarse = binOf(d.right, config_.right_bounds_front_close);
    c.right = coarse == 0 ? 0
                          : 1 + static_cast<int>(std::find(config_.right_bounds.begin(), config_.right_bounds.end(),
                                                           config_.right_bounds_front_close[coarse - 1]) -
                                                 config_.right_bounds.begin());
  }
  if (hasHeading() && c.front == 0 && !config_.heading_when_front_close)
  {
    c.heading = headingBins() / 2;
  }
  return c;
}

int StateSpace::index(const StateComponents& c) const
{
  return ((((c.right * kFrontBins + c.front) * kDiagBins + c.diag) * kLeftBins + c.left) * headingBins() + c.heading) *
             previousBins() +
         c.previous;
}

int StateSpace::withPrevious(int state, int previous_action) const
{
  StateComponents c = components(state);
  if (config_.previous_action)
  {
    checkPrevious(previous_action);
    c.previous = previous_action;
  }
  return index(c);
}

StateComponents StateSpace::components(int index) const
{
  if (index < 0 || index >= num_states_)
  {
    throw std::out_of_range("state index " + std::to_string(index) + " is not in [0, " + std::to_string(num_states_) +
                            ")");
  }
  StateComponents c;
  c.previous = index % previousBins();
  index /= previousBins();
  c.heading = index % headingBins();
  index /= headingBins();
  c.left = index % kLeftBins;
  index /= kLeftBins;
  c.diag = index % kDiagBins;
  index /= kDiagBins;
  c.front = index % kFrontBins;
  c.right = index / kFrontBins;
  return c;
}

std::string StateSpace::makeLabel(int index) const
{
  const StateComponents c = components(index);
  std::string label = "right=";
  label += rightBins() == kRightBins ? kRightNames[static_cast<std::size_t>(c.right)]
                                     : rangeName(config_.right_bounds, c.right);
  label += std::string(" front=") + kFrontNames[static_cast<std::size_t>(c.front)] +
           " diag=" + kCloseFar[static_cast<std::size_t>(c.diag)] +
           " left=" + kCloseFar[static_cast<std::size_t>(c.left)];
  if (hasHeading())
  {
    label += " heading=";
    label += headingBins() == 3 ? std::string(kHeadingNames[static_cast<std::size_t>(c.heading)])
                                : "h" + std::to_string(c.heading);
  }
  if (config_.previous_action)
  {
    label += " driving=" + actionName(c.previous);
  }
  return label;
}

std::string StateSpace::label(int index) const
{
  if (index < 0 || index >= num_states_)
  {
    components(index);  // throws the range error
  }
  return labels_[static_cast<std::size_t>(index)];
}

int StateSpace::fromLabel(const std::string& text) const
{
  for (int s = 0; s < num_states_; ++s)
  {
    if (labels_[static_cast<std::size_t>(s)] == text)
    {
      return s;
    }
  }
  return -1;
}

const StateSpace& paperStateSpace()
{
  static const StateSpace paper;
  return paper;
}

double wallHeading(const ScanView& scan, const Sector& sector, double max_range, int min_points)
{
  // Total least squares: the wall's direction is the principal axis of the returns' scatter.
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  int n = 0;
  // Over the sector's beams, in order (the sums are the full sweep's, bit for bit).
  for (const std::uint32_t i : sectorBeamIndices(scan, sector, DegreesOf::kDivided))
  {
    const float r = scan.ranges[i];
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    if (!isReturn(r, scan.range_min, scan.range_max) || r > max_range)
    {
      continue;
    }
    const double x = r * std::cos(a);
    const double y = r * std::sin(a);
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
    ++n;
  }
  if (n < min_points)
  {
    return 0.0;
  }
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  double deg = 0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / kPi;  // (-90, 90]
  if (deg <= -90.0)
  {
    deg += 180.0;
  }
  return deg;
}

double wallBearing(const ScanView& scan, const Sector& sector, double max_range, double fit_radius, int min_points)
{
  const NearestWall wall =
      nearestWall(scan, sector, max_range, fit_radius, static_cast<std::size_t>(std::max(min_points, 0)));
  if (!wall.found)
  {
    return 0.0;
  }
  return normalizeAngle(std::atan2(wall.point.y, wall.point.x) + kPi / 2.0) * 180.0 / kPi;
}

}  // namespace wallfollow_rl

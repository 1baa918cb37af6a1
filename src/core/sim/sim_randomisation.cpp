#include "wallfollow_rl/sim_randomisation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
constexpr std::uint64_t kConditionStream = 0x9FB21C651E98DF25ULL;

std::string checkRange(const std::optional<ValueRange>& r, const char* name, double lo, double hi, bool open_lo)
{
  if (!r)
  {
    return "";
  }
  const bool low_ok = open_lo ? r->min > lo : r->min >= lo;
  if (!(low_ok && r->max <= hi && r->min <= r->max))
  {
    std::ostringstream out;
    out << name << ": [" << r->min << ", " << r->max << "] must lie within " << (open_lo ? "(" : "[") << lo << ", "
        << hi << "] with min <= max";
    return out.str();
  }
  return "";
}

double draw(const std::optional<ValueRange>& r, double u, double fixed)
{
  return r ? r->min + (r->max - r->min) * u : fixed;
}
}  // namespace

ValueRange parseValueRange(const std::string& text, const std::string& what)
{
  std::string s = text;
  const std::size_t open = s.find_first_not_of(" \t");
  const std::size_t close = s.find_last_not_of(" \t");
  if (open != std::string::npos && s[open] == '[' && close != std::string::npos && s[close] == ']')
  {
    s = s.substr(open + 1, close - open - 1);
  }
  const std::size_t comma = s.find(',');
  ValueRange r;
  try
  {
    if (comma == std::string::npos || s.find(',', comma + 1) != std::string::npos)
    {
      throw std::invalid_argument("");
    }
    std::size_t used_a = 0;
    std::size_t used_b = 0;
    const std::string a = s.substr(0, comma);
    const std::string b = s.substr(comma + 1);
    r.min = std::stod(a, &used_a);
    r.max = std::stod(b, &used_b);
    if (a.find_first_not_of(" \t", used_a) != std::string::npos || b.find_first_not_of(" \t", used_b) != std::string::npos)
    {
      throw std::invalid_argument("");
    }
  }
  catch (const std::exception&)
  {
    throw std::invalid_argument(what + ": '" + text + "' is not a range MIN,MAX (or [MIN, MAX])");
  }
  if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.min > r.max)
  {
    throw std::invalid_argument(what + ": '" + text + "' needs finite MIN <= MAX");
  }
  return r;
}

std::string SimRandomisation::problem() const
{
  for (const std::string& p : { checkRange(latency, "latency", 0.0, kMaxLatency, false),
                                checkRange(dropout, "dropout", 0.0, 1.0, false),
                                checkRange(scan_rate, "scan_rate", 0.0, kMaxScanRate, true) })
  {
    if (!p.empty())
    {
      return p;
    }
  }
  if (accel_limits && !(*accel_limits >= 0.0 && *accel_limits <= 1.0))
  {
    std::ostringstream out;
    out << "accel_limits: the chance " << *accel_limits << " must lie within [0, 1]";
    return out.str();
  }
  return "";
}

void SimRandomisation::fillUnsetFrom(const SimRandomisation& other)
{
  if (!latency)
    latency = other.latency;
  if (!dropout)
    dropout = other.dropout;
  if (!scan_rate)
    scan_rate = other.scan_rate;
  if (!accel_limits)
    accel_limits = other.accel_limits;
}

std::string SimRandomisation::describe() const
{
  std::ostringstream out;
  const auto range = [&out](const char* name, const std::optional<ValueRange>& r, const char* unit) {
    if (r)
      out << (out.tellp() > 0 ? ", " : "") << name << " [" << r->min << ", " << r->max << "]" << unit;
  };
  range("latency", latency, " s");
  range("dropout", dropout, "");
  range("scan_rate", scan_rate, " Hz");
  if (accel_limits)
    out << (out.tellp() > 0 ? ", " : "") << "accel_limits " << *accel_limits;
  return out.tellp() > 0 ? out.str() : "off";
}

std::uint64_t conditionSeed(std::uint64_t sim_seed)
{
  return sim_seed + kConditionStream;
}

ConditionSampler::ConditionSampler(SimRandomisation randomisation, std::uint64_t sim_seed)
  : randomisation_(std::move(randomisation)), rng_(conditionSeed(sim_seed))
{
  const std::string problem = randomisation_.problem();
  if (!problem.empty())
  {
    throw std::invalid_argument("randomisation: " + problem);
  }
}

EpisodeConditions ConditionSampler::next(const EpisodeConditions& fixed)
{
  const SimRandomisation& r = randomisation_;
  const double u_latency = rng_.uniform();
  const double u_dropout = rng_.uniform();
  const double u_rate = rng_.uniform();
  const double u_accel = rng_.uniform();
  EpisodeConditions c = fixed;
  c.latency = draw(r.latency, u_latency, fixed.latency);
  c.dropout = draw(r.dropout, u_dropout, fixed.dropout);
  c.scan_rate = draw(r.scan_rate, u_rate, fixed.scan_rate);
  if (r.accel_limits)
  {
    c.accel_limits = u_accel < *r.accel_limits;
  }
  return c;
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/command_alignment.hpp"

#include <cmath>
#include <limits>

namespace wallfollow_rl
{
namespace
{
// Few intervals cannot tell shifts apart; a shift must beat the pairing by this factor to win.
constexpr std::size_t kMinIntervals = 10;
constexpr double kImprovement = 0.5;

double meanError(const std::vector<double>& t, const std::vector<double>& yaw, const std::vector<long>& index,
                 const std::vector<double>& w, const std::vector<bool>& usable, int shift, std::size_t* n)
{
  double sum = 0.0;
  *n = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
  {
    if (!usable[i] || index[i] < 0)
    {
      continue;
    }
    const long k = index[i] + shift;
    if (k < 0 || k >= static_cast<long>(w.size()))
    {
      continue;
    }
    const double dyaw = std::atan2(std::sin(yaw[i + 1] - yaw[i]), std::cos(yaw[i + 1] - yaw[i]));
    sum += std::fabs(w[static_cast<std::size_t>(k)] - dyaw / (t[i + 1] - t[i]));
    ++*n;
  }
  return *n > 0 ? sum / static_cast<double>(*n) : std::numeric_limits<double>::infinity();
}
}  // namespace

CommandAlignment alignCommands(const std::vector<double>& t, const std::vector<double>& yaw,
                               const std::vector<long>& index, const std::vector<double>& w,
                               const std::vector<bool>& usable, int max_shift)
{
  CommandAlignment a;
  if (t.size() != yaw.size() || t.size() != index.size() || usable.size() + 1 < t.size())
  {
    return a;
  }
  a.error_before = meanError(t, yaw, index, w, usable, 0, &a.intervals);
  a.error_after = a.error_before;
  if (a.intervals < kMinIntervals)
  {
    return a;
  }
  for (int s = -max_shift; s <= max_shift; ++s)
  {
    std::size_t n = 0;
    const double e = meanError(t, yaw, index, w, usable, s, &n);
    // Compare like with like: a shift must still cover most intervals.
    if (n >= kMinIntervals && 2 * n >= a.intervals && e < a.error_after)
    {
      a.error_after = e;
      a.shift = s;
    }
  }
  if (a.shift != 0 && !(a.error_after < kImprovement * a.error_before))
  {
    a.shift = 0;
    a.error_after = a.error_before;
  }
  return a;
}

}  // namespace wallfollow_rl

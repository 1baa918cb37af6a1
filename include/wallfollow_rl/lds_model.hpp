// LDS-01 laser distance sensor emulation: turns exact beam distances into readings with the
// sensor's range limits, its seeded Gaussian range noise and its way of reporting "no return".
//
// Noise: the datasheet gives the accuracy as ±15 mm for ranges under 0.5 m and ±5 % beyond. We
// read these as 3-sigma bounds (99.7 % of readings inside the quoted accuracy), i.e. sigma = 5 mm
// under 0.5 m and 1.67 % of the range beyond; `accuracy_sigmas` = 1 gives the harsher reading.
#pragma once

#include <cstdint>
#include <vector>

#include "wallfollow_rl/gaussian.hpp"

namespace wallfollow_rl
{

enum class NoReturn
{
  kZero,     // what the real hls_lfcd_lds_driver publishes
  kInfinity  // REP-117
};

struct LdsConfig
{
  double range_min = 0.12;  // m
  double range_max = 3.5;   // m
  bool noise = true;
  std::uint64_t seed = 1;
  double near_limit = 0.5;       // m: below it the accuracy is absolute, above it relative
  double near_accuracy = 0.015;  // m
  double far_accuracy_ratio = 0.05;
  double accuracy_sigmas = 3.0;  // how many sigmas the quoted accuracy spans
  NoReturn no_return = NoReturn::kZero;
  // Share of beams (0..1) that read no return whatever they hit, each beam drawn on every scan
  // from a generator of its own (seeded from `seed`), so dropouts leave the noise stream alone.
  double dropout = 0.0;
};

class LdsModel
{
public:
  explicit LdsModel(LdsConfig config);

  // Standard deviation (m) of the reading of a wall at `range` m.
  double sigma(double range) const;
  // Fills `readings` from exact distances (m, +inf for no hit); a noisy reading outside
  // [range_min, range_max], or a beam that drops out, becomes the no-return value.
  void measure(const std::vector<double>& distances, std::vector<float>& readings);
  float noReturnValue() const;
  void reseed(std::uint64_t seed);
  // Throws std::invalid_argument for a share outside [0, 1].
  void setDropout(double share);
  const LdsConfig& config() const
  {
    return config_;
  }

private:
  LdsConfig config_;
  Gaussian gauss_;
  Gaussian dropouts_;
};

}  // namespace wallfollow_rl

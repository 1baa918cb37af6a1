// Seeded standard normal numbers that are identical on every platform and standard library
// (std::normal_distribution is not specified bit for bit): SplitMix64 + xoshiro256** uniform bits,
// Marsaglia's polar method for the normal deviates.
#pragma once

#include <cmath>
#include <cstdint>

namespace wallfollow_rl
{

class Gaussian
{
public:
  explicit Gaussian(std::uint64_t seed = 1)
  {
    reseed(seed);
  }

  void reseed(std::uint64_t seed)
  {
    std::uint64_t x = seed;
    for (auto& s : state_)
    {
      x += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = x;
      z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
      s = z ^ (z >> 31U);
    }
    has_spare_ = false;
  }

  std::uint64_t bits()
  {
    const std::uint64_t result = rotl(state_[1] * 5U, 7) * 9U;
    const std::uint64_t t = state_[1] << 17U;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform()
  {
    return static_cast<double>(bits() >> 11U) * 0x1.0p-53;
  }

  double normal()
  {
    if (has_spare_)
    {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do
    {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k)
  {
    return (x << k) | (x >> (64 - k));
  }

  std::uint64_t state_[4] = { 0, 0, 0, 0 };
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace wallfollow_rl

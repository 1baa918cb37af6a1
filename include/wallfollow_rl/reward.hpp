// The paper's reward (the paper's section III.F; docs/design.md, "Reward"): r = r_ext(s') + r_int(a), every constant a parameter.
#pragma once

namespace wallfollow_rl
{

struct RewardConfig
{
  double desired_distance = 0.5;  // d_w (m), paper eq. 2
  double band = 0.1;              // |d - d_w| < band earns in_band_reward (m)
  double in_band_reward = 5.0;
  // Outside the band: -sine_amplitude * sin(pi * (d - sine_offset) / sine_divisor)
  //                   + front_weight * d_front   (paper eq. 16, x = d_right)
  double sine_amplitude = 5.0;
  double sine_offset = 0.5;  // m
  double sine_divisor = 6.0;
  double front_weight = 1.0;  // per m of d_front
  // false (the paper): the sine term as written, which for d < sine_offset is a reward (up to
  // +1.3 at the wall). true: -sine_amplitude * sin(pi * |d - sine_offset| / sine_divisor), so being
  // too close costs as much as being as far too far (an option; it did not help, docs/results.md).
  bool mirror_close = false;
  // false (the paper): in_band_reward anywhere in the band, so 0.41 m pays what 0.50 m pays.
  // true: in_band_reward * (1 - (|d - d_w| / band)^2) in the band, highest at d_w itself.
  bool graded = false;
  // Clearance (off at 0): when the right or front minimum is below `clearance` (m), a cost of
  // clearance_weight * (clearance - d) / clearance, so that running close to a wall costs before
  // the footprint touches it (a collision costs only once it happens).
  double clearance = 0.0;
  double clearance_weight = 0.0;
  // r_int = -hard_turn_weight * |omega| for the hard turns (|omega| = pi/2), paper eq. 17.
  double hard_turn_weight = 0.5;
  // Added on the step that ends in a collision. The paper is silent; -5 mirrors the size of its
  // other rewards and is the paper preset's value (the default preset uses -100).
  double collision_reward = -5.0;
};

class Reward
{
public:
  // Throws std::invalid_argument for a non-finite constant or a non-positive band or divisor.
  explicit Reward(const RewardConfig& config = RewardConfig());

  const RewardConfig& config() const
  {
    return config_;
  }

  double extrinsic(double d_right, double d_front) const;
  double intrinsic(int action) const;
  // Reward for taking `action` and arriving where the right/front minima are d_right/d_front.
  double operator()(int action, double d_right, double d_front, bool collision) const;

private:
  RewardConfig config_;
};

}  // namespace wallfollow_rl

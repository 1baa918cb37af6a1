// Domain randomisation: the simulator's sim-to-real conditions (scan rate, latency, acceleration
// limits, beam dropouts) drawn afresh at every reset from a seeded generator of their own, so that
// with it off nothing changes and with it on the same seed gives the same run (docs/real_robot.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "wallfollow_rl/gaussian.hpp"
#include "wallfollow_rl/sim_world.hpp"

namespace wallfollow_rl
{

// The simulator node's bound on ~scan_rate (Hz); the in-process simulator keeps to it too.
constexpr double kMaxScanRate = 1000.0;

struct ValueRange
{
  double min = 0.0;
  double max = 0.0;
};

// Parses "A,B" or "[A, B]" (finite, A <= B). Throws std::invalid_argument naming `what`.
ValueRange parseValueRange(const std::string& text, const std::string& what);

struct SimRandomisation
{
  std::optional<ValueRange> latency;    // s, within [0, kMaxLatency]
  std::optional<ValueRange> dropout;    // share of beams, within [0, 1]
  std::optional<ValueRange> scan_rate;  // Hz, within (0, 1000]
  std::optional<double> accel_limits;   // chance (0..1) that an episode has the acceleration limits

  bool any() const
  {
    return latency || dropout || scan_rate || accel_limits;
  }
  // "" when every range is within its limits; otherwise what is wrong, naming the field.
  std::string problem() const;
  // For logs, e.g. "latency [0, 0.15] s, accel_limits 0.5"; "off" when nothing is randomised.
  std::string describe() const;
  // Each condition this one leaves unset is drawn as `other` says (a preset's training.randomise
  // under what a command line or a node's parameters set themselves).
  void fillUnsetFrom(const SimRandomisation& other);
};

// What one episode runs with.
struct EpisodeConditions
{
  double scan_rate = 10.0;  // Hz: one scan and one control period per 1/scan_rate s
  double latency = 0.0;     // s
  bool accel_limits = false;
  double dropout = 0.0;  // share of beams

  // The simulator's conditions with `substeps` physics substeps per control period.
  SimConditions sim(int substeps) const
  {
    return { 1.0 / scan_rate / substeps, latency, accel_limits, dropout };
  }
};

// Conditions held for a whole run, training and judging alike (a preset's training.conditions,
// train_fast's --latency, --accel-limits, --dropout and --scan-rate, the nodes' parameters): each
// one unset is the simulator's default (EpisodeConditions).
struct FixedConditions
{
  std::optional<double> latency;     // s, within [0, kMaxLatency]
  std::optional<bool> accel_limits;
  std::optional<double> dropout;     // share of beams, within [0, 1]
  std::optional<double> scan_rate;   // Hz, within (0, 1000]

  bool any() const
  {
    return latency || accel_limits || dropout || scan_rate;
  }
  // `draws` without the conditions held here: a held condition is not drawn.
  SimRandomisation undrawn(SimRandomisation draws) const
  {
    if (latency)
      draws.latency.reset();
    if (dropout)
      draws.dropout.reset();
    if (scan_rate)
      draws.scan_rate.reset();
    if (accel_limits)
      draws.accel_limits.reset();
    return draws;
  }
  // `base` with each condition set here.
  EpisodeConditions over(EpisodeConditions base = EpisodeConditions()) const
  {
    base.latency = latency.value_or(base.latency);
    base.accel_limits = accel_limits.value_or(base.accel_limits);
    base.dropout = dropout.value_or(base.dropout);
    base.scan_rate = scan_rate.value_or(base.scan_rate);
    return base;
  }
};

class ConditionSampler
{
public:
  // Seeded with conditionSeed(sim_seed). Throws std::invalid_argument for a randomisation with a
  // problem().
  ConditionSampler(SimRandomisation randomisation, std::uint64_t sim_seed);

  bool active() const
  {
    return randomisation_.any();
  }
  // `fixed` with each randomised value drawn (uniform in its range; the limits on with their
  // chance). Every call draws the same four numbers, whichever are randomised.
  EpisodeConditions next(const EpisodeConditions& fixed);

private:
  SimRandomisation randomisation_;
  Gaussian rng_;
};

// The generator's seed: the simulator's moved by a constant (starts use the seed, the scan seed + 1).
std::uint64_t conditionSeed(std::uint64_t sim_seed);

}  // namespace wallfollow_rl

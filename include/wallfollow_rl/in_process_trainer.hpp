// Training and greedy evaluation with the simulator core and the agent in one process, no ROS.
// It reproduces the lockstep protocol of the ROS pipeline step for step (a scan at start-up, a
// reset that advances the clock one period and scans, a command per scan, collisions counted on
// the scan after them), so for the same seeds it makes the same table as
// `train.launch lockstep:=true` -- only without the message passing, so about two orders of
// magnitude faster. Used by the experiment runner and the benchmarks.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/sim_randomisation.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/start_selector.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// The simulator node's default physics_substeps, which the in-process simulator always uses.
constexpr int kInProcessSubsteps = 10;

// Throws std::invalid_argument naming `what` when one period at `scan_rate` Hz is not shorter than
// the episode's time limit or stuck time: no episode would take a step.
void checkScanPeriod(double scan_rate, const EpisodeConfig& episode, const std::string& what);

struct InProcessConfig
{
  double scan_rate = 10.0;  // Hz: one decision per scan, the simulator's control period
  SimConfig sim;            // as the simulator node builds it (seed, noise, limits, latency)
  // Drawn at every reset (episode or controller run) as the simulator node draws them at its reset
  // service; off by default.
  SimRandomisation randomise;
};

// What the simulator node runs with simulator seed `seed` (scan noise seeded with seed + 1, as the
// node does), scan noise on or off, one control period per scan at `scan_rate` Hz and the node's
// default 10 physics substeps per period.
InProcessConfig inProcessConfig(std::uint64_t seed, bool noise, double scan_rate = 10.0);

// The simulator node's sim-to-real parameters (docs/nodes.md) in `config`: latency (s), the Waffle
// Pi's acceleration limits on or off, the share of beams that drop out.
void setRealism(InProcessConfig& config, double latency, bool accel_limits, double dropout);

// The scan metadata a controller of the simulator with `config` sees over ROS, without ranges: the
// angles and limits rounded to float32 as sensor_msgs/LaserScan carries them, so that sectors
// select the same beams in-process as in the ROS pipeline.
ScanView scanLayoutOf(const SimConfig& config);

// What one greedy run from one start achieved.
struct GreedyRun
{
  std::string start;
  EpisodeSummary summary;
};

class InProcessTrainer
{
public:
  // `agent` is the learner (its strategy decides whether it learns); the world is copied into the
  // simulator. Throws std::invalid_argument for a scan rate outside (0, kMaxScanRate] Hz.
  InProcessTrainer(const World& world, const InProcessConfig& config, std::shared_ptr<Agent> agent);

  // Runs 1-based episodes [first, last] of a schedule of `total`, each from the start the selector
  // gives; `on_episode` (may be empty) sees each finished episode. Returns the steps taken.
  long train(int first, int last, int total, const StartSelector& starts,
             const std::function<void(const EpisodeSummary&)>& on_episode);

  // Sees every scan of an episode after the agent decided on it (for trajectories and tests).
  using StepObserver = std::function<void(const SimWorld& sim, const StepResult& result)>;

  // One episode from the named start with the agent as it is (greedy if it does not learn).
  const EpisodeSummary& runEpisode(const std::string& start, int episode, int total,
                                   const StepObserver& observer = StepObserver());

  // A controller other than the agent (the PD baseline): scan -> (linear, angular) command.
  using Controller = std::function<std::pair<double, double>(const ScanView& scan)>;
  using ControlObserver = std::function<void(const SimWorld& sim, const ScanView& scan, bool collided)>;
  // Drives `controller` from `start`, one command per scan as the agent is driven, until the first
  // collision or `seconds` of simulated time; the observer sees every scan. Returns true when it
  // ended on a collision.
  bool runController(const std::string& start, double seconds, const Controller& controller,
                     const ControlObserver& observer = ControlObserver());

  SimWorld& sim()
  {
    return *sim_;
  }
  Agent& agent()
  {
    return *agent_;
  }

private:
  ScanView takeScan();
  // Before a reset: the next conditions, when they are randomised.
  void drawConditions();

  InProcessConfig config_;
  double period_;
  ConditionSampler conditions_;
  std::unique_ptr<SimWorld> sim_;
  std::shared_ptr<Agent> agent_;
  std::vector<float> readings_;
  ScanView view_;
  std::vector<Sector> agent_sectors_;  // the agent's state sectors
  std::vector<Sector> paper_sectors_;  // what runController checks, as the PD follower node does
};

}  // namespace wallfollow_rl

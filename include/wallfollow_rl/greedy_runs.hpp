// Greedy runs in the in-process simulator, judged by the ROS evaluator's core: one start at a time
// in a fresh simulator (clock from 0, noise stream from its seed), as a fresh ROS evaluation run.
// train_fast --eval reports them; checkpoint selection (checkpoint_selection.hpp) scores with them.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/agent.hpp"
#include "wallfollow_rl/evaluation.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// What one start achieved.
struct StartOutcome
{
  std::string world;
  std::string start;
  bool collision = false;
  EvaluationMetrics metrics;
};

// Drives `controller` from `start` of `world` for `seconds` of simulated time or up to the first
// collision, in a fresh simulator with `config`. The samples are the ROS evaluator's: one per scan,
// from the pose before the scan's command, d_right the minimum of the paper's right sector.
// `observer` (may be empty) sees every scan after the sample was taken. `agent` only has to exist
// (the trainer holds one); the controller decides, a fresh copy of it at every start (a controller
// with memory, as greedyTableController's, starts afresh). Throws std::invalid_argument for an unknown start.
StartOutcome driveFromStart(const World& world, const std::string& start, const InProcessConfig& config,
                            const std::shared_ptr<Agent>& agent, double seconds,
                            const InProcessTrainer::Controller& controller,
                            const InProcessTrainer::ControlObserver& observer = InProcessTrainer::ControlObserver());

// The greedy policy of `agent`'s current table: the state of the scan, its best action, the
// agent's speed and turn rate for it (GreedyPolicy). The agent must outlive the controller.
InProcessTrainer::Controller greedyTableController(const Agent& agent);

// The PD baseline restricted to a table's actions: its turn rate snapped to the nearest of
// `actions`' five, at their linear speed. What a table with these actions could drive if its state
// saw what the PD sees: it separates what the action set allows from what the states do.
InProcessTrainer::Controller pdNearestActionController(const PdWallFollower& pd, const ActionConfig& actions);

// A greedy agent with `config`, its episodes ending only on a collision or after `seconds`.
std::shared_ptr<Agent> greedyAgent(AgentConfig config, double seconds);

// Feeds one greedy step to the evaluator's core (goals and laps are judged as the ROS evaluator
// judges them); a collision ends the step's interval.
void addGreedyStep(Evaluation& evaluation, const SimWorld& sim, const StepResult& step);

// Figures over many starts: shares and means over starts, as world_suite.py reports them.
struct SuiteFigures
{
  int starts = 0;
  int crash_free = 0;  // starts driven for the whole time without a collision
  double band = 0.0;   // mean over starts of the share of time in the band
  double error = 0.0;  // mean over starts of the mean |d - d_w|
  std::size_t laps = 0;

  double crashFreeShare() const
  {
    return starts > 0 ? static_cast<double>(crash_free) / starts : 0.0;
  }
};

SuiteFigures summarize(const std::vector<StartOutcome>& outcomes);

}  // namespace wallfollow_rl

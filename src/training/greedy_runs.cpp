#include "wallfollow_rl/greedy_runs.hpp"

#include <cmath>

#include "wallfollow_rl/greedy_policy.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "wallfollow_rl/world_evaluation.hpp"

namespace wallfollow_rl
{

std::shared_ptr<Agent> greedyAgent(AgentConfig config, double seconds)
{
  config.episode.time_limit = seconds;
  config.episode.stuck_time = seconds;
  return std::make_shared<Agent>(config, nullptr);
}

void addGreedyStep(Evaluation& evaluation, const SimWorld& sim, const StepResult& step)
{
  const Pose2D p = sim.pose();
  EvaluationSample sample;
  sample.t = sim.time();
  sample.x = p.x;
  sample.y = p.y;
  sample.yaw = p.yaw;
  sample.d_right = step.has_record ? step.record.d_right : 0.0;
  evaluation.addSample(sample);
  if (step.end == EndReason::kCollision)
    evaluation.addCollision(sample.t, p.x, p.y, "");
}

StartOutcome driveFromStart(const World& world, const std::string& start, const InProcessConfig& config,
                            const std::shared_ptr<Agent>& agent, double seconds,
                            const InProcessTrainer::Controller& controller,
                            const InProcessTrainer::ControlObserver& observer)
{
  // A fresh copy of the controller for every start: one with memory (the action being driven)
  // starts afresh.
  const InProcessTrainer::Controller fresh = controller;
  InProcessTrainer trainer(world, config, agent);
  Evaluation evaluation = evaluationOf(world);
  const Sector right = StateConfig().right;
  StartOutcome outcome;
  outcome.world = world.name;
  outcome.start = start;
  outcome.collision =
      trainer.runController(start, seconds, fresh, [&](const SimWorld& sim, const ScanView& scan, bool collided) {
        EvaluationSample sample;
        const Pose2D p = sim.pose();
        sample.t = sim.time();
        sample.x = p.x;
        sample.y = p.y;
        sample.yaw = p.yaw;
        sample.d_right = sectorMin(scan, right);
        evaluation.addSample(sample);
        if (collided)
          evaluation.addCollision(sample.t, p.x, p.y, "");
        if (observer)
          observer(sim, scan, collided);
      });
  outcome.metrics = evaluation.metrics();
  return outcome;
}

InProcessTrainer::Controller greedyTableController(const Agent& agent)
{
  // A copy per start (driveFromStart copies it): each begins with "straight" being driven.
  return [&agent, policy = GreedyPolicy(agent.stateSpace(), agent.table())](const ScanView& scan) mutable {
    const int action = policy.act(scan);
    return std::make_pair(agent.config().action.linear_speed,
                          agent.config().action.angular[static_cast<std::size_t>(action)]);
  };
}

InProcessTrainer::Controller pdNearestActionController(const PdWallFollower& pd, const ActionConfig& actions)
{
  return [&pd, actions](const ScanView& scan) {
    const double w = pd.compute(scan).w;
    std::size_t best = 0;
    for (std::size_t a = 1; a < actions.angular.size(); ++a)
    {
      if (std::abs(actions.angular[a] - w) < std::abs(actions.angular[best] - w))
        best = a;
    }
    return std::make_pair(actions.linear_speed, actions.angular[best]);
  };
}

SuiteFigures summarize(const std::vector<StartOutcome>& outcomes)
{
  SuiteFigures f;
  for (const StartOutcome& o : outcomes)
  {
    ++f.starts;
    f.crash_free += o.collision ? 0 : 1;
    f.band += o.metrics.band_share;
    f.error += o.metrics.mean_abs_error;
    f.laps += o.metrics.laps_before_collision;
  }
  if (f.starts > 0)
  {
    f.band /= f.starts;
    f.error /= f.starts;
  }
  return f;
}

}  // namespace wallfollow_rl

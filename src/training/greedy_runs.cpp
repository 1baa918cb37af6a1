#include "wallfollow_rl/greedy_runs.hpp"

#include "wallfollow_rl/exploration.hpp"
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
  InProcessTrainer trainer(world, config, agent);
  Evaluation evaluation = evaluationOf(world);
  const Sector right = StateConfig().right;
  StartOutcome outcome;
  outcome.world = world.name;
  outcome.start = start;
  outcome.collision =
      trainer.runController(start, seconds, controller, [&](const SimWorld& sim, const ScanView& scan, bool collided) {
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
  return [&agent](const ScanView& scan) {
    const int action = greedyAction(agent.table().row(agent.stateSpace().stateOf(scan)));
    return std::make_pair(agent.config().action.linear_speed,
                          agent.config().action.angular[static_cast<std::size_t>(action)]);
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

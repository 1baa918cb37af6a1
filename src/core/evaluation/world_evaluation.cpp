#include "wallfollow_rl/world_evaluation.hpp"

#include <stdexcept>

namespace wallfollow_rl
{

EvaluationRegion evaluationRegionOf(const World& world, const std::string& name)
{
  const Region* r = world.findRegion(name);
  if (!r)
  {
    throw std::invalid_argument("world '" + world.name + "' has no region '" + name + "'");
  }
  const Region copy = *r;
  return EvaluationRegion{ name, [copy](double x, double y) { return copy.contains(x, y); } };
}

std::optional<EvaluationTask> evaluationTaskOf(const World& world)
{
  if (!world.task)
  {
    return std::nullopt;
  }
  return EvaluationTask{ world.task->behaviour, evaluationRegionOf(world, world.task->goal), world.task->time_limit };
}

std::vector<EvaluationRegion> lapCheckpointsOf(const World& world)
{
  std::vector<EvaluationRegion> lap;
  for (const std::string& name : world.lap)
  {
    lap.push_back(evaluationRegionOf(world, name));
  }
  return lap;
}

Evaluation evaluationOf(const World& world, const EvaluationConfig& config)
{
  Evaluation evaluation(config);
  if (const std::optional<EvaluationTask> task = evaluationTaskOf(world))
  {
    evaluation.setTask(*task);
  }
  const std::vector<EvaluationRegion> lap = lapCheckpointsOf(world);
  if (!lap.empty())
  {
    evaluation.setLap(lap);
  }
  return evaluation;
}

}  // namespace wallfollow_rl

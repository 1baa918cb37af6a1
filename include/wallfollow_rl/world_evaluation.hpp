// The evaluation's regions taken from a loaded world (evaluation.hpp takes regions as predicates so
// that it does not depend on the world loader; this is the one bridge between the two, used by the
// ROS evaluator and by train_fast, so both judge goals and laps by the same code).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wallfollow_rl/evaluation.hpp"
#include "wallfollow_rl/world.hpp"

namespace wallfollow_rl
{

// The named region of `world` as a predicate (it holds its own copy of the polygon). Throws
// std::invalid_argument when the world has no region of that name.
EvaluationRegion evaluationRegionOf(const World& world, const std::string& name);

// The world's behaviour task (goal region and time limit), if it has one.
std::optional<EvaluationTask> evaluationTaskOf(const World& world);

// The world's lap checkpoints in visiting order (empty when it has no lap).
std::vector<EvaluationRegion> lapCheckpointsOf(const World& world);

// An evaluation with the world's task and lap set.
Evaluation evaluationOf(const World& world, const EvaluationConfig& config = EvaluationConfig());

}  // namespace wallfollow_rl

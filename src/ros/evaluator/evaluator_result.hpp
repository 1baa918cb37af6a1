// The evaluator's result: evaluation.yaml, the latched ~result that names it, and the summary on
// stdout.
#pragma once

#include <ros/ros.h>

#include <string>

#include "wallfollow_rl/evaluation.hpp"
#include "wallfollow_rl/evaluation_report.hpp"

namespace wallfollow_rl
{

// Writes <out_dir>/evaluation.yaml, publishes its path on `result_pub` and prints the summary.
// Returns 0, or 1 when evaluation.yaml could not be written.
int publishEvaluationResult(const std::string& out_dir, const ReportContext& context, const StopConditions& stop,
                            const EvaluationMetrics& metrics, const MessageCounts& counts,
                            const ros::Publisher& result_pub);

}  // namespace wallfollow_rl

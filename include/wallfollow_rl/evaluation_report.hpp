// Output of an evaluation: evaluation.yaml (what was evaluated + every metric), trajectory.csv rows
// and a readable summary. ROS-free so that the formats are tested without a master.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "wallfollow_rl/evaluation.hpp"

namespace wallfollow_rl
{

// Ordered key/value pairs describing the run (world, controller, seed, ...), written as strings
// unless they parse as numbers or booleans.
using ReportContext = std::vector<std::pair<std::string, std::string>>;

// Messages of the evaluated span: with nothing dropped, scans == ground_truth == samples,
// cmd_vel == samples - uncommanded, and scan_gaps == pose_mismatch == 0.
struct MessageCounts
{
  std::size_t scans = 0;         // stamped in [start, end]
  std::size_t ground_truth = 0;  // stamped in [start, end]
  std::size_t cmd_vel = 0;       // paired with a sample
  std::size_t collisions = 0;
  std::size_t samples = 0;          // scans turned into evaluation samples
  std::size_t scan_gaps = 0;        // consecutive scans further apart than 1.5 periods
  std::size_t uncommanded = 0;      // samples without a command of their own (reset, lost message)
  std::size_t pose_mismatch = 0;    // samples without a ground-truth pose of the scan's own stamp
  std::size_t duplicate_scans = 0;  // scans repeating the previous stamp (ignored)
  long command_shift = 0;           // commands re-paired by this many places (see command_alignment.hpp)
  double command_error = 0.0;       // mean |w_command - w_ground_truth| after that (rad/s)
};

// Box [min, max] and polygon (any simple polygon, even-odd rule) regions.
EvaluationRegion boxRegion(const std::string& name, double min_x, double min_y, double max_x, double max_y);
EvaluationRegion polygonRegion(const std::string& name, const std::vector<std::pair<double, double>>& vertices);

// evaluation.yaml, written atomically (temp file + rename). Throws std::runtime_error naming the
// file when it cannot be written.
void writeEvaluationYaml(const std::string& path, const ReportContext& context, const StopConditions& stop,
                         const EvaluationMetrics& metrics, const MessageCounts& counts);

// trajectory.csv
const char* trajectoryCsvHeader();  // "t,x,y,yaw,d_right,v,w,collision"
void writeTrajectoryRow(std::ostream& out, const EvaluationSample& sample, bool collision);

// A few aligned lines for a terminal.
std::string formatSummary(const ReportContext& context, const EvaluationMetrics& metrics, const MessageCounts& counts);

}  // namespace wallfollow_rl

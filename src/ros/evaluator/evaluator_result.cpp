// The evaluator's result (evaluator_result.hpp).
#include "evaluator_result.hpp"

#include <std_msgs/String.h>

#include <iostream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
constexpr char kName[] = "evaluator";
}  // namespace

int publishEvaluationResult(const std::string& out_dir, const ReportContext& context, const StopConditions& stop,
                            const EvaluationMetrics& metrics, const MessageCounts& counts,
                            const ros::Publisher& result_pub)
{
  int code = 0;
  try
  {
    writeEvaluationYaml(out_dir + "/evaluation.yaml", context, stop, metrics, counts);
  }
  catch (const std::runtime_error& e)
  {
    ROS_ERROR_STREAM_NAMED(kName, e.what());
    code = 1;
  }
  if (counts.scan_gaps > 0 || counts.uncommanded > 0 || counts.pose_mismatch > 0)
  {
    ROS_WARN_STREAM_NAMED(kName, counts.scan_gaps << " scan gaps, " << counts.uncommanded << " samples without a "
                                                  << "command, " << counts.pose_mismatch
                                                  << " without a pose of their own");
  }
  std_msgs::String done;
  done.data = out_dir + "/evaluation.yaml";
  result_pub.publish(done);
  std::cout << formatSummary(context, metrics, counts) << "  results               " << out_dir << "/evaluation.yaml\n"
            << std::flush;
  return code;
}

}  // namespace wallfollow_rl

// ROS adapter of the evaluator: listens to scan, ground_truth, cmd_vel and collision, turns them
// into time-ordered evaluation samples, and writes evaluation.yaml, trajectory.csv and a summary
// when a stop condition holds (then the node exits, so `required="true"` ends a launch).
#pragma once

#include <ros/ros.h>

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wallfollow_rl/evaluation.hpp"
#include "wallfollow_rl/evaluation_report.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/sample_pairing.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

class EvaluatorStreams;
class EvaluatorSimulator;

// The node's parameters, world and result; its inputs are EvaluatorStreams', its hold on the
// simulator EvaluatorSimulator's (src/ros/evaluator).
class EvaluatorRos
{
public:
  EvaluatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~EvaluatorRos();

  // Reads and checks parameters, loads the world's task and lap, opens the outputs, subscribes.
  // False (after one clear error) on bad configuration.
  bool init();
  // Spins until a stop condition, a stall or shutdown; writes the outputs. Exit code for main().
  int run();

private:
  bool readParameters();
  bool loadWorld(const std::string& path);
  // Places the robot at reset_start_; the evaluation counts from the reset's stamp.
  bool resetRobot();
  std::unique_ptr<Evaluation> makeEvaluation() const;
  int finish(const std::string& why);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Publisher result_pub_;  // latched ~result: the path of evaluation.yaml once written

  EvaluationConfig config_;
  std::optional<EvaluationTask> task_;
  std::vector<EvaluationRegion> lap_;
  std::unique_ptr<SamplePairing> pairing_;
  std::unique_ptr<EvaluatorStreams> streams_;  // feeds pairing_
  std::unique_ptr<EvaluatorSimulator> simulator_;
  ReportContext context_;
  std::string out_dir_;
  std::ofstream trajectory_;

  bool lockstep_ = true;
  bool reset_ = true;                  // place the robot at reset_start_ before evaluating
  std::string reset_start_;            // "" with a world: its task's start, else its first start
  double scan_period_ = 0.1;           // s, for counting gaps
  double wait_timeout_ = 60.0;         // wall s for the topics to appear
  double stall_timeout_ = 30.0;        // wall s without a scan before giving up
  bool exit_when_done_ = true;         // false: stay up (for tests) until shutdown
  double late_collision_grace_ = 0.5;  // wall s to wait for trailing collision messages
  MasterWatch master_watch_{ "evaluator" };
  PrivateParams private_params_{ pnh_ };
};

}  // namespace wallfollow_rl

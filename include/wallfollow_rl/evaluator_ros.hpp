// ROS adapter of the evaluator: listens to scan, ground_truth, cmd_vel and collision, turns them
// into time-ordered evaluation samples, and writes evaluation.yaml, trajectory.csv and a summary
// when a stop condition holds (then the node exits, so `required="true"` ends a launch).
#pragma once

#include <ros/ros.h>

#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/evaluation.hpp"
#include "wallfollow_rl/evaluation_report.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/sample_pairing.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{

class EvaluatorRos
{
public:
  EvaluatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

  // Reads and checks parameters, loads the world's task and lap, opens the outputs, subscribes.
  // False (after one clear error) on bad configuration.
  bool init();
  // Spins until a stop condition, a stall or shutdown; writes the outputs. Exit code for main().
  int run();

private:
  static constexpr double kStampTolerance = SamplePairing::kStampTolerance;

  bool readParameters();
  bool loadWorld(const std::string& path);
  bool waitForTopics();
  bool resetRobot();
  // Pauses the simulator and waits until the controller has answered its last scan, so that no
  // command is in flight when the reset comes (it would be applied to the reset's scan).
  bool pauseAndSettle(ros::ServiceClient* resume);

  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void groundTruthCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void cmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void collisionCallback(const wallfollow_rl::Collision::ConstPtr& msg);

  // pairing_->assemble, with a warning when it dropped scans out of order.
  void assemble(bool flush);
  // True for messages stamped inside the evaluation (after its start, before it is done).
  bool counting(double stamp) const;
  std::unique_ptr<Evaluation> makeEvaluation() const;
  // Lockstep: re-pairs samples and commands when the ground truth shows a shifted pairing.
  void checkCommandAlignment();
  void countMessages(double end_time);
  void writeTrajectory();
  int finish(const std::string& why);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::Subscriber scan_sub_;
  ros::Subscriber ground_truth_sub_;
  ros::Subscriber cmd_sub_;
  ros::Subscriber collision_sub_;
  ros::Publisher result_pub_;  // latched ~result: the path of evaluation.yaml once written

  EvaluationConfig config_;
  std::optional<EvaluationTask> task_;
  std::vector<EvaluationRegion> lap_;
  std::unique_ptr<SamplePairing> pairing_;
  ReportContext context_;
  MessageCounts counts_;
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

  double start_stamp_ = 0.0;  // messages stamped earlier belong to before the evaluation
  bool started_ = false;
  bool settled_ = false;                     // the reset came with the simulator paused and the controller quiet
  std::vector<double> scan_stamps_;          // of every scan and ground truth inside the evaluation,
  std::vector<double> ground_truth_stamps_;  // to count them over the evaluated span at the end
  std::size_t cmds_received_ = 0;            // all, also before the evaluation
  double last_scan_stamp_ = -1.0;
  double newest_scan_stamp_ = -1.0;  // of any scan, also before the evaluation
  std::string clock_went_back_;      // set when a scan is older than the newest: the run ends
  MasterWatch master_watch_{ "evaluator" };
  PrivateParams private_params_{ pnh_ };
  ros::WallTime last_scan_wall_;
};

}  // namespace wallfollow_rl

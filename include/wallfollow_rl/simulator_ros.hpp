// ROS adapter of SimWorld: reads the node's parameters once, owns /clock, publishes scan, odom,
// ground_truth, tf, collision and markers, serves reset/pause/resume, and runs either in real time
// (any real-time factor) or in lockstep with the controller (protocol in notes: scan, then wait
// for the next cmd_vel, then advance one period).
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>

#include <csignal>
#include <memory>
#include <mutex>
#include <string>

#include <geometry_msgs/Twist.h>

#include "wallfollow_rl/loop_pass.hpp"
#include "wallfollow_rl/private_params.hpp"
#include "wallfollow_rl/wall_log.hpp"
#include "wallfollow_rl/Reset.h"
#include "wallfollow_rl/record_ledger.hpp"
#include "wallfollow_rl/sim_randomisation.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/turtlebot3_models.hpp"

namespace wallfollow_rl
{

struct SimulatorParams
{
  std::string world = "paper";  // a bare name in worlds_dir, or a path
  std::string worlds_dir;       // where bare names are looked up (the launch file sets it)
  std::string launch_dir;       // relative world paths are taken from here (the user's cwd)
  std::string start;            // initial start; "" = the world's first
  std::string model = kDefaultTurtleBot3Model;  // the TurtleBot3 simulated: burger | waffle_pi
  bool lockstep = false;
  double scan_rate = 10.0;        // Hz: one scan and one control period per 1/scan_rate s
  double real_time_factor = 1.0;  // real-time mode only; 0 = as fast as possible
  int physics_substeps = 10;      // ODE steps per control period
  bool noise = true;
  int seed = 1;                      // random starts, odometry noise; the scan noise uses seed + 1
  std::string no_return = "zero";    // "zero" (the real driver) | "inf" (REP-117)
  double cmd_timeout = 0.5;          // s of simulated time
  double lockstep_warn_after = 5.0;  // s of wall time without cmd_vel before a warning
  double odom_noise_linear = 0.0;
  double odom_noise_angular = 0.0;
  // Sim-to-real (docs/real_robot.md); the defaults are the ideal robot.
  double latency = 0.0;       // s from a cmd_vel's arrival until the wheels act on it
  bool accel_limits = false;  // the Waffle Pi's acceleration limits
  double dropout = 0.0;       // share of beams that read no return
  // Drawn at every reset (randomise_latency, randomise_dropout, randomise_scan_rate: "MIN,MAX";
  // randomise_accel_limits: the chance of the limits); nothing set: off.
  SimRandomisation randomise;
  bool publish_tf = true;
  bool publish_map_tf = true;     // map -> odom, so RViz can show the walls with the robot
  std::string frame_prefix;       // prepended to every frame id (several robots on one master)
  int trail_length = 2000;        // points
  double marker_rate = 10.0;      // Hz of wall time, for robot and trail markers
  double collision_lead = 0.002;  // s of wall time between a collision message and the next scan (lockstep)
  // Lockstep: Hz of wall time of /clock (0: every step). Every node on the master receives /clock,
  // and none of this package's reads it (they take time from the stamps), so one per step cost each
  // a message per step. Recording (record) publishes it every step: the bag's times come from it.
  double lockstep_clock_rate = 100.0;
  // Nodelets only (docs/nodes.md, "One thread"): the lockstep loop runs on the thread of this loop
  // group, in turn with the other members' loops; the services then run on a thread of their own.
  std::string loop_group;
  // A bag_recorder records the run: nothing is published before it listens, queues are unbounded,
  // and the node leaves only once the bag holds everything it published (docs/rosbag.md).
  bool record = false;
};

class SimulatorPublisher;

// The stepping loops (lockstep and real time), cmd_vel and the reset/pause/resume services; what
// goes out is SimulatorPublisher's (src/ros/simulator).
class SimulatorRos
{
public:
  SimulatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  ~SimulatorRos();
  // Reads and checks the parameters and loads the world; false (after one ROS_FATAL) on error.
  bool init();
  // Runs until shutdown or `stop`; returns the exit code (1: recording incomplete).
  int run(const volatile std::sig_atomic_t& stop);

  // run() in parts, for a loop driven from outside (a nodelet's loop group): begin() before the first
  // pass (false: stopped before the start), lockstepPass() until it returns kDone, then finish()
  // for the exit code.
  bool begin(const volatile std::sig_atomic_t& stop);
  LoopPass lockstepPass(ros::WallDuration wait);
  int finish();
  const SimulatorParams& params() const
  {
    return params_;
  }

private:
  void runRealTime();
  void advancePeriod();

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  // A service handler that runs under the state lock.
  template <class Request, class Response>
  boost::function<bool(Request&, Response&)> locked(bool (SimulatorRos::*handler)(Request&, Response&))
  {
    return [this, handler](Request& req, Response& res) {
      const std::lock_guard<std::mutex> lock(state_mutex_);
      return (this->*handler)(req, res);
    };
  }
  bool onReset(Reset::Request& req, Reset::Response& res);
  bool onPause(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  bool onResume(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  ros::CallbackQueue queue_;
  // With a loop group: the services' queue and thread, and the lock that keeps a service away
  // from the state while a lockstep pass uses it.
  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;
  std::mutex state_mutex_;
  SimulatorParams params_;
  std::string world_path_;
  std::unique_ptr<SimWorld> sim_;
  double period_ = 0.1;
  std::unique_ptr<ConditionSampler> conditions_;

  std::unique_ptr<SimulatorPublisher> out_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_;
  ros::ServiceServer pause_srv_;
  ros::ServiceServer resume_srv_;

  std::unique_ptr<RecordLedger> ledger_;
  const volatile std::sig_atomic_t* stop_ = nullptr;
  bool running() const
  {
    return nh_.ok() && !(stop_ && *stop_);
  }
  std::uint64_t steps_ = 0;  // control periods advanced (lockstep: one per command)
  bool paused_ = false;
  bool cmd_pending_ = false;  // lockstep: a cmd_vel arrived since the last scan
  geometry_msgs::Twist pending_cmd_;
  int substep_count_ = 0;             // real time: substeps since the last scan
  std::uint32_t cmd_publishers_ = 0;  // connected cmd_vel publishers seen by the lockstep loop
  WallThrottle nan_throttle_{ 2.0 };
  WallThrottle wait_throttle_{ 5.0 };
  // This wait for a command was reported to a connected controller's user once (no repeats: a
  // learner choosing its checkpoint keeps its connection and is silent for minutes).
  bool busy_wait_reported_ = false;
  // When a connected controller was last seen during such a wait: the "no cmd_vel" warning counts
  // from then, so a learner that ends after its selection is not warned about as it goes.
  ros::WallTime controller_seen_wall_;
  MasterWatch master_watch_{ "simulator" };
  PrivateParams private_params_{ pnh_ };
  WallThrottle clock_throttle_{ 0.01 };
};

}  // namespace wallfollow_rl

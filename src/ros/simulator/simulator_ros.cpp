#include "wallfollow_rl/simulator_ros.hpp"

#include "simulator_params.hpp"
#include "simulator_publisher.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wallfollow_rl
{
namespace
{
constexpr const char* kLog = "simulator";
// Longest a lockstep or real-time loop blocks in the callback queue before it looks again.
const ros::WallDuration kQueueWait(0.001);
}  // namespace

SimulatorRos::SimulatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh)
{
  nh_.setCallbackQueue(&queue_);
}

SimulatorRos::~SimulatorRos()
{
  // No service may run on its thread while the members it uses go.
  if (service_spinner_)
  {
    service_spinner_->stop();
  }
}

bool SimulatorRos::init()
{
  if (!readSimulatorParams(private_params_, pnh_, &params_))
  {
    return false;
  }
  const SimulatorParams& p = params_;
  world_path_ = resolveWorldPath(p.world, p.worlds_dir, p.launch_dir);
  World world;
  try
  {
    world = loadWorld(world_path_);
  }
  catch (const WorldError& e)
  {
    ROS_FATAL_STREAM_NAMED(kLog, "bad world file: " << e.what());
    return false;
  }
  period_ = 1.0 / p.scan_rate;
  SimConfig config;
  config.robot = findTurtleBot3Model(p.model)->robot;
  config.max_substep = period_ / p.physics_substeps;
  config.cmd_timeout = p.cmd_timeout;
  config.odom_noise_linear = p.odom_noise_linear;
  config.odom_noise_angular = p.odom_noise_angular;
  config.latency = p.latency;
  config.accel_limits = p.accel_limits;
  config.lds.dropout = p.dropout;
  config.seed = static_cast<std::uint64_t>(p.seed);
  config.lds.noise = p.noise;
  config.lds.seed = static_cast<std::uint64_t>(p.seed) + 1U;
  config.lds.no_return = p.no_return == "inf" ? NoReturn::kInfinity : NoReturn::kZero;
  try
  {
    sim_ = std::make_unique<SimWorld>(world, config);
    conditions_ = std::make_unique<ConditionSampler>(p.randomise, config.seed);
  }
  catch (const WorldError& e)
  {
    ROS_FATAL_STREAM_NAMED(kLog, "bad world file: " << e.what());
    return false;
  }
  if (!p.start.empty())
  {
    const Start* s = world.findStart(p.start);
    if (!s)
    {
      ROS_FATAL_STREAM_NAMED(kLog, "parameter " << pnh_.resolveName("start") << ": world " << world_path_
                                                << " has no start named '" << p.start << "'");
      return false;
    }
    sim_->reset(s->pose);
  }
  wait_throttle_ = WallThrottle(p.lockstep_warn_after);
  clock_throttle_ = WallThrottle(p.lockstep_clock_rate > 0.0 ? 1.0 / p.lockstep_clock_rate : 0.0);
  out_ = std::make_unique<SimulatorPublisher>(nh_, params_, *sim_, period_);
  out_->advertise();
  if (p.record)
  {
    ledger_ = std::make_unique<RecordLedger>(
        nh_, std::vector<std::string>{ "scan", "odom", "ground_truth", "/tf", "/tf_static", "collision",
                                       "world_markers", "robot_markers" });
  }
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimulatorRos::onCmdVel, this, ros::TransportHints().tcpNoDelay());
  // A controller in the same loop group calls reset from inside its pass, so the services cannot
  // wait for the group's thread: in a lockstep loop group they run on a thread of their own, under
  // the state lock the pass takes (elsewhere on the loop's queue, where the lock is never contended;
  // real time keeps its own thread even in a loop group).
  // The services are the node's own (~reset, ~pause, ~resume: simulator_services.hpp), on the
  // loop's queue like its topics.
  ros::NodeHandle service_nh(pnh_);
  service_nh.setCallbackQueue(nh_.getCallbackQueue());
  if (!p.loop_group.empty() && p.lockstep)
  {
    service_nh.setCallbackQueue(&service_queue_);
    service_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &service_queue_);
  }
  reset_srv_ = service_nh.advertiseService<Reset::Request, Reset::Response>("reset", locked(&SimulatorRos::onReset));
  pause_srv_ = service_nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "pause", locked(&SimulatorRos::onPause));
  resume_srv_ = service_nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "resume", locked(&SimulatorRos::onResume));
  if (service_spinner_)
  {
    service_spinner_->start();
  }

  ROS_INFO_STREAM_NAMED(
      kLog, "world " << world_path_ << " ('" << world.name << "', " << world.walls.size() << " walls, "
                     << world.circles.size() << " circles, " << world.starts.size() << " starts); TurtleBot3 "
                     << p.model << ", " << (p.lockstep ? "lockstep" : "real time") << ", scan_rate "
                     << p.scan_rate << " Hz, real_time_factor " << p.real_time_factor << ", physics_substeps "
                     << p.physics_substeps << ", seed " << p.seed << ", scan noise " << (p.noise ? "on" : "off")
                     << " (seed " << config.lds.seed << "), no_return " << p.no_return << ", cmd_timeout "
                     << p.cmd_timeout << " s, odom noise " << p.odom_noise_linear << "/" << p.odom_noise_angular
                     << ", latency " << p.latency << " s, accel_limits " << (p.accel_limits ? "on" : "off")
                     << ", dropout " << p.dropout << ", randomised per reset: " << p.randomise.describe()
                     << ", publish_tf " << p.publish_tf << ", trail_length " << p.trail_length
                     << (p.record ? ", recorded (waits for bag_recorder)" : ""));
  private_params_.warnUnknown(kLog);
  return true;
}

int SimulatorRos::run(const volatile std::sig_atomic_t& stop)
{
  if (!begin(stop))
  {
    return 0;
  }
  if (params_.lockstep)
  {
    while (lockstepPass(kQueueWait) != LoopPass::kDone)
    {
    }
  }
  else
  {
    runRealTime();
  }
  return finish();
}

bool SimulatorRos::begin(const volatile std::sig_atomic_t& stop)
{
  stop_ = &stop;
  if (ledger_ && !ledger_->waitUntilListening(stop))
  {
    return false;
  }
  const std::lock_guard<std::mutex> lock(state_mutex_);
  out_->publishWorldMarkers();
  out_->publishClock();
  out_->publishState();
  return true;
}

int SimulatorRos::finish()
{
  // Recording: leave only once the bag holds everything published (unbounded queues may still
  // hold some); the recorder's report says what is missing otherwise.
  constexpr double kRecordFinishTimeout = 8.0;  // wall s, below roslaunch's 15 s before SIGTERM
  if (ledger_ && !ledger_->finish(steps_, kRecordFinishTimeout))
  {
    return 1;
  }
  return 0;
}

LoopPass SimulatorRos::lockstepPass(ros::WallDuration wait)
{
  if (!running())
  {
    return LoopPass::kDone;
  }
  // The lock keeps the services' own thread away; without one they run inside callAvailable below,
  // on this thread, and take the lock themselves.
  std::unique_lock<std::mutex> lock(state_mutex_, std::defer_lock);
  if (service_spinner_)
  {
    lock.lock();
  }
  const bool queued = !queue_.isEmpty();
  queue_.callAvailable(queued ? ros::WallDuration(0) : wait);
  master_watch_.poll();
  cmd_publishers_ = std::min(cmd_publishers_, cmd_sub_.getNumPublishers());
  if (paused_)
  {
    WF_INFO_WALL_THROTTLE(30.0, kLog, "paused at t=" << sim_->time() << ": waiting for " << pnh_.resolveName("resume"));
    return queued ? LoopPass::kBusy : LoopPass::kIdle;
  }
  if (cmd_pending_)
  {
    cmd_pending_ = false;
    busy_wait_reported_ = false;
    sim_->setCommand(pending_cmd_.linear.x, pending_cmd_.angular.z, sim_->time());
    advancePeriod();
    ++steps_;
    return LoopPass::kBusy;
  }
  if (out_->clockNs() != sim_->timeNs())
  {
    // Stepping paused (no command yet): /clock catches up with the last scan.
    out_->publishClock();
  }
  else if (cmd_sub_.getNumPublishers() > cmd_publishers_)
  {
    // A controller that just connected may have answered the latched scan before its cmd_vel
    // connection existed; a second copy of the scan lets it answer again instead of stalling.
    cmd_publishers_ = cmd_sub_.getNumPublishers();
    out_->resendScan();
    ROS_DEBUG_STREAM_NAMED(kLog, "new cmd_vel publisher: scan of t=" << sim_->time() << " sent again");
    return LoopPass::kBusy;
  }
  else if ((ros::WallTime::now() - out_->lastScanWall()).toSec() >= params_.lockstep_warn_after &&
           cmd_sub_.getNumPublishers() > 0)
  {
    // A controller is connected and busy (a learner choosing its checkpoint): said once, not warned.
    controller_seen_wall_ = ros::WallTime::now();
    if (!busy_wait_reported_)
    {
      busy_wait_reported_ = true;
      ROS_INFO_STREAM_NAMED(kLog, "lockstep: waiting for the connected controller's cmd_vel on "
                                      << nh_.resolveName("cmd_vel") << " since the scan at t=" << sim_->time()
                                      << " s (said once a wait)");
    }
  }
  else if ((ros::WallTime::now() - std::max(out_->lastScanWall(), controller_seen_wall_)).toSec() >=
               params_.lockstep_warn_after &&
           wait_throttle_.ready())
  {
    ROS_WARN_STREAM_NAMED(kLog, "lockstep: no cmd_vel for "
                                    << std::lround((ros::WallTime::now() - out_->lastScanWall()).toSec())
                                    << " s since the scan at t=" << sim_->time() << " s; is a controller running on "
                                    << nh_.resolveName("cmd_vel") << "?");
  }
  return queued ? LoopPass::kBusy : LoopPass::kIdle;
}

void SimulatorRos::advancePeriod()
{
  sim_->step(period_);
  if (params_.record || clock_throttle_.ready())
  {
    out_->publishClock();
  }
  if (out_->publishCollisions() && params_.collision_lead > 0.0)
  {
    // Collision and scan travel on different connections; a head start makes the controller
    // (almost always) see the collision before the scan of the same instant, as the protocol
    // intends. Collisions are rare, so this costs nothing measurable.
    ros::WallDuration(params_.collision_lead).sleep();
  }
  out_->publishState();
}

void SimulatorRos::runRealTime()
{
  ros::WallTime next = ros::WallTime::now();
  while (running())
  {
    // Each pass: a reset may have drawn a new scan rate (randomise_scan_rate).
    const double tick = period_ / params_.physics_substeps;
    master_watch_.poll();
    if (params_.real_time_factor > 0.0)
    {
      next += ros::WallDuration(tick / params_.real_time_factor);
      ros::WallTime now = ros::WallTime::now();
      while (now < next && running())
      {
        queue_.callAvailable(std::min(kQueueWait, next - now));
        now = ros::WallTime::now();
      }
      if ((now - next).toSec() > 1.0)
      {
        next = now;  // fell behind (CPU busy): do not try to catch up in a burst
      }
    }
    else
    {
      queue_.callAvailable(ros::WallDuration(0));
    }
    if (paused_)
    {
      next = ros::WallTime::now();
      continue;
    }
    sim_->step(tick);
    out_->publishClock();
    out_->publishCollisions();
    if (++substep_count_ >= params_.physics_substeps)
    {
      substep_count_ = 0;
      ++steps_;
      out_->publishState();
    }
  }
}

void SimulatorRos::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg)
{
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z))
  {
    if (nan_throttle_.ready())
    {
      ROS_WARN_STREAM_NAMED(kLog, "ignoring cmd_vel with a non-finite value (linear.x "
                                      << msg->linear.x << ", angular.z " << msg->angular.z << ")");
    }
    return;
  }
  if (params_.lockstep)
  {
    pending_cmd_ = *msg;
    cmd_pending_ = true;
  }
  else
  {
    sim_->setCommand(msg->linear.x, msg->angular.z, sim_->time());
  }
}

bool SimulatorRos::onReset(Reset::Request& req, Reset::Response& res)
{
  const World& world = sim_->world();
  Pose2D pose;
  if (!req.start.empty())
  {
    const Start* s = world.findStart(req.start);
    if (!s)
    {
      std::ostringstream known;
      for (const Start& k : world.starts)
        known << (known.tellp() > 0 ? ", " : "") << k.name;
      res.success = false;
      res.message = "no start named '" + req.start + "' (known: " + known.str() + ")";
      return true;
    }
    pose = s->pose;
    res.start = s->name;
  }
  else if (req.random)
  {
    const Start& s = sim_->randomStart();
    pose = s.pose;
    res.start = s.name;
  }
  else
  {
    pose = { req.x, req.y, req.yaw };
    // The same rule as the world's starts: finite, within the coordinate range, the whole
    // footprint clear of every wall.
    const std::string problem = sim_->poseProblem(pose);
    if (!problem.empty())
    {
      res.success = false;
      res.message = problem;
      return true;
    }
  }
  if (conditions_->active())
  {
    const EpisodeConditions c =
        conditions_->next({ params_.scan_rate, params_.latency, params_.accel_limits, params_.dropout });
    period_ = 1.0 / c.scan_rate;
    sim_->setConditions(c.sim(params_.physics_substeps));
    out_->setPeriod(period_);
    ROS_DEBUG_STREAM_NAMED(kLog, "conditions drawn: scan_rate " << c.scan_rate << " Hz, latency " << c.latency
                                                                << " s, accel_limits " << c.accel_limits << ", dropout "
                                                                << c.dropout);
  }
  sim_->reset(pose);
  sim_->advanceTime(period_);
  out_->clearTrail();
  cmd_pending_ = false;
  substep_count_ = 0;
  // The fresh scan below reaches every controller connected now: no need to send it again.
  cmd_publishers_ = cmd_sub_.getNumPublishers();
  out_->publishClock();
  out_->publishState();
  out_->publishRobotMarkers(true);
  res.success = true;
  res.message = res.start.empty() ? "explicit pose" : "start " + res.start;
  res.pose.x = pose.x;
  res.pose.y = pose.y;
  res.pose.theta = pose.yaw;
  res.stamp.fromNSec(static_cast<std::uint64_t>(sim_->timeNs()));
  ROS_DEBUG_STREAM_NAMED(kLog, "reset to " << res.message << " at t=" << sim_->time());
  return true;
}

bool SimulatorRos::onPause(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  paused_ = true;
  ROS_INFO_STREAM_NAMED(kLog, "paused at t=" << sim_->time());
  return true;
}

bool SimulatorRos::onResume(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  paused_ = false;
  ROS_INFO_STREAM_NAMED(kLog, "resumed at t=" << sim_->time());
  return true;
}

}  // namespace wallfollow_rl

// The ROS 1 transport limit of lockstep: two minimal nodes that ping-pong what the simulator and a
// controller exchange each step, and nothing else. role "sim" publishes odom, ground_truth and a
// 360-beam LaserScan per step and /clock at lockstep_clock_rate, as the simulator does (latched,
// by shared pointer, /clock throttled in wall time), and waits for one Twist on cmd_vel in wall time;
// role "controller" answers every scan with a Twist. Both use TCP_NODELAY. No physics, no learning:
// the rate is what roscpp and the kernel allow on this machine, the ceiling of lockstep_bench.launch
// and train.launch. The sim prints "transport_round_trips_per_second X".
//
// The parameters below default to what the simulator does; each can be set to what an earlier probe
// did, to measure what it costs (bench/README.md, Transport limit):
//   ~clock_rate  Hz (wall) of /clock, 0 = every step   (simulator: lockstep_clock_rate, 100)
//   ~shared      publish shared pointers, not values  (simulator: true)
//   ~latch       latched scan, odom, ground_truth, /clock (simulator: true)
//   ~wait        s a pass waits for cmd_vel when nothing is queued (simulator: 0.001)
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>

#include <boost/make_shared.hpp>

#include <cstdio>
#include <string>

namespace
{
constexpr int kBeams = 360;
constexpr double kPeriod = 0.1;       // s of simulated time per step, as the simulator at 10 Hz
constexpr double kResendAfter = 0.5;  // wall s without an answer

class ProbeSim
{
public:
  ProbeSim(ros::NodeHandle& nh, ros::NodeHandle& pnh)
  {
    pnh.param("steps", steps_, steps_);
    pnh.param("warmup", warmup_, warmup_);
    pnh.param("clock_rate", clock_rate_, clock_rate_);
    pnh.param("shared", shared_, shared_);
    pnh.param("latch", latch_, latch_);
    pnh.param("wait", wait_, wait_);
    if (!(clock_rate_ >= 0.0) || !(wait_ >= 0.0))
    {
      ROS_FATAL("parameters %s and %s: must be >= 0, got %g and %g", pnh.resolveName("clock_rate").c_str(),
                pnh.resolveName("wait").c_str(), clock_rate_, wait_);
      ros::shutdown();
      return;
    }
    nh.setCallbackQueue(&queue_);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, latch_);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10, latch_);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10, latch_);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 10, latch_);
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &ProbeSim::onCmd, this, ros::TransportHints().tcpNoDelay());
    scan_.header.frame_id = "base_scan";
    scan_.angle_increment = static_cast<float>(2.0 * M_PI / kBeams);
    scan_.angle_max = scan_.angle_increment * (kBeams - 1);
    scan_.range_min = 0.12F;
    scan_.range_max = 3.5F;
    scan_.ranges.assign(kBeams, 1.0F);
  }

  int run()
  {
    // A scan sent before the controller listens is latched; wait for its cmd_vel connection too.
    while (ros::ok() && cmd_sub_.getNumPublishers() == 0)
    {
      queue_.callAvailable(ros::WallDuration(0.01));
    }
    publishStep();
    ros::WallTime start;
    ros::WallTime sent = ros::WallTime::now();
    while (ros::ok() && answered_ < warmup_ + steps_)
    {
      // As the simulator's lockstep pass: no wait while callbacks are queued, else up to wait_.
      queue_.callAvailable(queue_.isEmpty() ? ros::WallDuration(wait_) : ros::WallDuration(0));
      if (!cmd_pending_)
      {
        // An answer sent before our cmd_vel connection was complete is lost: send the scan again.
        if ((ros::WallTime::now() - sent).toSec() > kResendAfter)
        {
          scan_pub_.publish(last_scan_);
          sent = ros::WallTime::now();
        }
        continue;
      }
      cmd_pending_ = false;
      if (++answered_ == warmup_)
      {
        start = ros::WallTime::now();
      }
      publishStep();
      sent = ros::WallTime::now();
    }
    const double secs = (ros::WallTime::now() - start).toSec();
    ROS_INFO("transport: %d round trips in %.3f s wall = %.0f/s (%d /clock messages; clock_rate %g Hz, shared %d, "
             "latch %d, wait %g s)",
             steps_, secs, steps_ / secs, clocks_, clock_rate_, shared_ ? 1 : 0, latch_ ? 1 : 0, wait_);
    std::printf("transport_round_trips_per_second %.0f\n", steps_ / secs);
    std::fflush(stdout);
    return 0;
  }

private:
  void onCmd(const geometry_msgs::Twist::ConstPtr& /*msg*/)
  {
    cmd_pending_ = true;
  }

  template <class M>
  void publish(ros::Publisher& pub, const M& msg)
  {
    if (shared_)
    {
      // As the simulator: a shared pointer is serialized once, and by-value publishing wakes
      // roscpp's network thread even where nobody subscribes.
      pub.publish(boost::make_shared<M>(msg));
    }
    else
    {
      pub.publish(msg);
    }
  }

  void publishStep()
  {
    ++step_;
    const ros::Time stamp = ros::Time().fromNSec(static_cast<std::uint64_t>(step_ * kPeriod * 1e9));
    const ros::WallTime now = ros::WallTime::now();
    if (clock_rate_ <= 0.0 || (now - last_clock_).toSec() >= 1.0 / clock_rate_)
    {
      // By value, as the simulator publishes /clock.
      rosgraph_msgs::Clock clock;
      clock.clock = stamp;
      clock_pub_.publish(clock);
      last_clock_ = now;
      ++clocks_;
    }
    nav_msgs::Odometry odom;
    odom.header.stamp = stamp;
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_footprint";
    odom.pose.pose.position.x = 0.01 * step_;
    publish(odom_pub_, odom);
    odom.header.frame_id = "map";
    publish(truth_pub_, odom);
    last_scan_ = scan_;
    last_scan_.header.stamp = stamp;
    last_scan_.ranges[static_cast<std::size_t>(step_ % kBeams)] = 0.5F;
    publish(scan_pub_, last_scan_);
  }

  int steps_ = 20000;
  int warmup_ = 200;
  double clock_rate_ = 100.0;
  bool shared_ = true;
  bool latch_ = true;
  double wait_ = 0.001;
  int answered_ = 0;
  int clocks_ = 0;
  long step_ = 0;
  ros::WallTime last_clock_;
  bool cmd_pending_ = false;
  sensor_msgs::LaserScan scan_;
  sensor_msgs::LaserScan last_scan_;
  ros::CallbackQueue queue_;
  ros::Publisher clock_pub_;
  ros::Publisher scan_pub_;
  ros::Publisher odom_pub_;
  ros::Publisher truth_pub_;
  ros::Subscriber cmd_sub_;
};

class ProbeController
{
public:
  explicit ProbeController(ros::NodeHandle& nh)
  {
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    scan_sub_ = nh.subscribe("scan", 10, &ProbeController::onScan, this, ros::TransportHints().tcpNoDelay());
  }

private:
  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan)
  {
    geometry_msgs::Twist cmd;
    cmd.linear.x = 0.2;
    cmd.angular.z = scan->ranges[0] < 0.8F ? 0.5 : 0.0;
    cmd_pub_.publish(cmd);
  }

  ros::Publisher cmd_pub_;
  ros::Subscriber scan_sub_;
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "transport_probe");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string role = "sim";
  pnh.param("role", role, role);
  if (role == "sim")
  {
    ProbeSim sim(nh, pnh);
    return ros::ok() ? sim.run() : 2;
  }
  if (role != "controller")
  {
    ROS_FATAL("parameter %s: must be sim or controller, got '%s'", pnh.resolveName("role").c_str(), role.c_str());
    return 2;
  }
  ProbeController controller(nh);
  ros::spin();
  return 0;
}

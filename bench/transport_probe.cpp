// The ROS 1 transport limit of lockstep: two minimal nodes that ping-pong what the simulator and a
// controller exchange each step, and nothing else. role "sim" publishes /clock, odom, ground_truth
// and a 360-beam LaserScan per step (latched, as the simulator does) and waits for one Twist on
// cmd_vel; role "controller" answers every scan with a Twist. Both use TCP_NODELAY. No physics, no
// learning: the rate is what roscpp and the kernel allow on this machine, the ceiling of
// lockstep_bench.launch and train.launch. The sim prints "transport_round_trips_per_second X".
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>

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
    nh.setCallbackQueue(&queue_);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10, true);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10, true);
    truth_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth", 10, true);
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
      queue_.callAvailable(ros::WallDuration(0.001));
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
    ROS_INFO("transport: %d round trips in %.3f s wall = %.0f/s", steps_, secs, steps_ / secs);
    std::printf("transport_round_trips_per_second %.0f\n", steps_ / secs);
    std::fflush(stdout);
    return 0;
  }

private:
  void onCmd(const geometry_msgs::Twist::ConstPtr& /*msg*/)
  {
    cmd_pending_ = true;
  }

  void publishStep()
  {
    ++step_;
    rosgraph_msgs::Clock clock;
    clock.clock.fromNSec(static_cast<std::uint64_t>(step_ * kPeriod * 1e9));
    clock_pub_.publish(clock);
    nav_msgs::Odometry odom;
    odom.header.stamp = clock.clock;
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_footprint";
    odom.pose.pose.position.x = 0.01 * step_;
    odom_pub_.publish(odom);
    odom.header.frame_id = "map";
    truth_pub_.publish(odom);
    last_scan_ = scan_;
    last_scan_.header.stamp = clock.clock;
    last_scan_.ranges[static_cast<std::size_t>(step_ % kBeams)] = 0.5F;
    scan_pub_.publish(last_scan_);
  }

  int steps_ = 20000;
  int warmup_ = 200;
  int answered_ = 0;
  long step_ = 0;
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
    return sim.run();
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

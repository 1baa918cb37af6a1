// Message building and publishing of the simulator (simulator_publisher.hpp).
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <boost/make_shared.hpp>

#include <cmath>

#include "wallfollow_rl/Collision.h"
#include "simulator_publisher.hpp"

namespace wallfollow_rl
{
namespace
{
constexpr double kTrailSpacing = 0.01;     // m between trail points
constexpr double kWallMarkerHeight = 0.3;  // m

geometry_msgs::Quaternion yawToQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

ros::Time stampOf(std::int64_t ns)
{
  ros::Time t;
  t.fromNSec(static_cast<std::uint64_t>(ns));
  return t;
}

geometry_msgs::TransformStamped transformOf(const ros::Time& stamp, const std::string& parent, const std::string& child,
                                            const Pose2D& p)
{
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.rotation = yawToQuaternion(p.yaw);
  return t;
}

nav_msgs::Odometry odometryOf(const ros::Time& stamp, const std::string& parent, const std::string& child,
                              const Pose2D& p, const Velocity2D& v)
{
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = parent;
  o.child_frame_id = child;
  o.pose.pose.position.x = p.x;
  o.pose.pose.position.y = p.y;
  o.pose.pose.orientation = yawToQuaternion(p.yaw);
  o.twist.twist.linear.x = v.linear;
  o.twist.twist.angular.z = v.angular;
  return o;
}

}  // namespace

SimulatorPublisher::SimulatorPublisher(ros::NodeHandle nh, const SimulatorParams& params, SimWorld& sim, double period)
  : nh_(nh), params_(params), sim_(sim), period_(period), marker_throttle_(1.0 / params.marker_rate)
{}

void SimulatorPublisher::advertise()
{
  // Latched, so that a controller connecting to a lockstep simulator that is already waiting gets
  // the scan it must answer (and the time and pose that go with it).
  // Recording: unbounded queues (0), so a subscriber that falls behind delays, never loses.
  const std::uint32_t queue = params_.record ? 0 : 10;
  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", queue, true);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", queue, true);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", queue, true);
  collision_pub_ = nh_.advertise<wallfollow_rl::Collision>("collision", queue);
  world_markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
  robot_markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("robot_markers", 1, true);
  if (params_.publish_tf)
  {
    tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", params_.record ? 0 : 100);
    static_tf_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
    const Pose2D& m = sim_.config().robot.scan_mount;
    geometry_msgs::TransformStamped t = transformOf(ros::Time(0), frame("base_footprint"), frame("base_scan"), m);
    t.transform.translation.z = findTurtleBot3Model(params_.model)->scan_height;
    static_tf_->sendTransform(t);
  }
}

void SimulatorPublisher::publishClock()
{
  rosgraph_msgs::Clock c;
  clock_ns_ = sim_.timeNs();
  c.clock = stampOf(clock_ns_);
  clock_pub_.publish(c);
}

bool SimulatorPublisher::publishCollisions()
{
  const std::vector<CollisionEvent> events = sim_.takeCollisions();
  for (const CollisionEvent& e : events)
  {
    // A shared pointer, like the scan: roscpp hands a shared pointer to a subscriber in the same
    // process inside publish(), but queues a message published by value for its network thread, so
    // a contact published by value could reach a learner nodelet after its scan.
    const wallfollow_rl::CollisionPtr ptr = boost::make_shared<wallfollow_rl::Collision>();
    wallfollow_rl::Collision& msg = *ptr;
    msg.header.stamp = stampOf(e.time_ns);
    msg.header.frame_id = frame("map");
    msg.pose.x = e.pose.x;
    msg.pose.y = e.pose.y;
    msg.pose.theta = e.pose.yaw;
    msg.contact.x = e.contact.x;
    msg.contact.y = e.contact.y;
    msg.wall = e.wall;
    collision_pub_.publish(ptr);
    ROS_DEBUG_STREAM_NAMED("simulator", "collision with wall '" << e.wall << "' at t=" << e.time);
  }
  return !events.empty();
}

void SimulatorPublisher::publishState()
{
  const ros::Time stamp = stampOf(sim_.timeNs());
  const Pose2D truth = sim_.pose();
  const Pose2D odom = sim_.odomPose();
  // Shared pointers: roscpp wakes its network thread for every message published by value, even
  // when nobody subscribes (latched topics are kept serialized) - in one nodelet manager that was
  // two thread wake-ups per step.
  odom_pub_.publish(boost::make_shared<nav_msgs::Odometry>(
      odometryOf(stamp, frame("odom"), frame("base_footprint"), odom, sim_.odomVelocity())));
  truth_pub_.publish(boost::make_shared<nav_msgs::Odometry>(
      odometryOf(stamp, frame("map"), frame("base_footprint"), truth, sim_.velocity())));
  if (tf_pub_)
  {
    tf2_msgs::TFMessage ts;
    ts.transforms.push_back(transformOf(stamp, frame("odom"), frame("base_footprint"), odom));
    if (params_.publish_map_tf)
    {
      ts.transforms.push_back(transformOf(stamp, frame("map"), frame("odom"), compose(truth, inverse(odom))));
    }
    tf_pub_.publish(ts);
  }

  sim_.scan(readings_);
  // A shared pointer: a controller in the same nodelet manager gets it without serialization.
  const sensor_msgs::LaserScanPtr msg = boost::make_shared<sensor_msgs::LaserScan>();
  sensor_msgs::LaserScan& scan = *msg;
  const BeamLayout& beams = sim_.config().beams;
  const LdsConfig& lds = sim_.config().lds;
  scan.header.stamp = stamp;
  scan.header.frame_id = frame("base_scan");
  scan.angle_min = static_cast<float>(beams.angle_min);
  scan.angle_increment = static_cast<float>(beams.angle_increment);
  scan.angle_max = static_cast<float>(beams.angle_min + beams.angle_increment * static_cast<double>(beams.count - 1));
  scan.scan_time = static_cast<float>(period_);
  scan.time_increment = static_cast<float>(period_ / static_cast<double>(beams.count));
  scan.range_min = static_cast<float>(lds.range_min);
  scan.range_max = static_cast<float>(lds.range_max);
  scan.ranges = readings_;
  scan_pub_.publish(msg);
  last_scan_ = msg;
  last_scan_wall_ = ros::WallTime::now();

  if (params_.trail_length > 0)
  {
    if (trail_.empty() || std::hypot(trail_.back().x - truth.x, trail_.back().y - truth.y) >= kTrailSpacing)
    {
      geometry_msgs::Point pt;
      pt.x = truth.x;
      pt.y = truth.y;
      trail_.push_back(pt);
      while (trail_.size() > static_cast<std::size_t>(params_.trail_length))
        trail_.pop_front();
    }
  }
  publishRobotMarkers(false);
}

namespace
{
// A grey upright solid of the world: a wall's box or a circle's cylinder.
visualization_msgs::Marker worldSolid(const std::string& frame, const char* ns, int id, int type, double x, double y,
                                      const geometry_msgs::Quaternion& orientation, double size_x, double size_y)
{
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.pose.position.x = x;
  m.pose.position.y = y;
  m.pose.position.z = 0.5 * kWallMarkerHeight;
  m.pose.orientation = orientation;
  m.scale.x = size_x;
  m.scale.y = size_y;
  m.scale.z = kWallMarkerHeight;
  m.color.r = 0.55F;
  m.color.g = 0.55F;
  m.color.b = 0.6F;
  m.color.a = 1.0F;
  return m;
}
}  // namespace

void SimulatorPublisher::publishWorldMarkers()
{
  visualization_msgs::MarkerArray array;
  int id = 0;
  for (const Wall& w : sim_.world().walls)
  {
    array.markers.push_back(worldSolid(frame("map"), "walls", id++, visualization_msgs::Marker::CUBE, w.center.x,
                                       w.center.y, yawToQuaternion(w.yaw), w.size.x, w.size.y));
  }
  id = 0;
  geometry_msgs::Quaternion upright;
  upright.w = 1.0;
  for (const Circle& c : sim_.world().circles)
  {
    // A CYLINDER's scale is its diameter in x and y.
    array.markers.push_back(worldSolid(frame("map"), "circles", id++, visualization_msgs::Marker::CYLINDER,
                                       c.center.x, c.center.y, upright, 2.0 * c.radius, 2.0 * c.radius));
  }
  world_markers_pub_.publish(array);
}

void SimulatorPublisher::publishRobotMarkers(bool force)
{
  // The throttle first: getNumSubscribers takes roscpp's publication lock, which every publish of
  // a controller in the same process takes too.
  if ((!force && !marker_throttle_.ready()) || robot_markers_pub_.getNumSubscribers() == 0)
  {
    return;
  }
  const Pose2D p = sim_.pose();
  const RobotConfig& r = sim_.config().robot;
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker body;
  body.header.frame_id = frame("map");
  body.header.stamp = stampOf(sim_.timeNs());
  body.ns = "footprint";
  body.type = visualization_msgs::Marker::LINE_STRIP;
  body.pose.orientation.w = 1.0;
  body.scale.x = 0.01;
  body.color.g = 0.8F;
  body.color.b = 0.2F;
  body.color.a = 1.0F;
  const double xs[5] = { r.footprint_x_min, r.footprint_x_min, r.footprint_x_max, r.footprint_x_max,
                         r.footprint_x_min };
  const double ys[5] = { -r.footprint_half_width, r.footprint_half_width, r.footprint_half_width,
                         -r.footprint_half_width, -r.footprint_half_width };
  for (int i = 0; i < 5; ++i)
  {
    const Pose2D c = compose(p, { xs[i], ys[i], 0.0 });
    geometry_msgs::Point pt;
    pt.x = c.x;
    pt.y = c.y;
    body.points.push_back(pt);
  }
  array.markers.push_back(body);

  visualization_msgs::Marker trail = body;
  trail.ns = "trail";
  trail.scale.x = 0.02;
  trail.color.r = 0.9F;
  trail.color.g = 0.4F;
  trail.color.b = 0.1F;
  trail.points.assign(trail_.begin(), trail_.end());
  if (trail.points.size() < 2)
  {
    trail.action = visualization_msgs::Marker::DELETE;
  }
  array.markers.push_back(trail);
  robot_markers_pub_.publish(array);
}

}  // namespace wallfollow_rl

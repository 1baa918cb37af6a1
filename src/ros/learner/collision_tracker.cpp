// The collisions a training or evaluating learner counts (collision_tracker.hpp).
#include "collision_tracker.hpp"

#include <algorithm>

#include <boost/bind/bind.hpp>

#include "wallfollow_rl/sim_world.hpp"

namespace wallfollow_rl
{

CollisionTracker::CollisionTracker(ros::NodeHandle nh, const LearnerSettings& settings)
  : nh_(nh), settings_(settings)
{
  // The body the simulator's contacts are made with (the model's footprint), in the frame of the
  // scanner mounted inside it.
  const RobotConfig& robot = findTurtleBot3Model(settings.model)->robot;
  body_ = { robot.footprint_x_min - robot.scan_mount.x, robot.footprint_x_max - robot.scan_mount.x,
            -robot.footprint_half_width - robot.scan_mount.y, robot.footprint_half_width - robot.scan_mount.y };
}

void CollisionTracker::subscribe(const ros::TransportHints& hints)
{
  ros::SubscribeOptions options = ros::SubscribeOptions::create<Collision>(
      "collision", 100, boost::bind(&CollisionTracker::callback, this, boost::placeholders::_1), ros::VoidPtr(),
      &queue_);
  options.transport_hints = hints;
  sub_ = nh_.subscribe(options);
}

void CollisionTracker::callback(const Collision::ConstPtr& msg)
{
  // A contact stamped before the last reset belongs to the previous episode.
  if (msg->header.stamp < ignore_before_)
  {
    return;
  }
  if (!pending_ || msg->header.stamp < stamp_)
  {
    stamp_ = msg->header.stamp;
  }
  pending_ = true;
}

bool CollisionTracker::collidedAt(const ros::Time& stamp, const ScanView& view)
{
  queue_.callAvailable(ros::WallDuration(0));
  const auto touched = [&] { return pending_ && stamp >= stamp_; };
  if (!touched() && settings_.lockstep && settings_.collision_wait > 0.0)
  {
    if (bodyClearance(view, body_) < settings_.contact_margin)
    {
      // Either the contact message is a moment behind its scan or there was no contact; the
      // simulator waits for our command meanwhile, so the wait changes nothing but wall time.
      const ros::WallTime start = ros::WallTime::now();
      const ros::WallTime until = start + ros::WallDuration(settings_.collision_wait);
      ros::WallTime now = start;
      for (; !touched() && now < until; now = ros::WallTime::now())
      {
        queue_.callAvailable(until - now);
      }
      ++waits_.scans;
      waits_.in_vain += touched() ? 0 : 1;
      waits_.wall += (now - start).toSec();
    }
  }
  if (!touched())
  {
    return false;
  }
  pending_ = false;
  ++waits_.contacts;
  waits_.contact_clearance = std::max(waits_.contact_clearance, bodyClearance(view, body_));
  return true;
}

}  // namespace wallfollow_rl

// The collisions a training or evaluating learner counts (collision_tracker.hpp).
#include "collision_tracker.hpp"

#include <boost/bind/bind.hpp>

#include "wallfollow_rl/scan_sectors.hpp"

namespace wallfollow_rl
{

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
    if (sectorMin(view, Sector{ 0.0, 360.0 }) < settings_.contact_range)
    {
      // Either the contact message is a moment behind its scan or there was no contact; the
      // simulator waits for our command meanwhile, so the wait changes nothing but wall time.
      const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(settings_.collision_wait);
      for (ros::WallTime now = ros::WallTime::now(); !touched() && now < until; now = ros::WallTime::now())
      {
        queue_.callAvailable(until - now);
      }
    }
  }
  if (!touched())
  {
    return false;
  }
  pending_ = false;
  return true;
}

}  // namespace wallfollow_rl

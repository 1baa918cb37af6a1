// The collisions a training or evaluating learner counts (docs/design.md, "Lockstep protocol",
// rule 4): they travel on their own connection, into their own queue, which the scan handling
// drains so that a contact precedes its scan.
#pragma once

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

namespace wallfollow_rl
{

class CollisionTracker
{
public:
  CollisionTracker(ros::NodeHandle nh, const LearnerSettings& settings);

  void subscribe(const ros::TransportHints& hints);
  int publishers() const
  {
    return sub_.getNumPublishers();
  }
  // Contacts stamped before `stamp` belong to the previous episode.
  void ignoreBefore(const ros::Time& stamp)
  {
    ignore_before_ = stamp;
  }
  // Forgets a contact not yet counted (a new episode).
  void clear()
  {
    pending_ = false;
  }
  // True (once) when a contact stamped no later than the scan has arrived; in lockstep, a scan
  // with a return within ~contact_margin of the body waits up to ~collision_wait for a contact
  // still in flight.
  bool collidedAt(const ros::Time& stamp, const ScanView& view);

  // Lockstep: how many scans waited for a contact in flight, how many of them for nothing (no
  // contact came), and the wall time they waited; and for the scans that came with a contact, the
  // farthest their closest return was from the body (what ~contact_margin must cover).
  struct WaitStats
  {
    long scans = 0;
    long in_vain = 0;
    double wall = 0.0;
    long contacts = 0;
    double contact_clearance = 0.0;
  };
  const WaitStats& waits() const
  {
    return waits_;
  }

private:
  void callback(const Collision::ConstPtr& msg);

  ros::NodeHandle nh_;
  const LearnerSettings& settings_;
  ros::CallbackQueue queue_;
  ros::Subscriber sub_;
  ros::Time ignore_before_;
  bool pending_ = false;
  ros::Time stamp_;
  BodyBox body_;  // the model's footprint in the scan's frame, as the simulator's
  WaitStats waits_;
};

}  // namespace wallfollow_rl

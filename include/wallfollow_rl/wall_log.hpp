// Throttled logging in wall time, for every node. roscpp's ROS_*_THROTTLE reads ros::Time, which
// follows /clock: while a lockstep simulator waits or is paused the clock stands still, and every
// throttled message would go quiet exactly when a waiting node must keep saying what it waits for.
#pragma once

#include <ros/console.h>
#include <ros/master.h>
#include <ros/time.h>

namespace wallfollow_rl
{

// True at most once per `period` seconds of wall time (the first call is always true).
class WallThrottle
{
public:
  explicit WallThrottle(double period) : period_(period) {}
  bool ready()
  {
    const ros::WallTime now = ros::WallTime::now();
    if (last_.isZero() || (now - last_).toSec() >= period_)
    {
      last_ = now;
      return true;
    }
    return false;
  }

private:
  double period_;
  ros::WallTime last_;
};

// Says every `period` s of wall time that the ROS master does not answer, and once when it is
// back: roscpp reports a lost master once and then nothing, while new connections, services and
// parameters wait for it silently. Call poll() from a wall timer; it asks the master at most once
// per period.
class MasterWatch
{
public:
  explicit MasterWatch(const char* log_name, double period = 5.0) : log_name_(log_name), period_(period) {}
  void poll()
  {
    const ros::WallTime now = ros::WallTime::now();
    if (!last_check_.isZero() && (now - last_check_).toSec() < period_)
    {
      return;
    }
    last_check_ = now;
    if (ros::master::check())
    {
      if (lost_)
      {
        ROS_WARN_STREAM_NAMED(log_name_, "the ROS master at " << ros::master::getURI() << " answers again after "
                                                              << static_cast<long>((now - lost_since_).toSec())
                                                              << " s");
        lost_ = false;
      }
      return;
    }
    if (!lost_)
    {
      lost_ = true;
      lost_since_ = now;
    }
    ROS_WARN_STREAM_NAMED(log_name_, "the ROS master at " << ros::master::getURI() << " has not answered for "
                                                          << static_cast<long>((now - lost_since_).toSec())
                                                          << " s (wall time): connected topics keep working; new "
                                                             "connections, services and parameters wait for it");
  }

private:
  const char* log_name_;
  double period_;
  ros::WallTime last_check_;
  ros::WallTime lost_since_;
  bool lost_ = false;
};

}  // namespace wallfollow_rl

// One throttle per call site, like ROS_*_STREAM_THROTTLE_NAMED, but in wall time.
#define WALLFOLLOW_LOG_WALL_THROTTLE(level, period, name, args)        \
  do                                                                   \
  {                                                                    \
    static ::wallfollow_rl::WallThrottle wallfollow_throttle_(period); \
    if (wallfollow_throttle_.ready())                                  \
    {                                                                  \
      ROS_##level##_STREAM_NAMED(name, args);                          \
    }                                                                  \
  } while (false)
#define WF_INFO_WALL_THROTTLE(period, name, args) WALLFOLLOW_LOG_WALL_THROTTLE(INFO, period, name, args)
#define WF_WARN_WALL_THROTTLE(period, name, args) WALLFOLLOW_LOG_WALL_THROTTLE(WARN, period, name, args)
#define WF_ERROR_WALL_THROTTLE(period, name, args) WALLFOLLOW_LOG_WALL_THROTTLE(ERROR, period, name, args)

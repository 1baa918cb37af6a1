// Run mode of the learner (run_controller.hpp).
#include "run_controller.hpp"

#include <cmath>

#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

RunController::RunController(LearnerSetup& setup, LearnerOutput& output)
  : setup_(setup),
    output_(output),
    unusable_(setup.agent(), setup.settings().min_scan_returns),
    reward_(setup.agent().config().reward),
    policy_(setup.agent().stateSpace(), setup.agent().table()),
    scan_wall_(ros::WallTime::now())
{
  ROS_INFO_STREAM_NAMED(kLog, "run: driving greedily from " << setup_.settings().q_table);
}

void RunController::onTimer(const ros::WallTime& now, const ros::Subscriber& scan_sub)
{
  if ((now - scan_wall_).toSec() <= setup_.settings().scan_timeout)
  {
    return;
  }
  // A lockstep simulator that published its first scan before this node connected is waiting for
  // a command; the stop command makes it step and scan.
  if (output_.commandSubscribers() > 0)
  {
    WF_WARN_WALL_THROTTLE(5.0, kLog, "no scan on " << scan_sub.getTopic() << " for " << setup_.settings().scan_timeout
                                                   << " s: stopping the robot");
    output_.publishZero();
    policy_.reset();
    return;
  }
  WF_INFO_WALL_THROTTLE(5.0, kLog, "run: waiting for a scan on " << scan_sub.getTopic() << " ("
                                      << scan_sub.getNumPublishers() << " publishers; nothing subscribes to "
                                      << output_.commandTopic() << " yet)");
}

void RunController::stop()
{
  output_.publishZero();
}

void RunController::handleScan(const sensor_msgs::LaserScan& msg)
{
  const ros::Time stamp = msg.header.stamp;
  // Only a lockstep simulator sends a scan twice (with one stamp); a driver that stamps every scan
  // alike (0, say) is answered on each.
  if (!resent_.isNew(stamp) && setup_.settings().lockstep)
  {
    return;
  }
  output_.commandAnswered();
  checkScanRate(stamp);
  const ScanView view = scanViewOf(msg);
  if (!output_.recorderReady())
  {
    // A lockstep simulator waits meanwhile; the stop command of the timer restarts it.
    WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for the recorder to subscribe to transition");
    return;
  }
  scan_wall_ = ros::WallTime::now();
  if (!unusable_.usable(view, stamp))
  {
    output_.publishStop();
    policy_.reset();  // stopped: the next state counts "straight" as driven
    return;
  }
  const SectorDistances d = setup_.agent().stateSpace().distances(view);
  const int state = policy_.stateOf(d);
  const int action = policy_.choose(state);
  output_.publishCommand(action);
  publishTransition(d, state, stamp, action);
}

void RunController::checkScanRate(const ros::Time& stamp)
{
  constexpr int kScansMeasured = 25;
  constexpr double kTolerance = 0.25;  // a share of ~scan_rate
  if (scans_seen_ > kScansMeasured)
  {
    return;
  }
  if (scans_seen_++ == 0)
  {
    first_scan_stamp_ = stamp;
    return;
  }
  if (scans_seen_ <= kScansMeasured)
  {
    return;
  }
  const double span = (stamp - first_scan_stamp_).toSec();
  const double expected = setup_.settings().scan_rate;
  if (!(span > 0.0))
  {
    ROS_WARN_STREAM_NAMED(kLog, "scan stamps do not advance (" << kScansMeasured << " scans within " << span
                                                               << " s): the scan rate cannot be checked");
    return;
  }
  const double rate = (scans_seen_ - 1) / span;  // intervals between the scans seen
  if (std::abs(rate / expected - 1.0) > kTolerance)
  {
    ROS_WARN_STREAM_NAMED(kLog, "scans arrive at " << rate << " Hz, but ~scan_rate is " << expected
                                                   << " Hz: the table decides once per scan, so it drives as it was "
                                                      "trained only at that rate (docs/real_robot.md)");
  }
  else
  {
    ROS_INFO_STREAM_NAMED(kLog, "scans arrive at " << rate << " Hz (~scan_rate " << expected << " Hz)");
  }
}

void RunController::publishTransition(const SectorDistances& d, int state, const ros::Time& stamp, int action)
{
  if (has_previous_ && stamp > stamp_)
  {
    StepRecord r;
    r.episode = 1;
    r.step = step_++;
    r.state = state_;
    r.action = action_;
    r.reward = reward_(action_, d.right, d.front, false);
    r.next_state = state;
    r.greedy = true;
    r.d_right = d.right;
    r.d_front = d.front;
    output_.publishTransition(r, stamp);
  }
  stamp_ = stamp;
  has_previous_ = true;
  state_ = state;
  action_ = action;
}

}  // namespace wallfollow_rl

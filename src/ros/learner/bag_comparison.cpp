// Evaluate mode on a played bag (bag_comparison.hpp).
#include "bag_comparison.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

long scansInBags(const std::string& bags, const std::string& launch_dir, double start)
{
  std::vector<std::string> paths;
  std::istringstream words(bags);
  for (std::string word; words >> word;)
  {
    paths.push_back(resolveLaunchPath(launch_dir, word));
  }
  std::vector<std::unique_ptr<rosbag::Bag>> open;
  ros::Time begin = ros::TIME_MAX;
  for (const std::string& path : paths)
  {
    auto bag = std::make_unique<rosbag::Bag>();
    try
    {
      // An empty or truncated bag (no index) cannot be opened: rosbag play would die at once.
      bag->open(path, rosbag::bagmode::Read);
      rosbag::View all(*bag);
      if (all.size() > 0)
      {
        begin = std::min(begin, all.getBeginTime());
      }
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("bag '" + path + "' cannot be played: " + e.what());
    }
    open.push_back(std::move(bag));
  }
  if (begin == ros::TIME_MAX)
  {
    throw std::runtime_error("bag '" + bags + "' holds no messages");
  }
  // The scans rosbag play -s START plays: from the earliest message of all the parts on.
  const ros::Time from = begin + ros::Duration(start);
  rosbag::View scans;
  for (const auto& bag : open)
  {
    scans.addQuery(*bag, rosbag::TopicQuery(std::vector<std::string>{ "scan", "/scan" }), from);
  }
  return static_cast<long>(scans.size());
}

bool BagComparison::start()
{
  const LearnerSettings& s = setup_.settings();
  if (!s.bag.empty())
  {
    try
    {
      expected_scans_ = scansInBags(s.bag, s.launch_dir, s.bag_start);
    }
    catch (const std::exception& e)
    {
      ROS_ERROR_STREAM_NAMED(kLog, "evaluate: " << e.what());
      return false;
    }
    if (expected_scans_ == 0)
    {
      ROS_ERROR_STREAM_NAMED(kLog, "evaluate: bag '" << s.bag << "' holds no scan to evaluate on");
      return false;
    }
  }
  start_wall_ = ros::WallTime::now();
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  recorded_transition_sub_ =
      nh_.subscribe("recorded/transition", 100, &BagComparison::recordedTransitionCallback, this, hints);
  recorded_cmd_sub_ = nh_.subscribe("recorded/cmd_vel", 100, &BagComparison::recordedCommandCallback, this, hints);
  if (!setup_.settings().out.empty())
  {
    const std::string path = setup_.outPath("bag_steps.csv");
    comparison_csv_.open(path);
    if (!comparison_csv_)
    {
      ROS_ERROR_STREAM_NAMED(kLog, "cannot write " << path << "; the per-step comparison goes to the log only");
    }
    comparison_csv_ << "stamp,state,state_label,greedy,recorded,agree,state_matches\n";
  }
  last_scan_wall_ = ros::WallTime::now();
  ROS_INFO_STREAM_NAMED(kLog, "evaluate: comparing " << setup_.settings().q_table
                                                     << " with the recorded actions (recorded/transition, "
                                                        "recorded/cmd_vel)");
  return true;
}

void BagComparison::scanArrived()
{
  ++arrived_;
}

void BagComparison::compareScan(const ScanView& view, const ros::Time& stamp)
{
  last_scan_wall_ = ros::WallTime::now();
  try
  {
    const int state = policy_.stateOf(setup_.agent().stateSpace().distances(view));
    for (const ActionComparison& c : recorded_.addScan(stamp.toSec(), state, policy_.choose(state)))
    {
      logComparison(c);
    }
  }
  catch (const std::exception& e)
  {
    WF_ERROR_WALL_THROTTLE(5.0, kLog, "bad scan ignored: " << e.what());
  }
}

void BagComparison::recordedTransitionCallback(const Transition::ConstPtr& msg)
{
  if (msg->state >= setup_.agent().stateSpace().numStates() || msg->action >= kNumActions)
  {
    WF_WARN_WALL_THROTTLE(5.0, kLog, "recorded transition with a state or action out of range ignored");
    return;
  }
  for (const ActionComparison& c : recorded_.addTransition(msg->header.stamp.toSec(), msg->state, msg->action))
  {
    logComparison(c);
  }
}

void BagComparison::recordedCommandCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  // A stop command (no forward speed) is not one of the five actions.
  if (std::abs(msg->linear.x) < 1e-6)
  {
    return;
  }
  if (const auto c = recorded_.addCommand(nearestAction(msg->angular.z)))
  {
    logComparison(*c);
  }
}

void BagComparison::logComparison(const ActionComparison& c)
{
  const bool agree = c.greedy == c.recorded;
  if (!c.state_matches)
  {
    WF_WARN_WALL_THROTTLE(5.0, kLog,
                          "a recorded state differs from this table's "
                              << setup_.agent().stateSpace().label(c.state)
                              << ": was the bag recorded with another discretiser?");
  }
  ROS_DEBUG_STREAM_NAMED(kLog, "t " << c.stamp << " state " << setup_.agent().stateSpace().label(c.state) << " greedy "
                                    << actionName(c.greedy) << " recorded " << actionName(c.recorded));
  WF_INFO_WALL_THROTTLE(
      2.0, kLog,
      "bag: " << recorded_.compared() << " steps compared, agreement " << 100.0 * recorded_.agreement() << " %");
  if (comparison_csv_.is_open())
  {
    comparison_csv_ << formatDouble(c.stamp) << ',' << c.state << ",\"" << setup_.agent().stateSpace().label(c.state)
                    << "\"," << actionName(c.greedy) << ',' << actionName(c.recorded) << ',' << (agree ? 1 : 0) << ','
                    << (c.state_matches ? 1 : 0) << '\n';
  }
}

bool BagComparison::ended(const ros::WallTime& now) const
{
  if (arrived_ == 0)
  {
    // A player that died before its first scan (a bag damaged at its start) sends nothing.
    return expected_scans_ > 0 && (now - start_wall_).toSec() > setup_.settings().bag_start_timeout;
  }
  return (now - last_scan_wall_).toSec() > setup_.settings().bag_end_timeout;
}

bool BagComparison::writeReport()
{
  if (report_written_)
  {
    return true;
  }
  report_written_ = true;
  comparison_csv_.close();
  // One scan in a hundred may go missing in transport; a player that died mid-file loses the rest.
  if (expected_scans_ > 0 && arrived_ + expected_scans_ / 100 < expected_scans_)
  {
    // rosbag play ended early: the report would describe a part of the bag as if it were all.
    ROS_ERROR_STREAM_NAMED(kLog, "bag evaluation: " << arrived_ << " of the bag's " << expected_scans_
                                                    << " scans were played: the playback ended early (a bag "
                                                       "damaged mid-file?); no report is written");
    return false;
  }
  ROS_INFO_STREAM_NAMED(kLog, "bag evaluation: " << recorded_.scans() << " scans, " << recorded_.compared()
                                                 << " steps compared (" << recorded_.source() << "), agreement "
                                                 << 100.0 * recorded_.agreement() << " %, "
                                                 << recorded_.stateMismatches() << " state mismatches");
  const std::string report = recorded_.reportYaml(setup_.settings().q_table);
  if (setup_.settings().out.empty())
  {
    ROS_INFO_STREAM_NAMED(kLog, "\n" << report);
    return true;
  }
  try
  {
    writeFileAtomically(setup_.outPath("bag_evaluation.yaml"), report);
    ROS_INFO_STREAM_NAMED(
        kLog, "report: " << setup_.outPath("bag_evaluation.yaml") << ", per step: " << setup_.outPath("bag_steps.csv"));
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  return true;
}

}  // namespace wallfollow_rl

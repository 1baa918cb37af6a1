// The learner and rosbag (docs/rosbag.md): run mode publishes its steps as `transition` messages, so a
// recorded demo carries stamped actions; evaluate mode on a played bag compares the table's
// greedy actions with the recorded ones and reports the agreement and the state visits.
#include <cmath>

#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

void LearnerRos::setUpBag()
{
  if (settings_.wait_for_recorder)
  {
    // Recorded: the counts of what this node publishes go to bag_recorder (docs/rosbag.md).
    std::vector<std::string> topics{ "cmd_vel", "transition" };
    if (settings_.mode_id != LearnerMode::kRun)
    {
      topics.push_back("episode");
    }
    ledger_ = std::make_unique<RecordLedger>(nh_, topics);
  }
  if (settings_.mode_id == LearnerMode::kRun)
  {
    run_reward_ = std::make_unique<Reward>(agent_->config().reward);
    return;
  }
  if (settings_.mode_id != LearnerMode::kEvaluate || !settings_.compare_recorded)
  {
    return;
  }
  recorded_ = std::make_unique<RecordedActions>();
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  recorded_transition_sub_ =
      nh_.subscribe("recorded/transition", 100, &LearnerRos::recordedTransitionCallback, this, hints);
  recorded_cmd_sub_ = nh_.subscribe("recorded/cmd_vel", 100, &LearnerRos::recordedCommandCallback, this, hints);
  if (!settings_.out.empty())
  {
    const std::string path = outPath("bag_steps.csv");
    comparison_csv_.open(path);
    if (!comparison_csv_)
    {
      ROS_ERROR_STREAM_NAMED(kLog, "cannot write " << path << "; the per-step comparison goes to the log only");
    }
    comparison_csv_ << "stamp,state,state_label,greedy,recorded,agree,state_matches\n";
  }
  last_scan_wall_ = ros::WallTime::now();
  ROS_INFO_STREAM_NAMED(kLog, "evaluate: comparing " << settings_.q_table
                                                     << " with the recorded actions (recorded/transition, "
                                                        "recorded/cmd_vel)");
}

void LearnerRos::publishRunTransition(const ScanView& view, const ros::Time& stamp, int action)
{
  const SectorDistances d = agent_->stateSpace().distances(view);
  const int state = agent_->stateSpace().index(agent_->stateSpace().bin(d));
  if (run_has_previous_ && stamp > run_stamp_)
  {
    StepRecord r;
    r.episode = 1;
    r.step = run_step_++;
    r.state = run_state_;
    r.action = run_action_;
    r.reward = (*run_reward_)(run_action_, d.right, d.front, false);
    r.next_state = state;
    r.greedy = true;
    r.d_right = d.right;
    r.d_front = d.front;
    publishTransition(r, stamp);
  }
  run_stamp_ = stamp;
  run_has_previous_ = true;
  run_state_ = state;
  run_action_ = action;
}

void LearnerRos::compareScan(const ScanView& view, const ros::Time& stamp)
{
  last_scan_wall_ = ros::WallTime::now();
  try
  {
    const int state = agent_->stateSpace().stateOf(view);
    for (const ActionComparison& c : recorded_->addScan(stamp.toSec(), state, greedyAction(agent_->table().row(state))))
    {
      logComparison(c);
    }
  }
  catch (const std::exception& e)
  {
    WF_ERROR_WALL_THROTTLE(5.0, kLog, "bad scan ignored: " << e.what());
  }
}

void LearnerRos::recordedTransitionCallback(const Transition::ConstPtr& msg)
{
  if (msg->state >= agent_->stateSpace().numStates() || msg->action >= kNumActions)
  {
    WF_WARN_WALL_THROTTLE(5.0, kLog, "recorded transition with a state or action out of range ignored");
    return;
  }
  for (const ActionComparison& c : recorded_->addTransition(msg->header.stamp.toSec(), msg->state, msg->action))
  {
    logComparison(c);
  }
}

void LearnerRos::recordedCommandCallback(const geometry_msgs::Twist::ConstPtr& msg)
{
  // A stop command (no forward speed) is not one of the five actions.
  if (std::abs(msg->linear.x) < 1e-6)
  {
    return;
  }
  if (const auto c = recorded_->addCommand(nearestAction(msg->angular.z)))
  {
    logComparison(*c);
  }
}

void LearnerRos::logComparison(const ActionComparison& c)
{
  const bool agree = c.greedy == c.recorded;
  if (!c.state_matches)
  {
    WF_WARN_WALL_THROTTLE(5.0, kLog,
                          "a recorded state differs from this table's "
                              << agent_->stateSpace().label(c.state)
                              << ": was the bag recorded with another discretiser?");
  }
  ROS_DEBUG_STREAM_NAMED(kLog, "t " << c.stamp << " state " << agent_->stateSpace().label(c.state) << " greedy "
                                    << actionName(c.greedy) << " recorded " << actionName(c.recorded));
  WF_INFO_WALL_THROTTLE(
      2.0, kLog,
      "bag: " << recorded_->compared() << " steps compared, agreement " << 100.0 * recorded_->agreement() << " %");
  if (comparison_csv_.is_open())
  {
    comparison_csv_ << formatDouble(c.stamp) << ',' << c.state << ",\"" << agent_->stateSpace().label(c.state) << "\","
                    << actionName(c.greedy) << ',' << actionName(c.recorded) << ',' << (agree ? 1 : 0) << ','
                    << (c.state_matches ? 1 : 0) << '\n';
  }
}

bool LearnerRos::bagEnded(const ros::WallTime& now) const
{
  return recorded_->scans() > 0 && (now - last_scan_wall_).toSec() > settings_.bag_end_timeout;
}

void LearnerRos::writeBagReport()
{
  if (!recorded_ || bag_report_written_)
  {
    return;
  }
  bag_report_written_ = true;
  comparison_csv_.close();
  ROS_INFO_STREAM_NAMED(kLog, "bag evaluation: " << recorded_->scans() << " scans, " << recorded_->compared()
                                                 << " steps compared (" << recorded_->source() << "), agreement "
                                                 << 100.0 * recorded_->agreement() << " %, "
                                                 << recorded_->stateMismatches() << " state mismatches");
  const std::string report = recorded_->reportYaml(settings_.q_table);
  if (settings_.out.empty())
  {
    ROS_INFO_STREAM_NAMED(kLog, "\n" << report);
    return;
  }
  try
  {
    writeFileAtomically(outPath("bag_evaluation.yaml"), report);
    ROS_INFO_STREAM_NAMED(kLog,
                          "report: " << outPath("bag_evaluation.yaml") << ", per step: " << outPath("bag_steps.csv"));
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    exit_code_ = 1;
  }
}

}  // namespace wallfollow_rl

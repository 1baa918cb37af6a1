// Train and evaluate modes of the learner (episode_loop.hpp).
#include "episode_loop.hpp"

#include <algorithm>
#include <cstdio>

#include "wallfollow_rl/wall_log.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

EpisodeLoop::EpisodeLoop(ros::NodeHandle nh, LearnerSetup& setup, LearnerOutput& output)
  : nh_(nh),
    setup_(setup),
    output_(output),
    settings_(setup.settings()),
    collisions_(nh, setup.settings()),
    unusable_(setup.agent(), setup.settings().min_scan_returns),
    progress_(setup.settings(), setup.episodesDone() + 1,
              setup.agent().config().episode.time_limit * setup.settings().scan_rate),
    reset_client_(nh),
    next_episode_(setup.episodesDone() + 1),
    episodes_done_(setup.episodesDone())
{}

void EpisodeLoop::subscribe(const ros::TransportHints& hints)
{
  collisions_.subscribe(hints);
}

void EpisodeLoop::connect()
{
  if (learning() && settings_.resume && setup_.training().trained())
  {
    completeFinished();
    return;
  }
  if (settings_.mode_id == LearnerMode::kEvaluate && settings_.compare_recorded)
  {
    bag_ = std::make_unique<BagComparison>(nh_, setup_);
    if (!bag_->start())
    {
      exit_code_ = 1;
      phase_ = Phase::kDone;
      return;
    }
  }
  if (settings_.use_reset)
  {
    reset_client_.connect();
    phase_ = Phase::kConnecting;
  }
  else
  {
    phase_ = Phase::kAwaitingScan;
  }
}

void EpisodeLoop::onTimer(const ros::WallTime& now, const ros::Subscriber& scan_sub)
{
  if (bag_ && phase_ != Phase::kDone && bag_->ended(now))
  {
    writeBagReport();
    phase_ = Phase::kDone;
    return;
  }
  if (!settings_.use_reset || phase_ == Phase::kDone)
  {
    return;
  }
  if (phase_ == Phase::kConnecting)
  {
    // In lockstep a scan or command sent before the other side is connected is lost for good and
    // both sides would wait forever, so nothing starts before both are connected.
    if (!reset_client_.exists() || scan_sub.getNumPublishers() == 0 || collisions_.publishers() == 0 ||
        output_.commandSubscribers() == 0 || !output_.recorderReady())
    {
      WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for the simulator (reset service, scan, collision, cmd_vel)");
      return;
    }
    if (!output_.episodeSubscriberReady())
    {
      WF_INFO_WALL_THROTTLE(5.0, kLog, "waiting for a subscriber of episode (~wait_for_episode_subscriber)");
      return;
    }
    startEpisode();
  }
  else if (phase_ == Phase::kAwaitingScan && (now - reset_wall_).toSec() > settings_.reset_retry)
  {
    ROS_WARN_STREAM_NAMED(kLog, "no scan within " << settings_.reset_retry << " s of the reset; resetting again");
    startEpisode();
  }
  else if (phase_ == Phase::kRunning && settings_.lockstep && output_.commandOutstanding() &&
           (now - output_.lastCommandWall()).toSec() > settings_.reset_retry)
  {
    // A lockstep simulator waits for the command forever; if it was lost (a connection that broke
    // and came back), sending it again is the only way on. Seen once in many runs under load.
    ROS_WARN_STREAM_NAMED(kLog,
                          "no scan within " << settings_.reset_retry << " s of the last command; sending it again");
    output_.resendCommand();
  }
}

void EpisodeLoop::ignoreBefore(const ros::Time& stamp)
{
  ignore_before_ = stamp;
  collisions_.ignoreBefore(stamp);
}

bool EpisodeLoop::requestReset()
{
  ros::Time stamp;
  if (!reset_client_.reset(setup_.starts(), next_episode_, &stamp))
  {
    return false;
  }
  ignoreBefore(stamp);
  return true;
}

void EpisodeLoop::startEpisode()
{
  setup_.agent().beginEpisode(next_episode_, settings_.episodes);
  collisions_.clear();
  if (!requestReset())
  {
    phase_ = Phase::kConnecting;
    return;
  }
  reset_wall_ = ros::WallTime::now();
  if (first_reset_wall_.isZero())
  {
    first_reset_wall_ = reset_wall_;
  }
  phase_ = Phase::kAwaitingScan;
}

void EpisodeLoop::handleScan(const sensor_msgs::LaserScan& msg)
{
  if (bag_)
  {
    bag_->scanArrived();
  }
  if (phase_ == Phase::kDone || phase_ == Phase::kConnecting)
  {
    return;
  }
  const ros::Time stamp = msg.header.stamp;
  if (!resent_.isNew(stamp))
  {
    return;
  }
  output_.commandAnswered();
  if (simulatorRestarted(stamp))
  {
    return;
  }
  const ScanView view = scanViewOf(msg);
  if (settings_.use_reset && stamp < ignore_before_)
  {
    return;
  }
  Agent& agent = setup_.agent();
  if (!unusable_.usable(view, stamp))
  {
    if (!agent.episodeRunning())
    {
      output_.publishStop();
      return;
    }
    // No state can be read: the episode ends without an update (as in the in-process trainer),
    // and the reset that follows stops the robot (without resets, the stop command does).
    agent.abortEpisode(EndReason::kUnusableScan);
    if (!settings_.use_reset)
    {
      output_.publishStop();
    }
    output_.publishEpisode(agent.summary(), stamp);
    endEpisode();
    return;
  }
  if (bag_)
  {
    bag_->compareScan(view, stamp);
  }
  if (phase_ == Phase::kAwaitingScan && !settings_.use_reset)
  {
    agent.beginEpisode(next_episode_, settings_.episodes);
  }
  phase_ = Phase::kRunning;
  const bool collided = collisions_.collidedAt(stamp, view);
  const StepResult result = agent.step(view, stamp.toSec(), collided);
  if (result.has_record)
  {
    ++total_steps_;
    output_.publishTransition(result.record, stamp);
  }
  if (!result.episodeOver())
  {
    output_.publishCommand(result.action);
    return;
  }
  output_.publishEpisode(agent.summary(), stamp);
  endEpisode();
}

bool EpisodeLoop::simulatorRestarted(const ros::Time& stamp)
{
  const bool went_back = have_scan_stamp_ && stamp < last_scan_stamp_;
  const ros::Time before = last_scan_stamp_;
  have_scan_stamp_ = true;
  last_scan_stamp_ = stamp;
  if (!went_back || !settings_.use_reset)
  {
    return false;
  }
  // A simulator started again under this node begins at t=0 with a fresh world: every scan of it
  // would be older than the last reset and ignored, and both sides would wait for each other.
  ROS_WARN_STREAM_NAMED(kLog, "the simulator's clock went back from t=" << before << " to t=" << stamp
                                                                        << ": it was restarted; episode "
                                                                        << next_episode_ << " starts again");
  ignoreBefore(ros::Time());
  phase_ = Phase::kConnecting;
  return true;
}

void EpisodeLoop::endEpisode()
{
  const EpisodeSummary& s = setup_.agent().summary();
  episodes_done_ = s.episode;
  next_episode_ = s.episode + 1;
  try
  {
    if (learning())
    {
      setup_.training().episodeEnded(s);
    }
    else if (setup_.csv())
    {
      setup_.csv()->write(s);
    }
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    exit_code_ = 1;
    phase_ = Phase::kDone;
    return;
  }
  const bool last = next_episode_ > settings_.episodes;
  progress_.report(s, episodes_done_, total_steps_, last);
  if (last)
  {
    finish();
  }
  else if (settings_.use_reset)
  {
    startEpisode();
  }
  else
  {
    phase_ = Phase::kAwaitingScan;
  }
}

void EpisodeLoop::finish()
{
  phase_ = Phase::kDone;
  if (!learning())
  {
    writeBagReport();
    ROS_INFO_STREAM_NAMED(kLog, "evaluation finished after " << episodes_done_ << " episodes");
    return;
  }
  const std::string table = setup_.outPath("q_table.yaml");
  if (!saveFinalTables())
  {
    exit_code_ = 1;
    return;
  }
  // The steps/s figure is taken before the selection, which drives in-process, not over ROS.
  const ros::WallTime trained = ros::WallTime::now();
  if (!select())
  {
    exit_code_ = 1;
    return;
  }
  // From the first reset to the last step: the figure bench/lockstep_table.py reads.
  const double wall = std::max(1e-9, (trained - first_reset_wall_).toSec());
  char rate[96];
  std::snprintf(rate, sizeof(rate), "%ld steps in %.3f s wall = %.0f steps/s", total_steps_, wall, total_steps_ / wall);
  ROS_INFO_STREAM_NAMED(
      kLog, "training finished after " << episodes_done_ << " episodes (" << rate << "); table saved to " << table);
  if (settings_.lockstep)
  {
    reportContactWaits();
  }
}

bool EpisodeLoop::saveFinalTables()
{
  try
  {
    setup_.training().writeLastTable();
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  return true;
}

bool EpisodeLoop::select()
{
  TrainingRun& training = setup_.training();
  if (!training.selects())
  {
    return true;
  }
  ROS_INFO_STREAM_NAMED(kLog, "checkpoint selection: driving the kept checkpoints on " << settings_.select_worlds);
  try
  {
    ROS_INFO_STREAM_NAMED(kLog, "selected: " << training.choose().metadata.selection);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, e.what());
    return false;
  }
  return true;
}

void EpisodeLoop::completeFinished()
{
  phase_ = Phase::kDone;
  const std::string out = settings_.out;
  if (setup_.training().finalTableWritten())
  {
    ROS_INFO_STREAM_NAMED(kLog, "training in " << out << " already finished after " << episodes_done_ << " of "
                                               << settings_.episodes
                                               << " episodes: nothing to train, every file left as it is");
    return;
  }
  // Killed after the last episode's checkpoint, before the final table (or the selection) was written.
  ROS_INFO_STREAM_NAMED(kLog, "training in " << out << " finished after " << episodes_done_
                                             << " episodes but its final table was not written: writing it");
  if (!saveFinalTables() || !select())
  {
    exit_code_ = 1;
    return;
  }
  ROS_INFO_STREAM_NAMED(kLog, "training finished after " << episodes_done_ << " episodes; table saved to "
                                                         << setup_.outPath("q_table.yaml"));
}

void EpisodeLoop::reportContactWaits() const
{
  const CollisionTracker::WaitStats& w = collisions_.waits();
  char line[256];
  std::snprintf(line, sizeof(line),
                "lockstep: %ld of %ld scans waited for a contact in flight (%ld in vain, %.3f s wall); %ld contacts, "
                "their scans' closest return %.3f m from the body at most (~contact_margin %.3f m)",
                w.scans, total_steps_, w.in_vain, w.wall, w.contacts, w.contact_clearance, settings_.contact_margin);
  ROS_INFO_STREAM_NAMED(kLog, line);
}

void EpisodeLoop::stopOnSignal()
{
  if (!learning())
  {
    writeBagReport();
    return;
  }
  Agent& agent = setup_.agent();
  const bool running = phase_ == Phase::kRunning;
  if (running)
  {
    agent.abortEpisode(EndReason::kShutdown);
  }
  phase_ = Phase::kDone;
  const std::string table = setup_.outPath("q_table.yaml");
  try
  {
    // Labelled with the last finished episode, so without the interrupted one's updates: its
    // resume runs that episode again from the table as it was.
    setup_.training().stopDuring(running ? &agent.summary() : nullptr);
    std::fprintf(stderr, "\n[learner] interrupted after %d finished episodes; table saved to %s\n", episodes_done_,
                 table.c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "\n[learner] %s\n", e.what());
    exit_code_ = 1;
  }
}

void EpisodeLoop::writeBagReport()
{
  if (bag_ && !bag_->writeReport())
  {
    exit_code_ = 1;
  }
}

}  // namespace wallfollow_rl

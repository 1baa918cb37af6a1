#include "wallfollow_rl/sample_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wallfollow_rl/evaluation_report.hpp"

namespace wallfollow_rl
{
namespace
{
// Below the TurtleBot3's 1.82 rad/s limit, so that the ground truth shows the command unclamped.
constexpr double kUnclampedRate = 1.75;
}  // namespace

SamplePairing::SamplePairing(bool lockstep, double reset_speed, EvaluationFactory make_evaluation)
  : lockstep_(lockstep), reset_speed_(reset_speed), make_evaluation_(std::move(make_evaluation))
{
  evaluation_ = make_evaluation_();
}

void SamplePairing::addScan(double t, double d_right)
{
  if (!lockstep_ && !scans_.empty())
  {
    scans_.back().has_cmd = have_cmd_;
    scans_.back().cmd = last_cmd_;
  }
  if (!have_scan_)
  {
    // Commands queued so far answered scans from before the evaluation.
    cmds_.clear();
    have_scan_ = true;
  }
  ScanRecord record;
  record.t = t;
  record.d_right = d_right;
  scans_.push_back(record);
}

void SamplePairing::addPose(double t, double x, double y, double yaw)
{
  poses_.push_back(PoseRecord{ t, x, y, yaw });
}

void SamplePairing::addCommand(double v, double w, bool queued)
{
  last_cmd_ = Command{ v, w };
  have_cmd_ = true;
  if (queued)
  {
    cmds_.push_back(last_cmd_);
    cmd_log_.push_back(last_cmd_);
  }
}

bool SamplePairing::addCollision(const TimedCollision& collision)
{
  const double last_t = samples_.empty() ? -1.0 : samples_.back().sample.t;
  if (collision.t <= last_t + kStampTolerance)
  {
    collision_log_.push_back(collision);
    replay();
    return true;
  }
  collisions_.push_back(collision);
  return false;
}

void SamplePairing::clearPending()
{
  scans_.clear();
  cmds_.clear();
  cmd_log_.clear();
  have_scan_ = false;
}

bool SamplePairing::poseAt(double t, PoseRecord* pose) const
{
  // The newest pose stamped at or before t, once a pose at or after t proves none better follows.
  const PoseRecord* best = nullptr;
  bool seen_later = false;
  for (const PoseRecord& p : poses_)
  {
    if (p.t <= t + kStampTolerance)
    {
      best = &p;
    }
    if (p.t >= t - kStampTolerance)
    {
      seen_later = true;
      break;
    }
  }
  if (!seen_later || best == nullptr)
  {
    return false;
  }
  *pose = *best;
  return true;
}

void SamplePairing::feedCollisionsUpTo(double t)
{
  while (!collisions_.empty() && collisions_.front().t <= t + kStampTolerance)
  {
    const TimedCollision& c = collisions_.front();
    evaluation_->addCollision(c.t, c.x, c.y, c.wall);
    collision_log_.push_back(c);
    collisions_.pop_front();
  }
}

void SamplePairing::replay()
{
  // A collision came in after samples later than its stamp: score the run again from the start,
  // in time order as assemble() does, so that the collision ends the run (or fails the behaviour)
  // at the first sample stamped at or after it.
  std::stable_sort(collision_log_.begin(), collision_log_.end(),
                   [](const TimedCollision& a, const TimedCollision& b) { return a.t < b.t; });
  evaluation_ = make_evaluation_();
  std::size_t next_collision = 0;
  std::size_t kept = 0;
  while (kept < samples_.size() && !evaluation_->done())
  {
    const EvaluationSample& s = samples_[kept].sample;
    for (; next_collision < collision_log_.size() && collision_log_[next_collision].t <= s.t + kStampTolerance;
         ++next_collision)
    {
      const TimedCollision& c = collision_log_[next_collision];
      evaluation_->addCollision(c.t, c.x, c.y, c.wall);
    }
    evaluation_->addSample(s);
    ++kept;
  }
  samples_.resize(kept);
  if (kept > 0)
  {
    last_sample_w_ = samples_.back().sample.w;
  }
}

CommandAlignment SamplePairing::realignCommands(int max_shift)
{
  const std::size_t n = samples_.size();
  std::vector<double> t(n);
  std::vector<double> yaw(n);
  std::vector<long> index(n);
  std::vector<double> w(cmd_log_.size());
  std::vector<bool> usable(n > 0 ? n - 1 : 0);
  const double first_collision =
      collision_log_.empty() ? std::numeric_limits<double>::infinity() : collision_log_.front().t;
  for (std::size_t i = 0; i < n; ++i)
  {
    const EvaluationSample& s = samples_[i].sample;
    t[i] = s.t;
    yaw[i] = s.yaw;
    index[i] = samples_[i].cmd_index;
    if (i + 1 < n)
    {
      const EvaluationSample& e = samples_[i + 1].sample;
      const double dt = e.t - s.t;
      const double rate = std::atan2(std::sin(e.yaw - s.yaw), std::cos(e.yaw - s.yaw)) / dt;
      // Contact, resets and the simulator's clamp hide the command.
      usable[i] = e.t < first_collision && std::hypot(e.x - s.x, e.y - s.y) <= reset_speed_ * dt &&
                  std::fabs(rate) < kUnclampedRate;
    }
  }
  for (std::size_t k = 0; k < cmd_log_.size(); ++k)
  {
    w[k] = cmd_log_[k].w;
  }
  const CommandAlignment a = alignCommands(t, yaw, index, w, usable, max_shift);
  if (a.shift == 0)
  {
    return a;
  }
  for (PairedSample& r : samples_)
  {
    const long k = r.cmd_index < 0 ? -1 : r.cmd_index + a.shift;
    r.commanded = k >= 0 && k < static_cast<long>(cmd_log_.size());
    r.cmd_index = r.commanded ? k : -1;
    if (r.commanded)
    {
      r.sample.v = cmd_log_[static_cast<std::size_t>(k)].v;
      r.sample.w = cmd_log_[static_cast<std::size_t>(k)].w;
    }
  }
  // Samples left without a command hold the next known one, so they add no switches.
  for (std::size_t i = samples_.size(); i-- > 1;)
  {
    if (!samples_[i - 1].commanded)
    {
      samples_[i - 1].sample.v = samples_[i].sample.v;
      samples_[i - 1].sample.w = samples_[i].sample.w;
    }
  }
  replay();
  return a;
}

void SamplePairing::assemble(bool flush)
{
  // A sample is complete when the next scan is in (by then its collision and ground truth have
  // arrived, and in lockstep its command, unless a reset replaced it).
  while (!evaluation_->done() && (scans_.size() >= 2 || (flush && !scans_.empty())))
  {
    const ScanRecord& scan = scans_.front();
    PoseRecord pose;
    if (!poseAt(scan.t, &pose))
    {
      if (!flush)
      {
        return;
      }
      if (poses_.empty())
      {
        break;
      }
      pose = poses_.back();
    }
    PairedSample record;
    record.exact_pose = std::fabs(pose.t - scan.t) <= kStampTolerance;
    EvaluationSample& sample = record.sample;
    sample.t = scan.t;
    sample.x = pose.x;
    sample.y = pose.y;
    sample.yaw = pose.yaw;
    sample.d_right = scan.d_right;
    bool commanded = false;
    if (lockstep_)
    {
      PoseRecord next;
      const bool reset_next = scans_.size() >= 2 && poseAt(scans_[1].t, &next) &&
                              std::hypot(next.x - pose.x, next.y - pose.y) > reset_speed_ * (scans_[1].t - scan.t);
      if (!reset_next && !cmds_.empty())
      {
        sample.v = cmds_.front().v;
        sample.w = cmds_.front().w;
        record.cmd_index = static_cast<long>(cmd_log_.size() - cmds_.size());
        cmds_.pop_front();
        commanded = true;
      }
      else if (!reset_next && !flush)
      {
        return;  // its command is still on its way
      }
    }
    else if (scan.has_cmd)
    {
      sample.v = scan.cmd.v;
      sample.w = scan.cmd.w;
      commanded = true;
    }
    if (!commanded)
    {
      // No command of its own: holding the previous w does not count as a switch.
      sample.w = last_sample_w_;
    }
    record.commanded = commanded;
    if (!samples_.empty() && !(sample.t > samples_.back().sample.t))
    {
      // Cannot happen with one simulator per namespace; a second clock source would cause it.
      ++out_of_order_;
      scans_.pop_front();
      continue;
    }
    last_sample_w_ = sample.w;
    feedCollisionsUpTo(sample.t);
    evaluation_->addSample(sample);
    samples_.push_back(record);
    scans_.pop_front();
    while (poses_.size() > 1 && poses_[1].t <= sample.t + kStampTolerance)
    {
      poses_.pop_front();
    }
  }
}

void SamplePairing::writeTrajectory(std::ostream& out) const
{
  std::size_t c = 0;
  double previous = -std::numeric_limits<double>::infinity();
  for (const PairedSample& r : samples_)
  {
    bool collided = false;
    for (; c < collision_log_.size() && collision_log_[c].t <= r.sample.t + kStampTolerance; ++c)
    {
      collided = collided || collision_log_[c].t > previous + kStampTolerance;
    }
    writeTrajectoryRow(out, r.sample, collided);
    previous = r.sample.t;
  }
}

}  // namespace wallfollow_rl

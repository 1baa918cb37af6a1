// The evaluator's sample pairing, ROS-free: four streams that arrive independently (scans, ground
// truth poses, commands, collisions) become time-ordered evaluation samples, one per scan with the
// pose of its stamp and the command that answered it, fed to an Evaluation as soon as each is
// complete. A collision that arrives after later samples scores the run again from the start; in
// lockstep, commands paired a few places off (a late command connection) are re-paired from the
// ground truth. The evaluator node only converts messages and decides what counts.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "wallfollow_rl/command_alignment.hpp"
#include "wallfollow_rl/evaluation.hpp"

namespace wallfollow_rl
{

// One sample with how it was made.
struct PairedSample
{
  EvaluationSample sample;
  bool commanded = false;   // had a command of its own
  bool exact_pose = false;  // ground truth of the scan's own stamp
  long cmd_index = -1;      // position of its command among the queued commands
};

struct TimedCollision
{
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  std::string wall;
};

class SamplePairing
{
public:
  // Streams are matched by stamp; the simulator stamps ground truth and scan of one step alike.
  static constexpr double kStampTolerance = 1e-6;
  using EvaluationFactory = std::function<std::unique_ptr<Evaluation>()>;

  // `lockstep`: every scan is answered by one command, in order; otherwise a scan's command is the
  // one in force when the next scan arrives. `reset_speed` (m/s): faster displacements between
  // two samples are resets. `make_evaluation` gives a fresh, configured Evaluation (now, and
  // again whenever the run is scored again).
  SamplePairing(bool lockstep, double reset_speed, EvaluationFactory make_evaluation);

  void addScan(double t, double d_right);
  void addPose(double t, double x, double y, double yaw);
  // A command; `queued` ones answer scans (lockstep) and are the ones counted and re-paired, the
  // others only set the command in force (real time). The first scan drops commands queued before it.
  void addCommand(double v, double w, bool queued);
  // True when the collision arrived after a later sample, so that the run was scored again.
  bool addCollision(const TimedCollision& collision);
  // Turns buffered messages into samples while everything a sample needs has arrived; with
  // `flush`, also the last scans (end of the run).
  void assemble(bool flush);
  // Lockstep: the pairing of commands with samples shifted to fit the ground truth's turn rates
  // (up to `max_shift` places), the run scored again when it moved. Returns the alignment found.
  CommandAlignment realignCommands(int max_shift);
  // Forgets the scans and commands not yet paired (the robot was placed again).
  void clearPending();

  Evaluation& evaluation()
  {
    return *evaluation_;
  }
  const Evaluation& evaluation() const
  {
    return *evaluation_;
  }
  bool done() const
  {
    return evaluation_->done();
  }
  const std::vector<PairedSample>& samples() const
  {
    return samples_;
  }
  // Every collision fed to the evaluation so far, in time order after a re-scoring.
  const std::vector<TimedCollision>& collisions() const
  {
    return collision_log_;
  }
  std::size_t pendingCommands() const
  {
    return cmds_.size();
  }
  // Scans dropped because they were not later than the last sample (two clock sources).
  std::size_t outOfOrderScans() const
  {
    return out_of_order_;
  }
  // trajectory.csv rows, one per sample, with its collision flag.
  void writeTrajectory(std::ostream& out) const;

private:
  struct Command
  {
    double v = 0.0;
    double w = 0.0;
  };
  struct ScanRecord
  {
    double t = 0.0;
    double d_right = 0.0;
    bool has_cmd = false;  // real time: the command in force when the next scan arrived
    Command cmd;
  };
  struct PoseRecord
  {
    double t = 0.0;
    double x = 0.0;
    double y = 0.0;
    double yaw = 0.0;
  };

  bool poseAt(double t, PoseRecord* pose) const;
  void feedCollisionsUpTo(double t);
  void replay();

  bool lockstep_;
  double reset_speed_;
  EvaluationFactory make_evaluation_;
  std::unique_ptr<Evaluation> evaluation_;
  std::deque<ScanRecord> scans_;
  std::deque<PoseRecord> poses_;
  std::deque<Command> cmds_;               // queued, not yet paired (lockstep)
  std::vector<Command> cmd_log_;           // every queued command, in arrival order
  std::deque<TimedCollision> collisions_;  // not yet fed
  std::vector<TimedCollision> collision_log_;
  std::vector<PairedSample> samples_;
  bool have_scan_ = false;
  bool have_cmd_ = false;
  Command last_cmd_;
  double last_sample_w_ = 0.0;
  std::size_t out_of_order_ = 0;
};

}  // namespace wallfollow_rl

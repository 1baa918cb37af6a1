// Scores one greedy run of a controller from ground truth (docs/evaluation.md): behaviour success, laps,
// time in the distance band, distance error, speed along the wall, collisions and action switches.
// ROS-free: the node feeds it samples and collision events in simulated-time order; regions come
// in as predicates so that this file does not depend on the world loader.
//
// Metric definitions (all times are simulated seconds, all distances metres):
// - A sample i is taken at each scan: time t_i, ground-truth pose (x_i, y_i, yaw_i) of
//   base_footprint, right distance d_i (right-sector minimum of the scan over [245°, 335°]) and
//   the command (v_i, w_i) the controller answered that scan with.
// - Interval i is [t_i, t_{i+1}]; its length dt_i and displacement s_i = |p_{i+1} - p_i| belong to
//   sample i (the pose reached is the effect of command i). The last sample opens no interval.
// - A reset jump is an interval whose displacement is faster than `reset_speed` (the simulator
//   placed the robot elsewhere); it adds time but no distance and restarts lap progress.
// - distance          = sum of s_i over intervals that are not reset jumps.
// - band_share        = sum of dt_i with band_low <= d_i <= band_high, divided by the sum of dt_i.
// - mean_abs_error    = sum(dt_i * |d_i - d_w|) / sum(dt_i);  rms_error = sqrt(sum(dt_i *
//                       (d_i - d_w)^2) / sum(dt_i)). Time-weighted, over all intervals.
// - along_wall_speed  = sum of s_i with d_i < along_wall_max divided by the sum of their dt_i
//                       (NaN when the robot never was that close to a wall).
// - collisions        = collision events (contact begins) stamped in the run;
//   collisions_per_100m = 100 * collisions / distance (0 with no collision, +inf with collisions
//   but no distance).
// - switches          = samples i > 0 with |w_i - w_{i-1}| > switch_threshold;
//   switches_per_metre = switches / distance (NaN with no distance).
// - lap: the first lap checkpoint the robot enters anchors the lap; a lap is complete when the
//   robot, after entering every other checkpoint in cyclic order (entries out of order are
//   ignored), enters the anchor again. Laps chain (the end of one is the start of the next).
//   laps_before_collision counts the laps completed before the first collision.
// - behaviour (when a task is set): success when the goal region contains the ground-truth
//   position at a sample with t - t_0 <= time_limit and no collision has happened before.
//   Otherwise the outcome is "collision", "time_limit" or "not_reached" (the run ended first).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace wallfollow_rl
{

// An area of the world, as a point test in world coordinates (m).
struct EvaluationRegion
{
  std::string name;
  std::function<bool(double x, double y)> contains;
};

// When the evaluation is over. A value of 0 (or false) disables that condition.
struct StopConditions
{
  double duration = 0.0;      // s of simulated time after the first sample
  int laps = 0;               // laps completed
  bool on_goal = true;        // the task's goal region reached
  bool on_time_limit = true;  // the task's time limit passed
  bool on_collision = true;   // a collision
};

struct EvaluationConfig
{
  double wall_distance = 0.5;  // d_w (m)
  double band_low = 0.45;      // good band (m), inclusive
  double band_high = 0.55;
  double along_wall_max = 1.0;     // right distance below which the robot follows a wall (m)
  double switch_threshold = 1e-6;  // change of commanded w that counts as a switch (rad/s)
  // Far above the robot's 0.26 m/s limit: only a reset moves the robot this fast.
  double reset_speed = 1.0;  // m/s
  StopConditions stop;
};

// A behaviour check: reach `goal` within `time_limit` s without a collision.
struct EvaluationTask
{
  std::string behaviour;
  EvaluationRegion goal;
  double time_limit = 0.0;  // s; <= 0 means no limit
};

struct EvaluationSample
{
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double d_right = 0.0;
  double v = 0.0;
  double w = 0.0;
};

struct EvaluationMetrics
{
  std::size_t samples = 0;
  double start_time = 0.0;
  double end_time = 0.0;
  double duration = 0.0;
  double distance = 0.0;
  std::size_t resets = 0;
  double band_share = 0.0;
  double mean_abs_error = 0.0;
  double rms_error = 0.0;
  double along_wall_time = 0.0;
  double along_wall_distance = 0.0;
  double along_wall_speed = 0.0;
  std::size_t collisions = 0;
  double first_collision_time = 0.0;  // NaN without a collision
  double collisions_per_100m = 0.0;
  std::size_t switches = 0;
  double switches_per_metre = 0.0;
  std::size_t laps = 0;
  std::size_t laps_before_collision = 0;
  std::vector<double> lap_times;  // s per completed lap
  bool has_task = false;
  std::string behaviour;
  bool success = false;
  double goal_time = 0.0;   // s after the start; NaN when not reached or no task
  std::string outcome;      // success | collision | time_limit | not_reached ("" without task)
  std::string stop_reason;  // goal | collision | time_limit | duration | laps ("" if running)
};

class Evaluation
{
public:
  // Throws std::invalid_argument for an inconsistent configuration (band, negative limits).
  explicit Evaluation(const EvaluationConfig& config = EvaluationConfig());

  // Throws std::invalid_argument for a task without a goal predicate.
  void setTask(const EvaluationTask& task);
  // Checkpoints of a lap in visiting order (at least one, each with a predicate).
  void setLap(const std::vector<EvaluationRegion>& checkpoints);

  // Samples must come in increasing time; an older or repeated sample throws std::invalid_argument.
  void addSample(const EvaluationSample& sample);
  // A contact began at time t (counted once per event) at the robot pose (x, y).
  void addCollision(double t, double x, double y, const std::string& wall);

  // True once a stop condition holds; reason in metrics().stop_reason.
  bool done() const
  {
    return !stop_reason_.empty();
  }
  // Folds in what is known so far; callable at any time.
  EvaluationMetrics metrics() const;
  const EvaluationConfig& config() const
  {
    return config_;
  }

private:
  void advanceLap(const EvaluationSample& sample);
  void checkStop(double t);
  void stop(const std::string& reason);

  EvaluationConfig config_;
  bool has_task_ = false;
  EvaluationTask task_;
  std::vector<EvaluationRegion> lap_;

  bool have_last_ = false;
  EvaluationSample last_;
  std::size_t samples_ = 0;
  double start_time_ = 0.0;

  double total_time_ = 0.0;
  double band_time_ = 0.0;
  double abs_error_integral_ = 0.0;
  double sq_error_integral_ = 0.0;
  double distance_ = 0.0;
  double along_time_ = 0.0;
  double along_distance_ = 0.0;
  std::size_t resets_ = 0;
  std::size_t switches_ = 0;

  std::size_t collisions_ = 0;
  double first_collision_time_ = 0.0;

  int lap_anchor_ = -1;  // checkpoint index that starts a lap, -1 before the first entry
  int lap_next_ = -1;    // checkpoint expected next
  int lap_inside_ = -1;  // checkpoint containing the last sample, -1 for none
  double lap_start_time_ = 0.0;
  std::vector<double> lap_times_;
  std::size_t laps_before_collision_ = 0;

  bool goal_reached_ = false;
  double goal_time_ = 0.0;
  std::string stop_reason_;
};

// Right-sector bounds the evaluation (and the learner's state) use for d, in degrees.
constexpr double kRightSectorFromDeg = 245.0;
constexpr double kRightSectorToDeg = 335.0;

}  // namespace wallfollow_rl

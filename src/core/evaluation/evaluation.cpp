#include "wallfollow_rl/evaluation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool finite(double v)
{
  return std::isfinite(v);
}
}  // namespace

Evaluation::Evaluation(const EvaluationConfig& config) : config_(config)
{
  if (!finite(config.band_low) || !finite(config.band_high) || config.band_low > config.band_high)
  {
    throw std::invalid_argument("evaluation band_low must not exceed band_high");
  }
  if (!finite(config.wall_distance) || config.wall_distance <= 0.0)
  {
    throw std::invalid_argument("evaluation wall_distance must be positive");
  }
  if (!(config.reset_speed > 0.0) || !(config.switch_threshold >= 0.0) || !(config.along_wall_max > 0.0))
  {
    throw std::invalid_argument("evaluation reset_speed and along_wall_max must be positive, switch_threshold >= 0");
  }
  if (!(config.stop.duration >= 0.0) || config.stop.laps < 0)
  {
    throw std::invalid_argument("evaluation stop duration and laps must not be negative");
  }
}

void Evaluation::setTask(const EvaluationTask& task)
{
  if (!task.goal.contains)
  {
    throw std::invalid_argument("evaluation task '" + task.behaviour + "' has no goal region");
  }
  task_ = task;
  has_task_ = true;
}

void Evaluation::setLap(const std::vector<EvaluationRegion>& checkpoints)
{
  if (checkpoints.empty())
  {
    throw std::invalid_argument("evaluation lap needs at least one checkpoint");
  }
  for (const EvaluationRegion& r : checkpoints)
  {
    if (!r.contains)
    {
      throw std::invalid_argument("evaluation lap checkpoint '" + r.name + "' has no region");
    }
  }
  lap_ = checkpoints;
  lap_anchor_ = lap_next_ = lap_inside_ = -1;
}

void Evaluation::addSample(const EvaluationSample& s)
{
  if (!finite(s.t) || !finite(s.x) || !finite(s.y))
  {
    throw std::invalid_argument("evaluation sample has a non-finite time or position");
  }
  if (have_last_ && !(s.t > last_.t))
  {
    throw std::invalid_argument("evaluation samples must come in increasing time");
  }
  if (!have_last_)
  {
    start_time_ = s.t;
  }
  else
  {
    const double dt = s.t - last_.t;
    const double step = std::hypot(s.x - last_.x, s.y - last_.y);
    const double error = last_.d_right - config_.wall_distance;
    total_time_ += dt;
    abs_error_integral_ += dt * std::fabs(error);
    sq_error_integral_ += dt * error * error;
    if (last_.d_right >= config_.band_low && last_.d_right <= config_.band_high)
    {
      band_time_ += dt;
    }
    const bool jump = step > config_.reset_speed * dt;
    if (jump)
    {
      ++resets_;
      // The robot did not drive there: lap progress from before the reset does not count.
      lap_anchor_ = lap_next_ = lap_inside_ = -1;
    }
    else
    {
      distance_ += step;
      if (last_.d_right < config_.along_wall_max)
      {
        along_time_ += dt;
        along_distance_ += step;
      }
    }
    if (std::fabs(s.w - last_.w) > config_.switch_threshold)
    {
      ++switches_;
    }
  }
  last_ = s;
  have_last_ = true;
  ++samples_;

  advanceLap(s);
  if (has_task_ && !goal_reached_ && collisions_ == 0 && task_.goal.contains(s.x, s.y))
  {
    const double elapsed = s.t - start_time_;
    if (task_.time_limit <= 0.0 || elapsed <= task_.time_limit)
    {
      goal_reached_ = true;
      goal_time_ = elapsed;
    }
  }
  checkStop(s.t);
}

void Evaluation::addCollision(double t, double /*x*/, double /*y*/, const std::string& /*wall*/)
{
  if (collisions_ == 0)
  {
    first_collision_time_ = t;
    laps_before_collision_ = lap_times_.size();
  }
  ++collisions_;
  checkStop(have_last_ ? last_.t : t);
}

void Evaluation::advanceLap(const EvaluationSample& s)
{
  if (lap_.empty())
  {
    return;
  }
  int inside = -1;
  for (std::size_t i = 0; i < lap_.size(); ++i)
  {
    if (lap_[i].contains(s.x, s.y))
    {
      inside = static_cast<int>(i);
      break;
    }
  }
  const bool entered = inside >= 0 && inside != lap_inside_;
  lap_inside_ = inside;
  if (!entered)
  {
    return;
  }
  const int n = static_cast<int>(lap_.size());
  if (lap_anchor_ < 0)
  {
    lap_anchor_ = inside;
    lap_next_ = (inside + 1) % n;
    lap_start_time_ = s.t;
    return;
  }
  if (inside != lap_next_)
  {
    return;
  }
  if (inside == lap_anchor_)
  {
    lap_times_.push_back(s.t - lap_start_time_);
    lap_start_time_ = s.t;
    if (collisions_ == 0)
    {
      laps_before_collision_ = lap_times_.size();
    }
  }
  lap_next_ = (inside + 1) % n;
}

void Evaluation::checkStop(double t)
{
  if (done())
  {
    return;
  }
  const StopConditions& stop_if = config_.stop;
  if (stop_if.on_collision && collisions_ > 0)
  {
    stop("collision");
  }
  else if (has_task_ && stop_if.on_goal && goal_reached_)
  {
    stop("goal");
  }
  else if (has_task_ && stop_if.on_time_limit && task_.time_limit > 0.0 && have_last_ &&
           t - start_time_ >= task_.time_limit)
  {
    stop("time_limit");
  }
  else if (stop_if.laps > 0 && lap_times_.size() >= static_cast<std::size_t>(stop_if.laps))
  {
    stop("laps");
  }
  else if (stop_if.duration > 0.0 && have_last_ && t - start_time_ >= stop_if.duration)
  {
    stop("duration");
  }
}

void Evaluation::stop(const std::string& reason)
{
  stop_reason_ = reason;
}

EvaluationMetrics Evaluation::metrics() const
{
  EvaluationMetrics m;
  m.samples = samples_;
  m.start_time = have_last_ ? start_time_ : kNaN;
  m.end_time = have_last_ ? last_.t : kNaN;
  m.duration = total_time_;
  m.distance = distance_;
  m.resets = resets_;
  m.band_share = total_time_ > 0.0 ? band_time_ / total_time_ : kNaN;
  m.mean_abs_error = total_time_ > 0.0 ? abs_error_integral_ / total_time_ : kNaN;
  m.rms_error = total_time_ > 0.0 ? std::sqrt(sq_error_integral_ / total_time_) : kNaN;
  m.along_wall_time = along_time_;
  m.along_wall_distance = along_distance_;
  m.along_wall_speed = along_time_ > 0.0 ? along_distance_ / along_time_ : kNaN;
  m.collisions = collisions_;
  m.first_collision_time = collisions_ > 0 ? first_collision_time_ : kNaN;
  if (collisions_ == 0)
  {
    m.collisions_per_100m = 0.0;
  }
  else
  {
    m.collisions_per_100m = distance_ > 0.0 ? 100.0 * static_cast<double>(collisions_) / distance_
                                            : std::numeric_limits<double>::infinity();
  }
  m.switches = switches_;
  m.switches_per_metre = distance_ > 0.0 ? static_cast<double>(switches_) / distance_ : kNaN;
  m.laps = lap_times_.size();
  m.laps_before_collision = collisions_ > 0 ? laps_before_collision_ : lap_times_.size();
  m.lap_times = lap_times_;
  m.has_task = has_task_;
  m.goal_time = kNaN;
  m.stop_reason = stop_reason_;
  if (has_task_)
  {
    m.behaviour = task_.behaviour;
    m.success = goal_reached_;
    m.goal_time = goal_reached_ ? goal_time_ : kNaN;
    if (goal_reached_)
    {
      m.outcome = "success";
    }
    else if (collisions_ > 0)
    {
      m.outcome = "collision";
    }
    else if (task_.time_limit > 0.0 && have_last_ && last_.t - start_time_ >= task_.time_limit)
    {
      m.outcome = "time_limit";
    }
    else
    {
      m.outcome = "not_reached";
    }
  }
  return m;
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/in_process_trainer.hpp"

#include <stdexcept>
#include <utility>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

void checkScanPeriod(double scan_rate, const EpisodeConfig& episode, const std::string& what)
{
  const double period = 1.0 / scan_rate;
  for (const auto& limit : { std::make_pair("episode.time_limit", episode.time_limit),
                             std::make_pair("episode.stuck_time", episode.stuck_time) })
  {
    if (limit.second > 0.0 && period >= limit.second)
    {
      throw std::invalid_argument(what + " " + formatDouble(scan_rate) + " Hz: one period (" + formatDouble(period) +
                                  " s) is not shorter than " + limit.first + " (" + formatDouble(limit.second) +
                                  " s): no episode would take a step");
    }
  }
}

InProcessConfig inProcessConfig(std::uint64_t seed, bool noise, double scan_rate)
{
  InProcessConfig ip;
  ip.scan_rate = scan_rate;
  ip.sim.seed = seed;
  ip.sim.lds.seed = seed + 1U;
  ip.sim.lds.noise = noise;
  ip.sim.max_substep = 1.0 / scan_rate / kInProcessSubsteps;
  return ip;
}

void setRealism(InProcessConfig& config, double latency, bool accel_limits, double dropout)
{
  config.sim.latency = latency;
  config.sim.accel_limits = accel_limits;
  config.sim.lds.dropout = dropout;
}

ScanView scanLayoutOf(const SimConfig& config)
{
  ScanView view;
  view.angle_min = static_cast<float>(config.beams.angle_min);
  view.angle_increment = static_cast<float>(config.beams.angle_increment);
  view.range_min = static_cast<float>(config.lds.range_min);
  view.range_max = static_cast<float>(config.lds.range_max);
  return view;
}

InProcessTrainer::InProcessTrainer(const World& world, const InProcessConfig& config, std::shared_ptr<Agent> agent)
  : config_(config), conditions_(config.randomise, config.sim.seed), agent_(std::move(agent))
{
  if (!(config_.scan_rate > 0.0 && config_.scan_rate <= kMaxScanRate))
  {
    throw std::invalid_argument("scan_rate must be in (0, 1000] Hz");
  }
  if (!agent_)
  {
    throw std::invalid_argument("the in-process trainer needs an agent");
  }
  period_ = 1.0 / config_.scan_rate;
  // The sectors every scan is checked for (computed once: the check runs on every step).
  agent_sectors_ = agent_->stateSpace().sectors();
  paper_sectors_ = paperStateSpace().sectors();
  sim_ = std::make_unique<SimWorld>(world, config_.sim);
  view_ = scanLayoutOf(sim_->config());
  // The simulator node publishes a scan as soon as it starts, before any controller is connected;
  // it draws noise, so it is drawn here too.
  takeScan();
}

void InProcessTrainer::drawConditions()
{
  if (!conditions_.active())
  {
    return;
  }
  const SimConfig& fixed = config_.sim;
  const EpisodeConditions c =
      conditions_.next({ config_.scan_rate, fixed.latency, fixed.accel_limits, fixed.lds.dropout });
  period_ = 1.0 / c.scan_rate;
  sim_->setConditions(c.sim(kInProcessSubsteps));
}

ScanView InProcessTrainer::takeScan()
{
  sim_->scan(readings_);
  view_.ranges = readings_.data();
  view_.size = readings_.size();
  return view_;
}

const EpisodeSummary& InProcessTrainer::runEpisode(const std::string& start, int episode, int total,
                                                   const StepObserver& observer)
{
  const Start* s = sim_->world().findStart(start);
  if (!s)
  {
    throw std::invalid_argument("world '" + sim_->world().name + "' has no start named '" + start + "'");
  }
  agent_->beginEpisode(episode, total);
  drawConditions();
  sim_->reset(s->pose);
  sim_->advanceTime(period_);
  sim_->takeCollisions();
  ScanView scan = takeScan();
  bool collided = false;
  for (;;)
  {
    if (!scanProblem(scan, agent_sectors_, kDefaultMinScanReturns).empty())
    {
      // As the learner node does: no state can be read, the robot is stopped, the episode ends.
      agent_->abortEpisode(EndReason::kUnusableScan);
      break;
    }
    const StepResult result = agent_->step(scan, sim_->time(), collided);
    if (observer)
    {
      observer(*sim_, result);
    }
    if (result.episodeOver())
    {
      break;
    }
    sim_->setCommand(agent_->config().action.linear_speed,
                     agent_->config().action.angular[static_cast<std::size_t>(result.action)], sim_->time());
    sim_->step(period_);
    collided = !sim_->takeCollisions().empty();
    scan = takeScan();
  }
  return agent_->summary();
}

bool InProcessTrainer::runController(const std::string& start, double seconds, const Controller& controller,
                                     const ControlObserver& observer)
{
  const Start* s = sim_->world().findStart(start);
  if (!s)
  {
    throw std::invalid_argument("world '" + sim_->world().name + "' has no start named '" + start + "'");
  }
  // The same sequence as runEpisode: reset, one period, then scan -> command -> step.
  drawConditions();
  sim_->reset(s->pose);
  sim_->advanceTime(period_);
  sim_->takeCollisions();
  const double t0 = sim_->time();
  ScanView scan = takeScan();
  bool collided = false;
  for (;;)
  {
    if (observer)
    {
      observer(*sim_, scan, collided);
    }
    if (collided || sim_->time() - t0 >= seconds - 1e-9)
    {
      return collided;
    }
    // An unusable scan stops the robot, as the learner and PD follower nodes do.
    const bool usable = scanProblem(scan, paper_sectors_, kDefaultMinScanReturns).empty();
    const std::pair<double, double> cmd = usable ? controller(scan) : std::pair<double, double>(0.0, 0.0);
    sim_->setCommand(cmd.first, cmd.second, sim_->time());
    sim_->step(period_);
    collided = !sim_->takeCollisions().empty();
    scan = takeScan();
  }
}

long InProcessTrainer::train(int first, int last, int total, const StartSelector& starts,
                             const std::function<void(const EpisodeSummary&)>& on_episode)
{
  long steps = 0;
  for (int episode = first; episode <= last; ++episode)
  {
    const EpisodeSummary& summary = runEpisode(starts.startFor(episode), episode, total);
    steps += summary.steps;
    if (on_episode)
    {
      on_episode(summary);
    }
  }
  return steps;
}

}  // namespace wallfollow_rl

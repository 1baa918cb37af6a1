// The greedy evaluation of a run (greedy_evaluation.hpp).
#include "wallfollow_rl/greedy_evaluation.hpp"

#include <algorithm>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "wallfollow_rl/greedy_runs.hpp"
#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/parallel_for.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/scan_sectors.hpp"
#include "wallfollow_rl/state_space.hpp"

namespace wallfollow_rl
{

void evaluateGreedy(const GreedyEvaluation& how, const AgentConfig& config, const QTable& table,
                    const std::vector<std::pair<std::string, World>>& worlds, const InProcessConfig& conditions,
                    std::FILE* out)
{
  AgentConfig greedy_config = config;
  QTableFile file;
  file.table = table;
  if (how.controller == "hand")
  {
    file = handWrittenTable(how.package_version);
    // The hand table is a table of the paper's 60 states and five actions, whatever the preset.
    greedy_config.state = StateConfig();
    greedy_config.action.angular = ActionConfig().angular;
  }
  auto greedy = greedyAgent(greedy_config, how.seconds);
  greedy->setTable(file);
  const PdWallFollower pd;
  const Sector right = StateConfig().right;

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> traj(nullptr, &std::fclose);
  if (!how.trajectory.empty())
  {
    traj.reset(std::fopen(how.trajectory.c_str(), "w"));
    if (!traj)
      throw std::runtime_error("cannot write '" + how.trajectory + "'");
    // v, w: the command sent after the step (plot_trajectory.py draws this file over the world).
    std::fprintf(traj.get(), "start,t,x,y,yaw,state,action,d_right,collision,v,w\n");
  }
  // The starts drive side by side (parallelFor), each in simulators of its own and with a
  // controller state of its own. A start's lines and trajectory rows are written once it and every
  // start before it have driven, in the starts' order, and the figures added up in that order: the
  // output is the same for any number of threads, and still comes start by start.
  struct Job
  {
    const World* world;
    const Start* start;
    std::string before;  // the world headers printed before this start's lines
  };
  std::vector<Job> jobs;
  std::string headers;
  for (const auto& w : worlds)
  {
    if (worlds.size() > 1)
      headers += "world " + w.second.name + "\n";
    for (const Start& s : w.second.starts)
    {
      if (how.start.empty() || s.name == how.start)
      {
        jobs.push_back({ &w.second, &s, headers });
        headers.clear();
      }
    }
  }
  std::vector<StartOutcome> results(jobs.size());
  std::vector<std::string> rows(jobs.size());
  const bool tracing = traj != nullptr;
  int clean = 0, all_starts = 0;
  double band_sum = 0.0, error_sum = 0.0;
  std::size_t total_laps = 0;
  const auto emit = [&](std::size_t i) {
    std::fputs(jobs[i].before.c_str(), out);
    if (tracing)
    {
      std::fputs(rows[i].c_str(), traj.get());
      std::string().swap(rows[i]);
    }
    const StartOutcome& result = results[i];
    const EvaluationMetrics& m = result.metrics;
    clean += result.collision ? 0 : 1;
    ++all_starts;
    band_sum += m.band_share;
    error_sum += m.mean_abs_error;
    total_laps += m.laps_before_collision;
    if (m.has_task)
    {
      std::fprintf(out, "  task %s: %s\n", m.behaviour.c_str(), m.success ? "success" : "FAILED");
    }
    // The first lap's time (from entering a lap checkpoint to entering it again after the others),
    // to tell a start that drives too slowly for a lap in the seconds given from one that never laps.
    char lap[32] = "-";
    if (!m.lap_times.empty())
    {
      std::snprintf(lap, sizeof(lap), "%.1f s", m.lap_times.front());
    }
    std::fprintf(out,
                 "  %s from %-12s %6.1f s  %-10s  %5.1f m  laps %zu  band %5.1f %%  mean|d-dw| %.3f m  first lap %s\n",
                 how.controller == "table" ? "greedy" : how.controller.c_str(), jobs[i].start->name.c_str(), m.duration,
                 result.collision ? "collision" : "time_limit", m.distance, m.laps_before_collision,
                 100.0 * m.band_share, m.mean_abs_error, lap);
    std::fflush(out);
  };
  std::mutex emitting;
  std::vector<char> driven(jobs.size(), 0);
  std::size_t emitted = 0;
  parallelFor(jobs.size(), how.threads, [&](std::size_t i) {
    const World& world = *jobs[i].world;
    const Start& s = *jobs[i].start;
    // The controller as the ROS nodes run it (the learner in run mode, the PD follower): one command
    // per scan. The samples are the ROS evaluator's, one per scan from its pose, before its command.
    std::pair<double, double> last_cmd{ 0.0, 0.0 };
    int last_state = -1;
    int last_action = -1;
    const InProcessTrainer::Controller table_command = greedyTableController(*greedy);
    const InProcessTrainer::Controller pd_actions = pdNearestActionController(pd, greedy_config.action);
    const auto command = [&](const ScanView& scan) {
      if (how.controller == "pd")
      {
        const PdCommand c = pd.compute(scan);
        last_cmd = std::make_pair(c.v, c.w);
        return last_cmd;
      }
      if (how.controller == "pd_actions")
      {
        last_cmd = pd_actions(scan);
        return last_cmd;
      }
      if (tracing)
      {
        // The state as the controller reads it: with the action it drove until this scan.
        last_state = greedy->stateSpace().stateOf(scan, last_action < 0 ? kStraight : last_action);
        last_action = greedyAction(greedy->table().row(last_state));
      }
      last_cmd = table_command(scan);
      return last_cmd;
    };
    std::string& row = rows[i];
    results[i] =
        driveFromStart(world, s.name, conditions, greedy, how.seconds, command,
                       [&](const SimWorld& sim, const ScanView& scan, bool collided) {
                         if (!tracing)
                           return;
                         // The command of this scan is computed after the observer: the
                         // file shows the one before.
                         const Pose2D p = sim.pose();
                         char values[192];
                         std::snprintf(values, sizeof(values), ",%.2f,%.4f,%.4f,%.4f,%d,%d,%.4f,%d,%.4f,%.4f\n",
                                       sim.time(), p.x, p.y, p.yaw, last_state, last_action, sectorMin(scan, right),
                                       collided ? 1 : 0, last_cmd.first, last_cmd.second);
                         row += s.name;
                         row += values;
                       });
    const std::lock_guard<std::mutex> lock(emitting);
    driven[i] = 1;
    while (emitted < jobs.size() && driven[emitted])
      emit(emitted++);
  });
  std::fputs(headers.c_str(), out);  // the worlds after the last start evaluated
  if (all_starts == 0)
    throw std::invalid_argument("--eval-start: no evaluated world has a start '" + how.start + "'");
  std::fprintf(out,
               "greedy summary: controller %s  worlds %zu  starts %d  crash-free %.1f %%  band %.1f %%  "
               "mean|d-dw| %.3f m  laps %zu\n",
               how.controller.c_str(), worlds.size(), all_starts, 100.0 * clean / std::max(all_starts, 1),
               100.0 * band_sum / std::max(all_starts, 1), error_sum / std::max(all_starts, 1), total_laps);
  // Last, as the experiment scripts read it.
  std::fprintf(out, "greedy: %d of %d starts without a collision in %.0f s, %zu laps in all\n", clean, all_starts,
               how.seconds, total_laps);
}

}  // namespace wallfollow_rl

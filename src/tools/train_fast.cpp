// train_fast: trains (and optionally evaluates greedily) a Q-table with the simulator core and the
// agent in one process, no ROS master. Same configuration files, same seeds and same outputs
// (q_table.yaml, episodes.csv) as `roslaunch wallfollow_rl train.launch lockstep:=true`.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/episode_log.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/output_lock.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/hand_table.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/tool_args.hpp"
#include "wallfollow_rl/training_eta.hpp"
#include "wallfollow_rl/checkpoint_selection.hpp"
#include "wallfollow_rl/greedy_runs.hpp"
#include "wallfollow_rl/world_evaluation.hpp"
#include "wallfollow_rl/world_list.hpp"

namespace wf = wallfollow_rl;

namespace
{
const char* const kUsage =
    "usage: train_fast [options]\n"
    "  --world NAME|PATH[,...]  world (default: the preset's training.world, else paper; a bare name means\n"
    "                           worlds/NAME.yaml); a comma-separated\n"
    "                           list (any item --eval-world takes) trains on each in turn, episode e on\n"
    "                           world (e - 1) mod N\n"
    "  --worlds-dir DIR         add every DIR/*.yaml (sorted) to the training worlds\n"
    "  --eval-world LIST        worlds of --eval (comma-separated names or paths, dir:DIR for every DIR/*.yaml,\n"
    "                           gen:A-B for the generated worlds of seeds A..B, FAMILY:A-B for a world\n"
    "                           family's (polygon, pillars, clutter, furniture, floorplan, curved),\n"
    "                           families:A-B for every family's, seed by seed; default: the training worlds)\n"
    "  --algorithm NAME         update strategy: a plugin pluginlib finds, this package's or another's\n"
    "                           (--list-algorithms; default sarsa_lambda)\n"
    "  --list-algorithms        print the strategies --algorithm accepts, one a line, and exit\n"
    "  --episodes N             episodes to train (default: the preset's training.episodes, 2000 without one;\n"
    "                           the default preset's 3000, the paper's 1000)\n"
    "  --seed S                 learner seed; the simulator uses it too unless --sim-seed (default 1)\n"
    "  --sim-seed S             simulator seed (scan noise uses S + 1)\n"
    "  --preset NAME|PATH       default | paper | a YAML file (default: default)\n"
    "  --set KEY=VALUE          override a preset value, e.g. gamma=0.9 or reward.collision_reward=-50;\n"
    "                           repeatable\n"
    "  --watched PATH           watched states (default config/watched_states.yaml)\n"
    "  --start-selection MODE   cycle | random (default cycle)\n"
    "  --no-noise               exact scans\n"
    "  --scan-rate HZ           scans (and decisions) per second (default 10; the real LDS-01 spins at 5)\n"
    "  --latency S              scan-to-command latency: a command acts S s (0..1) after its scan (default 0)\n"
    "  --accel-limits           the Waffle Pi's acceleration limits, 2.5 m/s^2 and 3.2 rad/s^2 (default: none)\n"
    "  --dropout P              share of beams (0..1) that read no return (default 0)\n"
    "                           (these three hold for training, selection, lap checks and --eval alike)\n"
    "  --randomise-latency MIN,MAX      training only: at every episode's reset draw the latency (s),\n"
    "  --randomise-dropout MIN,MAX      the dropout share, the scan rate (Hz) uniformly from the range\n"
    "  --randomise-scan-rate MIN,MAX    and the acceleration limits on with chance P, from a generator of\n"
    "  --randomise-accel-limits P       its own seeded from the simulator seed (default: the preset's\n"
    "                                   training.randomise, flag by flag, except a condition fixed by\n"
    "                                   --scan-rate, --latency, --accel-limits or --dropout; none without one)\n"
    "  --no-randomise           draw nothing of the preset's training.randomise\n"
    "  --out DIR                write q_table.yaml and episodes.csv there (default: nothing written)\n"
    "  --eval SECONDS           after training, run the greedy policy from every start for SECONDS of\n"
    "                           simulated time and print what happened, one line per start (distance,\n"
    "                           laps, band, mean error, the first lap's time; default 0: no evaluation)\n"
    "  --table PATH             start from this Q-table (with --episodes 0: only evaluate it)\n"
    "  --initial-q V            start from a table filled with V instead of 0 (optimistic values)\n"
    "  --trajectory PATH        with --eval: write every step (start,t,x,y,yaw,state,action,d_right,collision,\n"
    "                           v,w) to this CSV, which plot_trajectory.py draws\n"
    "  --lap-check-every N      every N episodes (and after the last) run the greedy table from one start\n"
    "                           of the world and record whether it drives a lap before any collision:\n"
    "                           out/lap_checks.csv and the first such episode (default 0: no checks)\n"
    "  --lap-check-start NAME   start of those runs (default: the world's first start)\n"
    "  --lap-check-seconds S    simulated seconds of each check run (default 300)\n"
    "  --select-every N         every N episodes from --select-from on (and after the last), drive the greedy\n"
    "                           table from every start of the --select-worlds and keep the best checkpoint\n"
    "                           (most time in band among those nearly as crash-free as the safest, below)\n"
    "                           as q_table.yaml;\n"
    "                           the last table goes to q_table_last.yaml, the scores to selection.csv\n"
    "                           (default: the preset's training.select_every, 0 without one: no selection,\n"
    "                           q_table.yaml is the last table; the default preset's 100, off without --out;\n"
    "                           fewer than two checkpoints leave nothing to choose: off)\n"
    "  --select-from E          first episode a checkpoint may be chosen from (default: half the episodes)\n"
    "  --select-worlds LIST     worlds of the selection, as --eval-world (default: the preset's\n"
    "                           training.select_worlds, else gen:3000-3019: seeds that neither the training\n"
    "                           nor the validation or held-out worlds use)\n"
    "  --select-seconds S       simulated seconds of each selection run (default 150)\n"
    "  --select-margin M        a share of the selection starts (0..1): every checkpoint at most M x starts\n"
    "                           short of the most crash-free one competes, the most time in band wins\n"
    "                           (default: the preset's training.select_margin, the default preset's 0; else\n"
    "                           0.03; 0: the most crash-free wins)\n"
    "  --controller NAME        what --eval drives: table (the trained or --table table, default), pd (the\n"
    "                           PD baseline) or hand (the hand-written 60-state table); with pd or hand,\n"
    "                           --episodes 0 needs no --table\n"
    "  --eval-start NAME        evaluate only from this start (of each --eval-world that has it)\n"
    "  --quiet                  no progress line\n";

struct Options
{
  std::string world;  // empty: the preset's training.world, else paper (applyRecipe)
  std::string worlds_dir;
  std::string eval_world;
  std::string algorithm = "sarsa_lambda";
  int episodes = -1;  // -1: the preset's (applyRecipe)
  bool episodes_asked = false;  // --episodes given
  long seed = 1;
  long sim_seed = -1;
  std::string preset = "default";
  std::vector<std::string> sets;
  std::string watched;
  std::string start_selection = "cycle";
  bool noise = true;
  double scan_rate = 10.0;
  double latency = 0.0;
  bool accel_limits = false;
  double dropout = 0.0;
  wf::SimRandomisation randomise;  // training only
  std::string out;
  double eval_seconds = 0.0;
  bool quiet = false;
  std::string table;
  std::string trajectory;
  double initial_q = 0.0;
  int lap_check_every = 0;
  std::string lap_check_start;
  double lap_check_seconds = 300.0;
  std::string controller = "table";
  std::string eval_start;
  bool list_algorithms = false;
  int select_every = -1;  // -1: the preset's (applyRecipe)
  bool select_asked = false;  // --select-every given
  int select_from = -1;
  std::string select_worlds;  // empty: the preset's training.select_worlds, else gen:3000-3019
  double select_seconds = 150.0;
  double select_margin = wf::kDefaultSelectionMargin;
  bool margin_asked = false;  // --select-margin given
  bool no_randomise = false;  // --no-randomise: none of the preset's training.randomise
  std::set<std::string> fixed;  // conditions given on the command line: the preset does not draw them
};

using wf::tools::parseDouble;
using wf::tools::parseInt;
using wf::tools::parseLong;

Options parseOptions(int argc, char** argv)
{
  Options o;
  wallfollow_rl::tools::ArgCursor args(argc, argv);
  while (args.next())
  {
    const std::string flag = args.flag();
    auto value = [&args] { return args.value(); };
    if (flag == "--world")
      o.world = value();
    else if (flag == "--worlds-dir")
      o.worlds_dir = value();
    else if (flag == "--eval-world")
      o.eval_world = value();
    else if (flag == "--controller")
      o.controller = value();
    else if (flag == "--eval-start")
      o.eval_start = value();
    else if (flag == "--algorithm")
      o.algorithm = value();
    else if (flag == "--episodes")
    {
      o.episodes = parseInt(flag, value());
      o.episodes_asked = true;
    }
    else if (flag == "--seed")
      o.seed = parseLong(flag, value());
    else if (flag == "--sim-seed")
      o.sim_seed = parseLong(flag, value());
    else if (flag == "--preset")
      o.preset = value();
    else if (flag == "--set")
      o.sets.push_back(value());
    else if (flag == "--watched")
      o.watched = value();
    else if (flag == "--start-selection")
      o.start_selection = value();
    else if (flag == "--no-noise")
      o.noise = false;
    else if (flag == "--scan-rate")
    {
      o.scan_rate = parseDouble(flag, value());
      o.fixed.insert("scan_rate");
    }
    else if (flag == "--latency")
    {
      o.latency = parseDouble(flag, value());
      o.fixed.insert("latency");
    }
    else if (flag == "--accel-limits")
    {
      o.accel_limits = true;
      o.fixed.insert("accel_limits");
    }
    else if (flag == "--dropout")
    {
      o.dropout = parseDouble(flag, value());
      o.fixed.insert("dropout");
    }
    else if (flag == "--no-randomise")
      o.no_randomise = true;
    else if (flag == "--randomise-latency")
      o.randomise.latency = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-dropout")
      o.randomise.dropout = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-scan-rate")
      o.randomise.scan_rate = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-accel-limits")
      o.randomise.accel_limits = parseDouble(flag, value());
    else if (flag == "--out")
      o.out = value();
    else if (flag == "--eval")
      o.eval_seconds = parseDouble(flag, value());
    else if (flag == "--quiet")
      o.quiet = true;
    else if (flag == "--table")
      o.table = value();
    else if (flag == "--trajectory")
      o.trajectory = value();
    else if (flag == "--initial-q")
      o.initial_q = parseDouble(flag, value());
    else if (flag == "--lap-check-every")
      o.lap_check_every = parseInt(flag, value());
    else if (flag == "--lap-check-start")
      o.lap_check_start = value();
    else if (flag == "--lap-check-seconds")
      o.lap_check_seconds = parseDouble(flag, value());
    else if (flag == "--select-every")
    {
      o.select_every = parseInt(flag, value());
      o.select_asked = true;
    }
    else if (flag == "--select-from")
      o.select_from = parseInt(flag, value());
    else if (flag == "--select-worlds")
      o.select_worlds = value();
    else if (flag == "--select-seconds")
      o.select_seconds = parseDouble(flag, value());
    else if (flag == "--select-margin")
    {
      o.select_margin = parseDouble(flag, value());
      o.margin_asked = true;
    }
    else if (flag == "--list-algorithms")
      o.list_algorithms = true;
    else if (flag == "--help" || flag == "-h")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else
      throw std::invalid_argument("unknown option '" + flag + "'");
  }
  if (o.list_algorithms)
    return o;
  if (o.controller != "table" && o.controller != "pd" && o.controller != "hand")
    throw std::invalid_argument("--controller must be table, pd or hand");
  if (o.episodes_asked && (o.episodes < 0 || (o.episodes == 0 && o.table.empty() && o.controller == "table")))
    throw std::invalid_argument("--episodes must be >= 1 (0 only with --table)");
  if (o.seed < 0)
    throw std::invalid_argument("--seed must be >= 0");
  if (o.eval_seconds < 0.0)
    throw std::invalid_argument("--eval must be >= 0 s");
  if (o.select_asked && o.select_every < 0)
    throw std::invalid_argument("--select-every must be >= 0");
  if (!(o.select_seconds > 0.0))
    throw std::invalid_argument("--select-seconds must be > 0 s");
  if (!(o.select_margin >= 0.0 && o.select_margin <= 1.0))
    throw std::invalid_argument("--select-margin must be between 0 and 1");
  if (o.select_asked && o.select_every > 0 && o.out.empty())
    throw std::invalid_argument("--select-every needs --out (where the chosen table goes)");
  if (!(o.scan_rate > 0.0 && o.scan_rate <= wf::kMaxScanRate))
    throw std::invalid_argument("--scan-rate must be in (0, 1000] Hz, as the simulator node's ~scan_rate");
  if (!(o.latency >= 0.0 && o.latency <= wf::kMaxLatency))
    throw std::invalid_argument("--latency must be between 0 and 1 s");
  if (!(o.dropout >= 0.0 && o.dropout <= 1.0))
    throw std::invalid_argument("--dropout must be between 0 and 1");
  const std::string randomise_problem = o.randomise.problem();
  if (!randomise_problem.empty())
    throw std::invalid_argument("--randomise-*: " + randomise_problem);
  if (o.lap_check_every < 0)
    throw std::invalid_argument("--lap-check-every must be >= 0");
  if (!(o.lap_check_seconds > 0.0))
    throw std::invalid_argument("--lap-check-seconds must be > 0 s");
  return o;
}

// Feeds one greedy step to the evaluator's core (goals and laps are judged as the ROS evaluator
// judges them); a collision ends the step's interval.
void addStep(wf::Evaluation& evaluation, const wf::SimWorld& sim, const wf::StepResult& step)
{
  const wf::Pose2D p = sim.pose();
  wf::EvaluationSample sample;
  sample.t = sim.time();
  sample.x = p.x;
  sample.y = p.y;
  sample.yaw = p.yaw;
  sample.d_right = step.has_record ? step.record.d_right : 0.0;
  evaluation.addSample(sample);
  if (step.end == wf::EndReason::kCollision)
    evaluation.addCollision(sample.t, p.x, p.y, "");
}

// A greedy agent with `config`, episodes ending only on a collision or after `seconds`.
std::shared_ptr<wf::Agent> greedyAgent(wf::AgentConfig config, double seconds)
{
  config.episode.time_limit = seconds;
  config.episode.stuck_time = seconds;
  return std::make_shared<wf::Agent>(config, nullptr);
}

// The worlds of a list (world_list.hpp), bare names from the package's worlds/.
std::vector<std::pair<std::string, wf::World>> loadWorlds(const std::string& list, const std::string& pkg)
{
  return wf::loadWorldList(list, pkg + "/worlds");
}

// Drives the greedy `table` (or the PD, or the hand-written table: --controller) from every start
// of every world for o.eval_seconds, each start in a fresh simulator as a fresh ROS evaluation
// run (clock from 0, the noise stream from its seed), and prints a line per start and a summary.
void evaluate(const Options& o, const wf::AgentConfig& config, const wf::QTable& table,
              const std::vector<std::pair<std::string, wf::World>>& worlds, const wf::InProcessConfig& ip)
{
  wf::AgentConfig greedy_config = config;
  wf::QTableFile file;
  file.table = table;
  if (o.controller == "hand")
  {
    file = wf::handWrittenTable(WALLFOLLOW_RL_VERSION);
    // The hand table is a table of the paper's 60 states and five actions, whatever the preset.
    greedy_config.state = wf::StateConfig();
    greedy_config.action.angular = wf::ActionConfig().angular;
  }
  auto greedy = greedyAgent(greedy_config, o.eval_seconds);
  greedy->setTable(file);
  const wf::PdWallFollower pd;
  const wf::Sector right = wf::StateConfig().right;

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> traj(nullptr, &std::fclose);
  if (!o.trajectory.empty())
  {
    traj.reset(std::fopen(o.trajectory.c_str(), "w"));
    if (!traj)
      throw std::runtime_error("cannot write '" + o.trajectory + "'");
    // v, w: the command sent after the step (plot_trajectory.py draws this file over the world).
    std::fprintf(traj.get(), "start,t,x,y,yaw,state,action,d_right,collision,v,w\n");
  }
  int clean = 0, all_starts = 0;
  double band_sum = 0.0, error_sum = 0.0;
  std::size_t total_laps = 0;
  for (const auto& w : worlds)
  {
    const wf::World& world = w.second;
    if (worlds.size() > 1)
      std::printf("world %s\n", world.name.c_str());
    for (const wf::Start& s : world.starts)
    {
      if (!o.eval_start.empty() && s.name != o.eval_start)
        continue;
      // The controller as the ROS nodes run it (the learner in run mode, the PD follower): one command
      // per scan. The samples are the ROS evaluator's, one per scan from its pose, before its command.
      std::pair<double, double> last_cmd{ 0.0, 0.0 };
      int last_state = -1;
      int last_action = -1;
      const wf::InProcessTrainer::Controller table_command = wf::greedyTableController(*greedy);
      const auto command = [&](const wf::ScanView& scan) {
        if (o.controller == "pd")
        {
          const wf::PdCommand c = pd.compute(scan);
          last_cmd = std::make_pair(c.v, c.w);
          return last_cmd;
        }
        if (traj)
        {
          last_state = greedy->stateSpace().stateOf(scan);
          last_action = wf::greedyAction(greedy->table().row(last_state));
        }
        last_cmd = table_command(scan);
        return last_cmd;
      };
      const wf::StartOutcome result = wf::driveFromStart(
          world, s.name, ip, greedy, o.eval_seconds, command,
          [&](const wf::SimWorld& sim, const wf::ScanView& scan, bool collided) {
            if (!traj)
              return;
            // The command of this scan is computed after the observer: the file shows the one before.
            const wf::Pose2D p = sim.pose();
            std::fprintf(traj.get(), "%s,%.2f,%.4f,%.4f,%.4f,%d,%d,%.4f,%d,%.4f,%.4f\n", s.name.c_str(), sim.time(),
                         p.x, p.y, p.yaw, last_state, last_action, wf::sectorMin(scan, right), collided ? 1 : 0,
                         last_cmd.first, last_cmd.second);
          });
      const wf::EvaluationMetrics& m = result.metrics;
      clean += result.collision ? 0 : 1;
      ++all_starts;
      band_sum += m.band_share;
      error_sum += m.mean_abs_error;
      total_laps += m.laps_before_collision;
      if (m.has_task)
      {
        std::printf("  task %s: %s\n", m.behaviour.c_str(), m.success ? "success" : "FAILED");
      }
      // The first lap's time (from entering a lap checkpoint to entering it again after the others),
      // to tell a start that drives too slowly for a lap in --eval seconds from one that never laps.
      char lap[32] = "-";
      if (!m.lap_times.empty())
      {
        std::snprintf(lap, sizeof(lap), "%.1f s", m.lap_times.front());
      }
      std::printf("  %s from %-12s %6.1f s  %-10s  %5.1f m  laps %zu  band %5.1f %%  mean|d-dw| %.3f m  first lap %s\n",
                  o.controller == "table" ? "greedy" : o.controller.c_str(), s.name.c_str(), m.duration,
                  result.collision ? "collision" : "time_limit", m.distance, m.laps_before_collision,
                  100.0 * m.band_share, m.mean_abs_error, lap);
    }
  }
  if (all_starts == 0)
    throw std::invalid_argument("--eval-start: no evaluated world has a start '" + o.eval_start + "'");
  std::printf(
      "greedy summary: controller %s  worlds %zu  starts %d  crash-free %.1f %%  band %.1f %%  "
      "mean|d-dw| %.3f m  laps %zu\n",
      o.controller.c_str(), worlds.size(), all_starts, 100.0 * clean / std::max(all_starts, 1),
      100.0 * band_sum / std::max(all_starts, 1), error_sum / std::max(all_starts, 1), total_laps);
  // Last, as fast_experiment.sh and watched_counterfactual.py read it.
  std::printf("greedy: %d of %d starts without a collision in %.0f s, %zu laps in all\n", clean, all_starts,
              o.eval_seconds, total_laps);
}

// What the command line left to the preset: its training recipe (its `training` map, after --set)
// fills --episodes and --select-every; then the checks that depend on them.
void applyRecipe(Options& o, const YAML::Node& preset, const std::string& preset_path)
{
  const wf::TrainingRecipe recipe = wf::trainingRecipeFromYaml(preset, preset_path);
  // An evaluation only (--episodes 0) is of paper.yaml unless told, whatever the preset trains on.
  if (o.world.empty())
    o.world = recipe.world.empty() || (o.episodes_asked && o.episodes == 0) ? "paper" : recipe.world;
  if (o.select_worlds.empty())
    o.select_worlds = recipe.select_worlds.empty() ? "gen:3000-3019" : recipe.select_worlds;
  // Each condition the command line neither fixes (--scan-rate, ...) nor randomises itself is drawn
  // as the preset says, unless --no-randomise.
  if (!o.no_randomise)
  {
    wf::SimRandomisation preset_draws = recipe.randomise;
    if (o.fixed.count("latency"))
      preset_draws.latency.reset();
    if (o.fixed.count("dropout"))
      preset_draws.dropout.reset();
    if (o.fixed.count("scan_rate"))
      preset_draws.scan_rate.reset();
    if (o.fixed.count("accel_limits"))
      preset_draws.accel_limits.reset();
    o.randomise.fillUnsetFrom(preset_draws);
  }
  if (!o.episodes_asked)
    o.episodes = recipe.episodes;
  if (!o.margin_asked)
    o.select_margin = recipe.select_margin;
  if (!o.select_asked)
  {
    o.select_every = recipe.select_every;
    if (o.select_every > 0 && o.out.empty() && o.episodes > 0)
    {
      std::fprintf(stderr, "train_fast: the preset's checkpoint selection (select_every %d) is off without --out\n",
                   o.select_every);
      o.select_every = 0;
    }
  }
  if (o.select_from < -1 || o.select_from > o.episodes)
    throw std::invalid_argument("--select-from must be between 0 and --episodes");
  const wf::SelectionSchedule schedule(o.select_every, o.select_from, o.episodes);
  if (o.episodes > 0 && schedule.asked > 0 && schedule.every == 0)
  {
    std::fprintf(stderr, "train_fast: %s\n", schedule.offNote().c_str());
    o.select_every = 0;
  }
}

// The run's set-up (setUpExperiment): the preset tree (with --set), the strategy, the starting table.
// With --episodes 0 a --table is only driven, with the discretiser and actions it was trained with.
wf::Experiment setUp(const Options& o, YAML::Node root, const std::string& preset_path)
{
  root["seed"] = o.seed;
  wf::ExperimentRequest request;
  request.algorithm = o.algorithm;
  request.source = preset_path;
  request.also_allowed = { "seed" };
  request.seed = static_cast<std::uint64_t>(o.seed);
  request.table = o.table;
  request.learns = o.episodes > 0;
  request.initial_q = o.initial_q;
  const std::unique_ptr<wf::StrategyLoader> loader = wf::tools::strategyLoader("train_fast");
  return wf::setUpExperiment(root, request, loader.get());
}

// Every --lap-check-every episodes (and after the last), the greedy table drives from one start
// of the first training world in its own simulator, so training sees exactly what it would
// without the checks; out/lap_checks.csv gets a row per check.
class LapChecker
{
public:
  LapChecker(const Options& o, const wf::World& world, const wf::AgentConfig& config, const wf::InProcessConfig& ip)
    : o_(o), world_(world), start_(o.lap_check_start)
  {
    if (world.lap.empty())
      throw std::invalid_argument("--lap-check-every: world '" + world.name + "' has no lap");
    if (start_.empty())
      start_ = world.starts.front().name;
    if (!world.findStart(start_))
      throw std::invalid_argument("--lap-check-start: world '" + world.name + "' has no start '" + start_ + "'");
    checker_ = std::make_unique<wf::InProcessTrainer>(world, ip, greedyAgent(config, o.lap_check_seconds));
    if (!o.out.empty())
    {
      csv_.reset(std::fopen((o.out + "/lap_checks.csv").c_str(), "w"));
      if (!csv_)
        throw std::runtime_error("cannot write '" + o.out + "/lap_checks.csv'");
      std::fprintf(csv_.get(), "episode,start,laps,end_reason,sim_time\n");
    }
  }

  // After training episode `episode` with the agent's `table`.
  void after(int episode, const wf::QTable& table)
  {
    if (episode % o_.lap_check_every != 0 && episode != o_.episodes)
      return;
    wf::QTableFile file;
    file.table = table;
    checker_->agent().setTable(file);
    wf::Evaluation evaluation = wf::evaluationOf(world_);
    const wf::EpisodeSummary& r = checker_->runEpisode(
        start_, 1, 1, [&](const wf::SimWorld& sim, const wf::StepResult& step) { addStep(evaluation, sim, step); });
    const std::size_t laps = evaluation.metrics().laps_before_collision;
    if (laps > 0 && first_clean_lap_ < 0)
      first_clean_lap_ = episode;
    if (csv_)
    {
      std::fprintf(csv_.get(), "%d,%s,%zu,%s,%.1f\n", episode, start_.c_str(), laps, wf::endReasonName(r.end),
                   r.sim_time);
      std::fflush(csv_.get());
    }
  }

  void report()
  {
    csv_.reset();
    if (first_clean_lap_ > 0)
      std::printf("first clean lap: episode %d (greedy from %s for %.0f s, checked every %d episodes)\n",
                  first_clean_lap_, start_.c_str(), o_.lap_check_seconds, o_.lap_check_every);
    else
      std::printf("first clean lap: none (greedy from %s for %.0f s, checked every %d episodes)\n", start_.c_str(),
                  o_.lap_check_seconds, o_.lap_check_every);
  }

private:
  const Options& o_;
  const wf::World& world_;
  std::string start_;
  std::unique_ptr<wf::InProcessTrainer> checker_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_{ nullptr, &std::fclose };
  int first_clean_lap_ = -1;
};

// --select-every: scores the table every N episodes from --select-from on (and after the last) on
// the selection worlds and keeps the best; out/selection.csv gets a row per check.
class Selection
{
public:
  Selection(const Options& o, const std::vector<std::pair<std::string, wf::World>>& worlds,
            const wf::AgentConfig& config, const wf::InProcessConfig& ip)
    : o_(o),
      schedule_(o.select_every, o.select_from, o.episodes),
      selector_(worldsOf(worlds), ip, config, o.select_seconds, o.select_margin)
  {
    std::filesystem::create_directories(o.out + "/checkpoints");
    csv_.reset(std::fopen((o.out + "/selection.csv").c_str(), "w"));
    if (!csv_)
      throw std::runtime_error("cannot write '" + o.out + "/selection.csv'");
    std::fputs(wf::selectionCsvHeader(), csv_.get());
    names_ = o.select_worlds;
  }

  // After training episode `episode`; `md` is the metadata of the table after it.
  void after(int episode, const wf::Agent& agent, const wf::QTableMetadata& md)
  {
    if (!schedule_.due(episode))
      return;
    const wf::QTableFile file = agent.tableFile(md);
    wf::saveQTable(o_.out + "/" + wf::checkpointFileName(episode), file);
    const wf::CheckpointScore& s = selector_.score(episode, file);
    const wf::SuiteFigures& f = s.figures;
    std::fputs(wf::selectionCsvRow(s).c_str(), csv_.get());
    std::fflush(csv_.get());
    if (!o_.quiet)
    {
      std::fprintf(stderr,
                   "\r\033[K[train_fast] selection after episode %d: %d of %d starts crash-free, band %.1f %%\n",
                   episode, f.crash_free, f.starts, 100.0 * f.band);
    }
  }

  // The best checkpoint, its metadata saying how it was chosen.
  wf::QTableFile chosen() const
  {
    wf::QTableFile file = selector_.bestTable();
    file.metadata.selection = wf::selectionNote(selector_.bestScore(), selector_.scores().size(), schedule_.every,
                                                schedule_.from, o_.select_seconds, names_, o_.select_margin);
    return file;
  }

private:
  static std::vector<wf::World> worldsOf(const std::vector<std::pair<std::string, wf::World>>& worlds)
  {
    std::vector<wf::World> out;
    for (const auto& w : worlds)
      out.push_back(w.second);
    return out;
  }

  const Options& o_;
  wf::SelectionSchedule schedule_;
  wf::CheckpointSelector selector_;
  std::string names_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_{ nullptr, &std::fclose };
};

// One simulator per training world, all driving the same agent, each with its start selector.
struct Training
{
  std::vector<std::unique_ptr<wf::InProcessTrainer>> trainers;
  std::vector<wf::StartSelector> starts;
  std::unique_ptr<wf::EpisodeCsvWriter> csv;  // out/episodes.csv
};

Training setUpTraining(const Options& o, const std::vector<std::pair<std::string, wf::World>>& worlds,
                       const std::shared_ptr<wf::Agent>& agent, const wf::InProcessConfig& ip)
{
  Training t;
  for (const auto& w : worlds)
    t.trainers.push_back(std::make_unique<wf::InProcessTrainer>(w.second, ip, agent));
  wf::StartSelector::Mode mode;
  if (!wf::StartSelector::parseMode(o.start_selection, &mode))
  {
    throw std::invalid_argument("--start-selection must be cycle or random");
  }
  for (const auto& w : worlds)
  {
    std::vector<std::string> names;
    for (const wf::Start& s : w.second.starts)
      names.push_back(s.name);
    t.starts.emplace_back(names, mode, static_cast<std::uint64_t>(o.seed));
  }
  if (!o.out.empty())
  {
    std::filesystem::create_directories(o.out);
    t.csv = std::make_unique<wf::EpisodeCsvWriter>(o.out + "/episodes.csv", false);
  }
  return t;
}

// Trains `agent` for o.episodes, episode e on world (e - 1) mod N; prints the timing line.
// `after_episode` (may be empty) sees every finished episode's number, after the CSV row.
void train(const Options& o, Training& t, const wf::Agent& agent, const wf::World& world, LapChecker* checker,
           const std::function<void(int)>& after_episode)
{
  const auto t0 = std::chrono::steady_clock::now();
  long steps = 0;
  const int n_worlds = static_cast<int>(t.trainers.size());
  const double fastest_rate = std::max(o.scan_rate, o.randomise.scan_rate ? o.randomise.scan_rate->max : 0.0);
  wf::TrainingEta eta(1, o.episodes, agent.config().episode.time_limit * fastest_rate);
  for (int episode = 1; episode <= o.episodes; ++episode)
  {
    // With one world this is what InProcessTrainer::train does: episode e from startFor(e).
    const auto w = static_cast<std::size_t>((episode - 1) % n_worlds);
    const wf::EpisodeSummary& s =
        t.trainers[w]->runEpisode(t.starts[w].startFor((episode - 1) / n_worlds + 1), episode, o.episodes);
    steps += s.steps;
    const double so_far = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    eta.add(s.episode, s.steps, so_far);
    if (t.csv)
      t.csv->write(s);
    if (checker)
      checker->after(s.episode, agent.table());
    if (after_episode)
      after_episode(s.episode);
    if (!o.quiet && (s.episode % 50 == 0 || s.episode == o.episodes))
    {
      std::fprintf(stderr, "\r\033[K[train_fast] episode %d/%d  eps %.3f  steps %d  return %.1f  end %s  %s so far, ETA %s",
                   s.episode, o.episodes, s.epsilon, s.steps, s.total_reward, wf::endReasonName(s.end),
                   wf::formatDuration(so_far).c_str(), wf::formatDuration(eta.secondsLeft()).c_str());
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet && o.episodes > 0)
    std::fprintf(stderr, "\n");  // ends the progress line
  std::string trained_on = world.name;
  if (n_worlds > 1)
    trained_on = std::to_string(n_worlds) + " worlds (" + world.name + ", ...)";
  std::printf("trained %s on %s: %d episodes, %ld steps in %.2f s wall (%.0f steps/s)\n", o.algorithm.c_str(),
              trained_on.c_str(), o.episodes, steps, wall, steps / std::max(wall, 1e-9));
}

int run(Options o)
{
  const std::string pkg = wf::tools::packageDir(WALLFOLLOW_RL_SOURCE_DIR);
  if (o.list_algorithms)
  {
    wf::tools::printAlgorithms("train_fast");
    return 0;
  }
  // The preset with --set, read once: its training recipe, then the experiment.
  const std::string preset_path = wf::tools::presetPath(o.preset, pkg);
  const YAML::Node preset = wf::presetTree(preset_path, o.sets);
  applyRecipe(o, preset, preset_path);
  // One output folder, one writer: before anything in it is read or written.
  std::unique_ptr<wf::OutputLock> lock;
  if (!o.out.empty())
    lock = wf::OutputLock::acquire(o.out, "train_fast");
  const auto train_worlds = loadWorlds(o.world + (o.worlds_dir.empty() ? "" : ",dir:" + o.worlds_dir), pkg);
  const wf::Experiment experiment = setUp(o, preset, preset_path);
  const wf::AgentConfig& config = experiment.config;
  wf::checkScanPeriod(o.scan_rate, config.episode, "--scan-rate");
  const std::string watched_path = o.watched.empty() ? pkg + "/config/watched_states.yaml" : o.watched;
  auto agent = std::make_shared<wf::Agent>(config, experiment.strategy, wf::WatchedStates::load(watched_path));
  if (experiment.start)
    agent->setTable(*experiment.start);

  const long sim_seed = o.sim_seed < 0 ? o.seed : o.sim_seed;
  wf::InProcessConfig ip = wf::inProcessConfig(static_cast<std::uint64_t>(sim_seed), o.noise, o.scan_rate);
  wf::setRealism(ip, o.latency, o.accel_limits, o.dropout);
  // Only training draws its conditions: selection, lap checks and --eval judge under fixed ones.
  wf::InProcessConfig train_ip = ip;
  train_ip.randomise = o.randomise;
  Training training = setUpTraining(o, train_worlds, agent, train_ip);
  std::unique_ptr<LapChecker> checker;
  if (o.lap_check_every > 0 && o.episodes > 0)
  {
    checker = std::make_unique<LapChecker>(o, train_worlds.front().second, config, ip);
  }
  wf::QTableMetadata md = experiment.metadata(WALLFOLLOW_RL_VERSION);
  md.world = train_worlds.front().first;
  for (std::size_t i = 1; i < train_worlds.size(); ++i)
    md.world += "," + train_worlds[i].first;
  md.episodes_done = o.episodes;
  md.episodes_total = o.episodes;
  md.sim_seed = static_cast<std::uint64_t>(sim_seed);
  md.config.recipe = { o.episodes, o.select_every, o.select_margin, o.world, o.select_worlds, o.randomise };
  md.config.scan_rate = o.scan_rate;

  std::unique_ptr<Selection> selection;
  if (o.select_every > 0 && o.episodes > 0)
    selection = std::make_unique<Selection>(o, loadWorlds(o.select_worlds, pkg), config, ip);
  std::function<void(int)> after_episode;
  if (selection)
  {
    after_episode = [&](int episode) {
      wf::QTableMetadata at = md;
      at.episodes_done = episode;
      selection->after(episode, *agent, at);
    };
  }
  train(o, training, *agent, train_worlds.front().second, checker.get(), after_episode);
  if (checker)
    checker->report();

  wf::QTableFile result = agent->tableFile(md);
  if (selection)
  {
    wf::saveQTable(o.out + "/q_table_last.yaml", result);
    result = selection->chosen();
    std::printf("selected: %s\n", result.metadata.selection.c_str());
  }
  if (!o.out.empty())
  {
    wf::saveQTable(o.out + "/q_table.yaml", result);
    std::printf("table: %s/q_table.yaml\n", o.out.c_str());
  }

  if (o.eval_seconds > 0.0)
  {
    evaluate(o, config, result.table, o.eval_world.empty() ? train_worlds : loadWorlds(o.eval_world, pkg), ip);
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  try
  {
    return run(parseOptions(argc, argv));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "train_fast: %s\n%s", e.what(), std::strstr(e.what(), "option") ? kUsage : "");
    return 2;
  }
}

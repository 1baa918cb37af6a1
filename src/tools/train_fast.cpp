// train_fast: trains (and optionally evaluates greedily) a Q-table with the simulator core and the
// agent in one process, no ROS master. Same configuration files, same seeds and same outputs
// (q_table.yaml, episodes.csv) as `roslaunch wallfollow_rl train.launch lockstep:=true`.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/output_lock.hpp"
#include "wallfollow_rl/parallel_for.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "tool_args.hpp"
#include "wallfollow_rl/training_eta.hpp"
#include "wallfollow_rl/greedy_evaluation.hpp"
#include "wallfollow_rl/training_run.hpp"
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
    "                           (these four hold for training, selection, lap checks and --eval alike;\n"
    "                           unset: the preset's training.conditions, else the defaults)\n"
    "  --randomise-latency MIN,MAX      training only: at every episode's reset draw the latency (s),\n"
    "  --randomise-dropout MIN,MAX      the dropout share, the scan rate (Hz) uniformly from the range\n"
    "  --randomise-scan-rate MIN,MAX    and the acceleration limits on with chance P, from a generator of\n"
    "  --randomise-accel-limits P       its own seeded from the simulator seed (default: the preset's\n"
    "                                   training.randomise, flag by flag, except a condition held by\n"
    "                                   --scan-rate, --latency, --accel-limits, --dropout or the preset's\n"
    "                                   training.conditions; none without one)\n"
    "  --no-randomise           draw nothing of the preset's training.randomise (its conditions hold)\n"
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
    "  --select-every N         every N episodes from --select-from on (and after the last) keep the table in\n"
    "                           out/checkpoints/; when training ends drive each from every start of the\n"
    "                           --select-worlds greedily, and their mean and vote (two tables made of them),\n"
    "                           and keep the best (most time in band among those nearly as crash-free as the\n"
    "                           safest, below) as q_table.yaml;\n"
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
    "                           (default: the preset's training.select_margin, the default preset's 0.01; else\n"
    "                           0.03; 0: the most crash-free wins)\n"
    "  --controller NAME        what --eval drives: table (the trained or --table table, default), pd (the\n"
    "                           PD baseline), pd_actions (the PD's turn rate snapped to the nearest of the\n"
    "                           preset's five actions, at its linear speed: what the action set allows) or\n"
    "                           hand (the hand-written 60-state table); with pd, pd_actions or hand,\n"
    "                           --episodes 0 needs no --table\n"
    "  --eval-start NAME        evaluate only from this start (of each --eval-world that has it)\n"
    "  --threads N              threads that drive the starts of the selection and of --eval side by side\n"
    "                           (default: every core; the choice and the output are the same for any N;\n"
    "                           1 when several runs share the cores)\n"
    "  --quiet                  no progress line\n";

struct Options
{
  // --episodes, --select-every, --select-margin, --select-from, --world, --select-worlds, --out and
  // the conditions: what the preset's recipe does not decide (resolveTrainingPlan).
  wf::TrainingAsk ask;
  std::string worlds_dir;
  std::string eval_world;
  std::string algorithm = "sarsa_lambda";
  long seed = 1;
  long sim_seed = -1;
  std::string preset = "default";
  std::vector<std::string> sets;
  std::string watched;
  std::string start_selection = "cycle";
  bool noise = true;
  std::string out;
  double eval_seconds = 0.0;
  bool quiet = false;
  int threads = wf::defaultThreads();
  std::string table;
  std::string trajectory;
  double initial_q = 0.0;
  int lap_check_every = 0;
  std::string lap_check_start;
  double lap_check_seconds = 300.0;
  std::string controller = "table";
  std::string eval_start;
  bool list_algorithms = false;
  double select_seconds = 150.0;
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
      o.ask.world = value();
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
      o.ask.episodes = parseInt(flag, value());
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
      o.ask.conditions.scan_rate = parseDouble(flag, value());
    else if (flag == "--latency")
      o.ask.conditions.latency = parseDouble(flag, value());
    else if (flag == "--accel-limits")
      o.ask.conditions.accel_limits = true;
    else if (flag == "--dropout")
      o.ask.conditions.dropout = parseDouble(flag, value());
    else if (flag == "--no-randomise")
      o.ask.no_randomise = true;
    else if (flag == "--randomise-latency")
      o.ask.randomise.latency = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-dropout")
      o.ask.randomise.dropout = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-scan-rate")
      o.ask.randomise.scan_rate = wf::parseValueRange(value(), flag);
    else if (flag == "--randomise-accel-limits")
      o.ask.randomise.accel_limits = parseDouble(flag, value());
    else if (flag == "--out")
      o.out = value();
    else if (flag == "--eval")
      o.eval_seconds = parseDouble(flag, value());
    else if (flag == "--quiet")
      o.quiet = true;
    else if (flag == "--threads")
    {
      o.threads = parseInt(flag, value());
      if (o.threads < 1)
        throw std::invalid_argument("--threads must be at least 1");
    }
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
      o.ask.select_every = parseInt(flag, value());
    }
    else if (flag == "--select-from")
      o.ask.select_from = parseInt(flag, value());
    else if (flag == "--select-worlds")
      o.ask.select_worlds = value();
    else if (flag == "--select-seconds")
      o.select_seconds = parseDouble(flag, value());
    else if (flag == "--select-margin")
    {
      o.ask.select_margin = parseDouble(flag, value());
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
  if (o.controller != "table" && o.controller != "pd" && o.controller != "hand" && o.controller != "pd_actions")
    throw std::invalid_argument("--controller must be table, pd, pd_actions or hand");
  const std::optional<int>& episodes = o.ask.episodes;
  if (episodes && (*episodes < 0 || (*episodes == 0 && o.table.empty() && o.controller == "table")))
    throw std::invalid_argument("--episodes must be >= 1 (0 only with --table)");
  if (o.seed < 0)
    throw std::invalid_argument("--seed must be >= 0");
  if (o.eval_seconds < 0.0)
    throw std::invalid_argument("--eval must be >= 0 s");
  if (o.ask.select_every && *o.ask.select_every < 0)
    throw std::invalid_argument("--select-every must be >= 0");
  if (!(o.select_seconds > 0.0))
    throw std::invalid_argument("--select-seconds must be > 0 s");
  if (o.ask.select_margin && !(*o.ask.select_margin >= 0.0 && *o.ask.select_margin <= 1.0))
    throw std::invalid_argument("--select-margin must be between 0 and 1");
  if (o.ask.select_every && *o.ask.select_every > 0 && o.out.empty())
    throw std::invalid_argument("--select-every needs --out (where the chosen table goes)");
  const wf::FixedConditions& held = o.ask.conditions;
  if (held.scan_rate && !(*held.scan_rate > 0.0 && *held.scan_rate <= wf::kMaxScanRate))
    throw std::invalid_argument("--scan-rate must be in (0, 1000] Hz, as the simulator node's ~scan_rate");
  if (held.latency && !(*held.latency >= 0.0 && *held.latency <= wf::kMaxLatency))
    throw std::invalid_argument("--latency must be between 0 and 1 s");
  if (held.dropout && !(*held.dropout >= 0.0 && *held.dropout <= 1.0))
    throw std::invalid_argument("--dropout must be between 0 and 1");
  const std::string randomise_problem = o.ask.randomise.problem();
  if (!randomise_problem.empty())
    throw std::invalid_argument("--randomise-*: " + randomise_problem);
  if (o.lap_check_every < 0)
    throw std::invalid_argument("--lap-check-every must be >= 0");
  if (!(o.lap_check_seconds > 0.0))
    throw std::invalid_argument("--lap-check-seconds must be > 0 s");
  return o;
}

// The worlds of a list (world_list.hpp), bare names from the package's worlds/.
std::vector<std::pair<std::string, wf::World>> loadWorlds(const std::string& list, const std::string& pkg)
{
  return wf::loadWorldList(list, pkg + "/worlds");
}

// What the command line left to the preset's training recipe (its `training` map, after --set):
// TrainingRun's one resolution, then the checks that depend on it.
wf::TrainingPlan planOf(const Options& o, const YAML::Node& preset, const std::string& preset_path)
{
  wf::TrainingAsk ask = o.ask;
  ask.out = o.out;
  ask.out_name = "--out";
  std::vector<std::string> notes;
  wf::TrainingPlan plan = wf::resolveTrainingPlan(wf::trainingRecipeFromYaml(preset, preset_path), ask, &notes);
  if (plan.select_from < -1 || plan.select_from > plan.episodes)
    throw std::invalid_argument("--select-from must be between 0 and --episodes");
  for (const std::string& note : notes)
    std::fprintf(stderr, "train_fast: %s\n", note.c_str());
  plan.select_seconds = o.select_seconds;
  return plan;
}

// The run's set-up (setUpExperiment): the preset tree (with --set), the strategy, the starting table.
// With --episodes 0 a --table is only driven, with the discretiser and actions it was trained with.
wf::Experiment setUp(const Options& o, int episodes, YAML::Node root, const std::string& preset_path)
{
  root["seed"] = o.seed;
  wf::ExperimentRequest request;
  request.algorithm = o.algorithm;
  request.source = preset_path;
  request.also_allowed = { "seed" };
  request.seed = static_cast<std::uint64_t>(o.seed);
  request.table = o.table;
  request.learns = episodes > 0;
  request.initial_q = o.initial_q;
  const std::unique_ptr<wf::StrategyLoader> loader = wf::tools::strategyLoader("train_fast");
  return wf::setUpExperiment(root, request, loader.get());
}

// Trains through `training` from `source`, with the progress line; prints the timing line.
void train(const Options& o, const wf::TrainingPlan& plan, wf::TrainingRun& training, wf::StepSource& source,
           const std::vector<std::pair<std::string, wf::World>>& worlds, const wf::Agent& agent)
{
  const auto t0 = std::chrono::steady_clock::now();
  long steps = 0;
  const double fastest_rate =
      std::max(plan.conditions.over().scan_rate, plan.randomise.scan_rate ? plan.randomise.scan_rate->max : 0.0);
  wf::TrainingEta eta(1, plan.episodes, agent.config().episode.time_limit * fastest_rate);
  training.train(source, [&](const wf::EpisodeSummary& s) {
    steps += s.steps;
    const double so_far = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    eta.add(s.episode, s.steps, so_far);
    if (!o.quiet && (s.episode % 50 == 0 || s.episode == plan.episodes))
    {
      std::fprintf(stderr, "\r\033[K[train_fast] episode %d/%d  eps %.3f  steps %d  return %.1f  end %s  %s so far, ETA %s",
                   s.episode, plan.episodes, s.epsilon, s.steps, s.total_reward, wf::endReasonName(s.end),
                   wf::formatDuration(so_far).c_str(), wf::formatDuration(eta.secondsLeft()).c_str());
    }
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet && plan.episodes > 0)
    std::fprintf(stderr, "\n");  // ends the progress line
  std::string trained_on = worlds.front().second.name;
  if (worlds.size() > 1)
    trained_on = std::to_string(worlds.size()) + " worlds (" + trained_on + ", ...)";
  std::printf("trained %s on %s: %d episodes, %ld steps in %.2f s wall (%.0f steps/s)\n", o.algorithm.c_str(),
              trained_on.c_str(), plan.episodes, steps, wall, steps / std::max(wall, 1e-9));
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
  const wf::TrainingPlan plan = planOf(o, preset, preset_path);
  // One output folder, one writer: before anything in it is read or written.
  std::unique_ptr<wf::OutputLock> lock;
  if (!o.out.empty())
    lock = wf::OutputLock::acquire(o.out, "train_fast");
  const auto train_worlds = loadWorlds(plan.world + (o.worlds_dir.empty() ? "" : ",dir:" + o.worlds_dir), pkg);
  const wf::Experiment experiment = setUp(o, plan.episodes, preset, preset_path);
  const wf::AgentConfig& config = experiment.config;
  // The conditions held for the run: the flags', else the preset's training.conditions.
  const wf::EpisodeConditions held = plan.conditions.over();
  wf::checkScanPeriod(held.scan_rate, config.episode,
                      o.ask.conditions.scan_rate ? "--scan-rate" : "training.conditions.scan_rate");
  const std::string watched_path = o.watched.empty() ? pkg + "/config/watched_states.yaml" : o.watched;
  auto agent = std::make_shared<wf::Agent>(config, experiment.strategy, wf::WatchedStates::load(watched_path));
  if (experiment.start)
    agent->setTable(*experiment.start);

  const long sim_seed = o.sim_seed < 0 ? o.seed : o.sim_seed;
  wf::InProcessConfig ip = wf::inProcessConfig(static_cast<std::uint64_t>(sim_seed), o.noise, held.scan_rate);
  wf::setRealism(ip, held.latency, held.accel_limits, held.dropout);
  wf::QTableMetadata md = experiment.metadata(WALLFOLLOW_RL_VERSION);
  md.world = train_worlds.front().first;
  for (std::size_t i = 1; i < train_worlds.size(); ++i)
    md.world += "," + train_worlds[i].first;
  md.sim_seed = static_cast<std::uint64_t>(sim_seed);
  md.config.recipe = { plan.episodes,      plan.select_every, plan.select_margin, plan.world,
                       plan.select_worlds, plan.randomise,    plan.conditions,    plan.select_robust_to };
  md.config.scan_rate = held.scan_rate;

  wf::TrainingOutput output;
  output.out = o.out;
  output.worlds_dir = pkg + "/worlds";
  output.select_worlds_name = "--select-worlds";
  output.select_threads = o.threads;
  // Selection, lap checks and --eval judge under fixed conditions (ip); only training draws them.
  wf::TrainingRun training(plan, output, *agent, md, ip, 0, [&o](const std::string& line) {
    if (!o.quiet)
      std::fprintf(stderr, "\r\033[K[train_fast] %s\n", line.c_str());
  });
  if (o.lap_check_every > 0 && plan.episodes > 0)
  {
    const wf::World& world = train_worlds.front().second;
    if (world.lap.empty())
      throw std::invalid_argument("--lap-check-every: world '" + world.name + "' has no lap");
    if (!o.lap_check_start.empty() && !world.findStart(o.lap_check_start))
      throw std::invalid_argument("--lap-check-start: world '" + world.name + "' has no start '" +
                                  o.lap_check_start + "'");
    training.checkLaps(world, o.lap_check_every, o.lap_check_start, o.lap_check_seconds);
  }
  wf::StartSelector::Mode mode;
  if (!wf::StartSelector::parseMode(o.start_selection, &mode))
    throw std::invalid_argument("--start-selection must be cycle or random");
  std::vector<wf::World> worlds;
  for (const auto& w : train_worlds)
    worlds.push_back(w.second);
  wf::InProcessConfig train_ip = ip;
  train_ip.randomise = plan.randomise;
  wf::InProcessEpisodes source(worlds, train_ip, agent, mode, static_cast<std::uint64_t>(o.seed));
  train(o, plan, training, source, train_worlds, *agent);
  const std::string lap_report = training.lapReport();
  if (!lap_report.empty())
    std::printf("%s\n", lap_report.c_str());
  training.writeLastTable();
  const wf::QTableFile result = training.choose();
  if (training.selects())
    std::printf("selected: %s\n", result.metadata.selection.c_str());
  if (!o.out.empty())
    std::printf("table: %s/q_table.yaml\n", o.out.c_str());

  if (o.eval_seconds > 0.0)
  {
    wf::GreedyEvaluation how;
    how.controller = o.controller;
    how.seconds = o.eval_seconds;
    how.start = o.eval_start;
    how.trajectory = o.trajectory;
    how.package_version = WALLFOLLOW_RL_VERSION;
    how.threads = o.threads;
    wf::evaluateGreedy(how, config, result.table, o.eval_world.empty() ? train_worlds : loadWorlds(o.eval_world, pkg),
                       ip, stdout);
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

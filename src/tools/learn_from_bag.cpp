// learn_from_bag: offline RL from recorded runs (docs/rosbag.md). Reads the `transition` messages
// of one or more bags (or, without them, the scans and commands), runs N sweeps of an update
// strategy over them and writes a q_table.yaml like online training does.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/q_table_file.hpp"
#include "wallfollow_rl/bag_steps.hpp"
#include "wallfollow_rl/experiment_setup.hpp"
#include "wallfollow_rl/offline_learner.hpp"
#include "tool_args.hpp"

#ifndef WALLFOLLOW_RL_VERSION
#define WALLFOLLOW_RL_VERSION "unknown"
#endif

namespace wf = wallfollow_rl;

namespace
{
const char* const kUsage =
    "usage: learn_from_bag --out FILE [options] BAG [BAG...]\n"
    "  --out FILE               the Q-table YAML to write (atomically)\n"
    "  --algorithm NAME         update strategy: a plugin pluginlib finds, this package's or another's\n"
    "                           (--list-algorithms; default q_learning)\n"
    "  --list-algorithms        print the strategies --algorithm accepts, one a line, and exit\n"
    "  --sweeps N               passes over the data (default 20)\n"
    "  --seed N                 seed of the strategy's randomness (default 1)\n"
    "  --preset NAME|PATH       default | paper | a YAML file (default: default): alpha, gamma, decision, reward, "
    "state\n"
    "  --set KEY=VALUE          override a preset value, e.g. gamma=0.9 or decision=every_step\n"
    "  --source auto|transition|scan  transition messages, or steps rebuilt from scan + cmd_vel + collision\n"
    "                           (auto: transitions when the bags have them; default auto)\n"
    "  --ns NS                  the topics are under namespace NS (e.g. /robot1)\n"
    "  --state-from FILE        take the state discretiser from this table's metadata (the table the\n"
    "                           recorded learner drove), instead of the preset's\n"
    "  --table FILE             start from this table instead of zeros\n"
    "  --epsilon E              Expected SARSA's target policy epsilon (default: the preset's epsilon_end)\n"
    "  --initial-q V            value of every pair before learning (default 0); a low value keeps\n"
    "                           actions the recording never took from looking best\n"
    "Bags are read in the order given (the parts of a split recording: in order).\n";

struct Options
{
  std::string out;
  std::string algorithm = "q_learning";
  int sweeps = 20;
  long seed = 1;
  std::string preset = "default";
  std::vector<std::string> sets;
  std::string source = "auto";
  std::string ns;
  std::string state_from;
  std::string table;
  double epsilon = -1.0;
  double initial_q = 0.0;
  std::vector<std::string> bags;
  bool list_algorithms = false;
};

using wf::tools::parseDouble;
using wf::tools::parseLong;

Options parse(int argc, char** argv)
{
  Options o;
  wallfollow_rl::tools::ArgCursor args(argc, argv);
  while (args.next())
  {
    const std::string flag = args.flag();
    auto value = [&args] { return args.value(); };
    if (flag == "--out")
      o.out = value();
    else if (flag == "--algorithm")
      o.algorithm = value();
    else if (flag == "--sweeps")
      o.sweeps = static_cast<int>(parseLong(flag, value()));
    else if (flag == "--seed")
      o.seed = parseLong(flag, value());
    else if (flag == "--preset")
      o.preset = value();
    else if (flag == "--set")
      o.sets.push_back(value());
    else if (flag == "--source")
      o.source = value();
    else if (flag == "--ns")
      o.ns = value();
    else if (flag == "--state-from")
      o.state_from = value();
    else if (flag == "--table")
      o.table = value();
    else if (flag == "--epsilon")
      o.epsilon = parseDouble(flag, value());
    else if (flag == "--initial-q")
      o.initial_q = parseDouble(flag, value());
    else if (flag == "--list-algorithms")
      o.list_algorithms = true;
    else if (flag == "--help" || flag == "-h")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else if (!flag.empty() && flag[0] == '-')
      throw std::invalid_argument("unknown option " + flag);
    else
      o.bags.push_back(flag);
  }
  if (o.list_algorithms)
    return o;
  if (o.out.empty())
    throw std::invalid_argument("--out is required");
  if (o.bags.empty())
    throw std::invalid_argument("no bag given");
  if (o.sweeps < 1)
    throw std::invalid_argument("--sweeps must be >= 1");
  if (o.seed < 0)
    throw std::invalid_argument("--seed must be >= 0");
  if (o.source != "auto" && o.source != "transition" && o.source != "scan")
    throw std::invalid_argument("--source must be auto, transition or scan, got '" + o.source + "'");
  return o;
}

int run(const Options& o)
{
  if (o.list_algorithms)
  {
    wf::tools::printAlgorithms("learn_from_bag");
    return 0;
  }
  const std::string preset_path = wf::tools::presetPath(o.preset, wf::tools::packageDir());
  wf::ExperimentRequest request;
  request.algorithm = o.algorithm;
  request.source = preset_path;
  request.also_allowed = { "seed" };
  request.seed = static_cast<std::uint64_t>(o.seed);
  request.state_from = o.state_from;
  request.table = o.table;
  request.initial_q = o.initial_q;
  const std::unique_ptr<wf::StrategyLoader> loader = wf::tools::strategyLoader("learn_from_bag");
  const wf::Experiment experiment = wf::setUpExperiment(wf::presetTree(preset_path, o.sets), request, loader.get());
  const wf::AgentConfig& config = experiment.config;

  wf::BagStepsOptions bo;
  bo.ns = o.ns;
  bo.source = o.source;
  bo.state = config.state;
  bo.reward = config.reward;
  bo.end_on_collision = config.episode.end_on_collision;
  const wf::BagSteps data = wf::readBagSteps(o.bags, bo);
  if (data.steps.empty())
    throw std::runtime_error("the bags hold no usable steps (" + data.source + ")");

  wf::OfflineConfig oc;
  oc.sweeps = o.sweeps;
  oc.seed = static_cast<std::uint64_t>(o.seed);
  oc.decision = config.decision;
  oc.discount = config.discount;
  oc.epsilon = o.epsilon >= 0.0 ? o.epsilon : config.exploration.epsilon_end;
  oc.temperature = config.exploration.temperature;
  oc.num_states = wf::StateSpace(config.state).numStates();
  wf::OfflineLearner learner(experiment.strategy, oc);
  if (experiment.start)
    learner.setTable(*experiment.start);
  const wf::SweepStats stats = learner.learn(data.steps);

  wf::QTableMetadata md = experiment.metadata(WALLFOLLOW_RL_VERSION);
  md.episodes_done = data.episodes;
  md.episodes_total = data.episodes;
  std::string bags;
  for (const std::string& b : o.bags)
    bags += (bags.empty() ? "" : ",") + b;
  md.note = "offline: source_bags " + bags + "; source " + data.source + "; sweeps " + std::to_string(o.sweeps) +
            "; steps " + std::to_string(data.steps.size()) + "; epsilon " + wf::formatDouble(oc.epsilon) +
            "; preset " + preset_path + "; initial_q " + (o.table.empty() ? wf::formatDouble(o.initial_q) : o.table);
  wf::saveQTable(o.out, learner.tableFile(md));

  std::printf(
      "learn_from_bag: %zu steps in %d episodes from %zu bag(s) (%s), %s, %d sweeps: %ld updates/sweep, "
      "%ld skipped; table: %s\n",
      data.steps.size(), data.episodes, o.bags.size(), data.source.c_str(), o.algorithm.c_str(), o.sweeps,
      stats.updates, stats.skipped, o.out.c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  try
  {
    return run(parse(argc, argv));
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "learn_from_bag: %s\n%s", e.what(), kUsage);
    return 1;
  }
}

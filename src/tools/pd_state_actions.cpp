// What the PD baseline does in each discrete state: drives the hand-tuned PD wall follower
// in-process from every start of a world, discretises each scan as the learner does and maps each
// PD command to the nearest of the five actions. Prints, for the watched states, the share of
// scans in which that action was the watched "correct" one -- the learner's watched-state ratio,
// measured on a controller that was not learned -- and writes the counts of all 60 states as CSV.
// A learner-independent check of the watched-state file (README "Results").
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/pd_wall_follower.hpp"
#include "wallfollow_rl/recorded_actions.hpp"
#include "wallfollow_rl/sim_world.hpp"
#include "wallfollow_rl/state_space.hpp"
#include "tool_args.hpp"
#include "wallfollow_rl/watched_states.hpp"
#include "wallfollow_rl/world.hpp"

namespace wf = wallfollow_rl;

namespace
{
const char* const kUsage =
    "usage: pd_state_actions [options]\n"
    "  --world NAME|PATH   world (default paper; a bare name means worlds/NAME.yaml)\n"
    "  --seconds S         simulated seconds from each start, or until a collision (default 300)\n"
    "  --preset NAME|PATH  the state discretisation: sixty_states | paper | a YAML file of the paper's 60 states\n"
    "                      (default: sixty_states)\n"
    "  --watched PATH      watched states (default config/watched_states.yaml)\n"
    "  --seed S            simulator and scan-noise seed (default 1)\n"
    "  --no-noise          exact scans\n"
    "  --out PATH          write scans per state and nearest PD action as CSV\n"
    "The PD uses its built-in gains, which config/pd_follower.yaml repeats.\n";

struct Options
{
  std::string world = "paper";
  double seconds = 300.0;
  std::string preset = "sixty_states";
  std::string watched;
  long seed = 1;
  bool noise = true;
  std::string out;
};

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
    else if (flag == "--seconds")
      o.seconds = wf::tools::parseDouble(flag, value());
    else if (flag == "--preset")
      o.preset = value();
    else if (flag == "--watched")
      o.watched = value();
    else if (flag == "--seed")
      o.seed = wf::tools::parseLong(flag, value());
    else if (flag == "--no-noise")
      o.noise = false;
    else if (flag == "--out")
      o.out = value();
    else if (flag == "--help" || flag == "-h")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else
      throw std::invalid_argument("unknown option '" + flag + "'");
  }
  if (!(o.seconds > 0.0))
    throw std::invalid_argument("--seconds must be > 0");
  if (o.seed < 0)
    throw std::invalid_argument("--seed must be >= 0");
  return o;
}

using Row = std::array<long, wf::kNumActions>;
using Counts = std::array<Row, wf::kNumStates>;

long scansOf(const Row& row)
{
  return std::accumulate(row.begin(), row.end(), 0L);
}

int run(const Options& o)
{
  const std::string pkg = wf::tools::packageDir(WALLFOLLOW_RL_SOURCE_DIR);
  const wf::World world = wf::loadWorld(wf::resolveWorldPath(o.world, pkg + "/worlds", ""));
  const std::string preset_path = wf::tools::presetPath(o.preset, pkg);
  const wf::AgentConfig config = wf::agentConfigFromYaml(
      wf::loadYamlFile(preset_path), preset_path,
      wf::strategySectionNames(wf::tools::strategyLoader("pd_state_actions")->names()));
  const wf::WatchedStates watched =
      wf::WatchedStates::load(o.watched.empty() ? pkg + "/config/watched_states.yaml" : o.watched);
  const wf::StateSpace space(config.state);
  if (!space.isPaperLayout())
  {
    // The watched states, and this tool's table of them, are the paper's 60 states.
    throw std::invalid_argument("preset '" + preset_path + "' has " + std::to_string(space.numStates()) +
                                " states; the watched states exist only in the paper's 60 (use --preset sixty_states "
                                "or paper)");
  }
  const wf::PdWallFollower pd;

  const wf::InProcessConfig ip = wf::inProcessConfig(static_cast<std::uint64_t>(o.seed), o.noise);
  wf::SimWorld sim(world, ip.sim);
  const double period = 1.0 / ip.scan_rate;  // s: one scan and one command
  const int steps = static_cast<int>(std::ceil(o.seconds / period));

  const wf::ScanView layout = wf::scanLayoutOf(sim.config());
  Counts counts{};
  std::vector<float> ranges;
  for (const wf::Start& start : world.starts)
  {
    sim.reset(start.pose);
    sim.takeCollisions();
    int step = 0;
    bool collided = false;
    int driving = wf::kStraight;  // the PD's last command as an action (state.previous_action)
    for (; step < steps && !collided; ++step)
    {
      sim.scan(ranges);
      wf::ScanView view = layout;
      view.ranges = ranges.data();
      view.size = ranges.size();
      const int state = space.stateOf(view, driving);
      const wf::PdCommand cmd = pd.compute(view);
      driving = wf::nearestAction(cmd.w);
      ++counts[static_cast<std::size_t>(state)][static_cast<std::size_t>(driving)];
      sim.setCommand(cmd.v, cmd.w, sim.time());
      sim.step(period);
      collided = !sim.takeCollisions().empty();
    }
    std::printf("PD from %-12s %6.1f s%s\n", start.name.c_str(), step * period, collided ? "  collision" : "");
  }

  std::printf("\nwatched states: scans, the PD's nearest action (share of scans), share that is the watched one\n");
  for (int a = 0; a < wf::kNumActions; ++a)
  {
    long visits = 0;
    long agree = 0;
    for (int s : watched.statesOf(a))
    {
      const Row& row = counts[static_cast<std::size_t>(s)];
      const long n = scansOf(row);
      visits += n;
      agree += row[static_cast<std::size_t>(a)];
      std::printf("  %-12s %-48s %6ld", wf::actionName(a).c_str(), wf::paperStateSpace().label(s).c_str(), n);
      for (int b = 0; b < wf::kNumActions; ++b)
      {
        if (n > 0 && row[static_cast<std::size_t>(b)] > 0)
          std::printf("  %s %.2f", wf::actionName(b).c_str(),
                      static_cast<double>(row[static_cast<std::size_t>(b)]) / n);
      }
      std::printf("\n");
    }
    if (visits > 0)
      std::printf("%s: %.2f of %ld scans in its watched states\n", wf::actionName(a).c_str(),
                  static_cast<double>(agree) / visits, visits);
    else
      std::printf("%s: its watched states were not visited\n", wf::actionName(a).c_str());
  }

  if (!o.out.empty())
  {
    std::ofstream f(o.out);
    if (!f)
      throw std::runtime_error("cannot write " + o.out);
    f << "state,label,scans";
    for (const std::string& name : wf::actionNames())
      f << ',' << name;
    f << ",watched\n";
    for (int s = 0; s < wf::kNumStates; ++s)
    {
      const Row& row = counts[static_cast<std::size_t>(s)];
      const long n = scansOf(row);
      f << s << ",\"" << wf::paperStateSpace().label(s) << "\"," << n;
      for (long c : row)
        f << ',' << c;
      const int correct = watched.correctAction(s);
      f << ',' << (correct < 0 ? std::string() : wf::actionName(correct)) << '\n';
    }
    if (!f)
      throw std::runtime_error("error writing " + o.out);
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
    std::cerr << "pd_state_actions: " << e.what() << "\n" << kUsage;
    return 2;
  }
}

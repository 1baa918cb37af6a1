// The simulator node's parameters (simulator_params.hpp).
#include "simulator_params.hpp"

#include "wallfollow_rl/agent_config.hpp"
#include "wallfollow_rl/training_run.hpp"

#include <cmath>
#include <optional>
#include <tuple>
#include <sstream>
#include <string>
#include <vector>

namespace wallfollow_rl
{
namespace
{
constexpr const char* kLog = "simulator";
}  // namespace

bool readSimulatorParams(PrivateParams& params, const ros::NodeHandle& pnh, SimulatorParams* out)
{
  SimulatorParams& p = *out;
  params.get("world", p.world);
  params.get("worlds_dir", p.worlds_dir);
  params.get("launch_dir", p.launch_dir);
  params.get("start", p.start);
  params.get("model", p.model);
  params.get("lockstep", p.lockstep);
  // Each of the four conditions set holds over ~training_preset's training.conditions.
  FixedConditions given;
  if (params.getIfSet("scan_rate", p.scan_rate))
    given.scan_rate = p.scan_rate;
  params.get("real_time_factor", p.real_time_factor);
  params.get("physics_substeps", p.physics_substeps);
  params.get("noise", p.noise);
  params.get("seed", p.seed);
  params.get("no_return", p.no_return);
  params.get("cmd_timeout", p.cmd_timeout);
  params.get("lockstep_warn_after", p.lockstep_warn_after);
  params.get("odom_noise_linear", p.odom_noise_linear);
  params.get("odom_noise_angular", p.odom_noise_angular);
  if (params.getIfSet("latency", p.latency))
    given.latency = p.latency;
  if (params.getIfSet("accel_limits", p.accel_limits))
    given.accel_limits = p.accel_limits;
  if (params.getIfSet("dropout", p.dropout))
    given.dropout = p.dropout;
  params.get("publish_tf", p.publish_tf);
  params.get("publish_map_tf", p.publish_map_tf);
  params.get("frame_prefix", p.frame_prefix);
  params.get("trail_length", p.trail_length);
  params.get("marker_rate", p.marker_rate);
  params.get("collision_lead", p.collision_lead);
  params.get("record", p.record);
  params.get("lockstep_clock_rate", p.lockstep_clock_rate);
  params.get("loop_group", p.loop_group);

  const auto bad = [&pnh](const std::string& name, const std::string& why) {
    ROS_FATAL_STREAM_NAMED(kLog, "parameter " << pnh.resolveName(name) << ": " << why);
    return false;
  };
  // Randomised ranges: "MIN,MAX" (or "[MIN, MAX]"); empty or unset: not randomised.
  std::string latency_range;
  std::string dropout_range;
  std::string scan_rate_range;
  params.get("randomise_latency", latency_range);
  params.get("randomise_dropout", dropout_range);
  params.get("randomise_scan_rate", scan_rate_range);
  for (const auto& range : { std::make_tuple("randomise_latency", &latency_range, &p.randomise.latency),
                             std::make_tuple("randomise_dropout", &dropout_range, &p.randomise.dropout),
                             std::make_tuple("randomise_scan_rate", &scan_rate_range, &p.randomise.scan_rate) })
  {
    if (std::get<1>(range)->empty())
      continue;
    try
    {
      *std::get<2>(range) = parseValueRange(*std::get<1>(range), pnh.resolveName(std::get<0>(range)));
    }
    catch (const std::invalid_argument& e)
    {
      ROS_FATAL_STREAM_NAMED(kLog, "parameter " << e.what());
      return false;
    }
  }
  double accel_chance = -1.0;
  params.get("randomise_accel_limits", accel_chance);
  if (accel_chance >= 0.0)
    p.randomise.accel_limits = accel_chance;
  // A training run's preset says what it trains on: the world (when ~world is empty), the
  // conditions held (each that no parameter sets) and those drawn at every reset (each that no
  // ~randomise_* parameter sets and none held), as the learner resolves them (resolveConditions;
  // the learner tells of a parameter that overrides the preset).
  std::string training_preset;
  params.get("training_preset", training_preset);
  bool training_randomise = true;
  params.get("training_randomise", training_randomise);
  if (!training_preset.empty())
  {
    TrainingRecipe recipe;
    try
    {
      const std::string path = training_preset.front() == '/' || p.launch_dir.empty() ? training_preset
                                                                                       : p.launch_dir + "/" + training_preset;
      recipe = trainingRecipeFromYaml(loadYamlFile(path), path);
    }
    catch (const std::exception& e)
    {
      return bad("training_preset", e.what());
    }
    if (p.world.empty())
      p.world = recipe.world.empty() ? "paper" : recipe.world;
    TrainingAsk ask;
    ask.randomise = p.randomise;
    ask.no_randomise = !training_randomise;
    ask.conditions = given;
    TrainingPlan plan;
    std::vector<std::string> notes;
    resolveConditions(recipe, ask, &plan, &notes);
    p.randomise = plan.randomise;
    const EpisodeConditions held = plan.conditions.over({ p.scan_rate, p.latency, p.accel_limits, p.dropout });
    p.scan_rate = held.scan_rate;
    p.latency = held.latency;
    p.accel_limits = held.accel_limits;
    p.dropout = held.dropout;
  }
  const std::string randomise_problem = p.randomise.problem();
  if (!randomise_problem.empty())
    return bad("randomise_" + randomise_problem.substr(0, randomise_problem.find(':')),
               randomise_problem.substr(randomise_problem.find(':') + 2));
  if (!(p.scan_rate > 0.0 && p.scan_rate <= 1000.0))
    return bad("scan_rate", "must be in (0, 1000] Hz");
  if (!(p.real_time_factor >= 0.0) || !std::isfinite(p.real_time_factor))
    return bad("real_time_factor", "must be >= 0 (0 = as fast as possible)");
  if (p.physics_substeps < 1 || p.physics_substeps > 1000)
    return bad("physics_substeps", "must be in [1, 1000]");
  if (p.no_return != "zero" && p.no_return != "inf")
    return bad("no_return", "must be \"zero\" or \"inf\"");
  if (!std::isfinite(p.cmd_timeout))
    return bad("cmd_timeout", "must be finite (<= 0 disables it)");
  if (!(p.lockstep_warn_after > 0.0))
    return bad("lockstep_warn_after", "must be > 0 s");
  if (!(p.odom_noise_linear >= 0.0) || !(p.odom_noise_angular >= 0.0))
    return bad("odom_noise_linear/odom_noise_angular", "must be >= 0");
  if (!(p.latency >= 0.0 && p.latency <= kMaxLatency))
  {
    std::ostringstream why;
    why << "must be in [0, " << kMaxLatency << "] s";
    return bad("latency", why.str());
  }
  if (!(p.dropout >= 0.0 && p.dropout <= 1.0))
    return bad("dropout", "must be a share in [0, 1]");
  if (p.trail_length < 0)
    return bad("trail_length", "must be >= 0");
  if (!(p.marker_rate > 0.0))
    return bad("marker_rate", "must be > 0 Hz");
  if (!(p.collision_lead >= 0.0 && p.collision_lead <= 1.0))
    return bad("collision_lead", "must be in [0, 1] s");
  if (!(p.lockstep_clock_rate >= 0.0) || !std::isfinite(p.lockstep_clock_rate))
    return bad("lockstep_clock_rate", "must be >= 0 Hz (0 = every step)");
  if (!findTurtleBot3Model(p.model))
    return bad("model", "'" + p.model + "' is no TurtleBot3 model (" + turtleBot3ModelNames() + ")");
  if (p.world.empty())
    return bad("world", "must name a world (e.g. paper) or a world file (or be left to ~training_preset's training.world)");
  return true;
}

}  // namespace wallfollow_rl

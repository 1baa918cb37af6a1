// Parameter plumbing of the learner node: its own parameters read and checked, and the private
// parameter tree as YAML for the core parser.
#include <yaml-cpp/yaml.h>

#include <xmlrpcpp/XmlRpcValue.h>

#include <filesystem>

#include "learner_setup.hpp"
#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/q_table.hpp"
#include "wallfollow_rl/sim_world.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

bool parseLearnerMode(const std::string& name, LearnerMode* mode)
{
  if (name == "train")
  {
    *mode = LearnerMode::kTrain;
  }
  else if (name == "run")
  {
    *mode = LearnerMode::kRun;
  }
  else if (name == "evaluate")
  {
    *mode = LearnerMode::kEvaluate;
  }
  else
  {
    return false;
  }
  return true;
}

bool readLearnerSettings(PrivateParams& params, const std::string& ns, LearnerSettings* settings)
{
  LearnerSettings& s = *settings;
  params.get("mode", s.mode);
  params.get("preset", s.preset);
  params.get("algorithm", s.algorithm);
  s.episodes_given = params.getIfSet("episodes", s.episodes);
  params.get("out", s.out);
  params.get("q_table", s.q_table);
  params.get("resume", s.resume);
  params.get("checkpoint_every", s.checkpoint_every);
  params.get("sim_seed", s.sim_seed);
  params.get("world", s.world);
  params.get("worlds_dir", s.worlds_dir);
  params.get("launch_dir", s.launch_dir);
  params.get("scan_timeout", s.scan_timeout);
  params.get("lockstep", s.lockstep);
  params.get("model", s.model);
  params.get("marker_frame", s.marker_frame);
  params.get("contact_margin", s.contact_margin);
  params.get("collision_wait", s.collision_wait);
  params.get("start_selection", s.start_selection);
  params.get("watched_states", s.watched_states);
  params.get("use_reset", s.use_reset);
  params.get("progress_period", s.progress_period);
  params.get("reset_retry", s.reset_retry);
  params.get("compare_recorded", s.compare_recorded);
  params.get("bag_end_timeout", s.bag_end_timeout);
  params.get("bag", s.bag);
  params.get("bag_start", s.bag_start);
  params.get("bag_start_timeout", s.bag_start_timeout);
  params.get("wait_for_recorder", s.wait_for_recorder);
  params.get("max_step_rate", s.max_step_rate);
  params.get("wait_for_episode_subscriber", s.wait_for_episode_subscriber);
  params.get("min_scan_returns", s.min_scan_returns);
  params.get("loop_group", s.loop_group);
  s.select_every_given = params.getIfSet("select_every", s.select_every);
  params.get("select_from", s.select_from);
  params.get("select_worlds", s.select_worlds);
  params.get("select_seconds", s.select_seconds);
  s.select_margin_given = params.getIfSet("select_margin", s.select_margin);
  params.get("noise", s.noise);
  // Train: each one set holds over the preset's training.conditions (LearnerSetup::applyRecipe).
  if (params.getIfSet("scan_rate", s.scan_rate))
    s.conditions_given.scan_rate = s.scan_rate;
  if (params.getIfSet("latency", s.latency))
    s.conditions_given.latency = s.latency;
  if (params.getIfSet("accel_limits", s.accel_limits))
    s.conditions_given.accel_limits = s.accel_limits;
  if (params.getIfSet("dropout", s.dropout))
    s.conditions_given.dropout = s.dropout;
  s.out = resolveLaunchPath(s.launch_dir, s.out);
  s.q_table = resolveLaunchPath(s.launch_dir, s.q_table);
  s.watched_states = resolveLaunchPath(s.launch_dir, s.watched_states);
  if (!parseLearnerMode(s.mode, &s.mode_id))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/mode must be train, run or evaluate, got '" << s.mode << "'");
    return false;
  }
  if (s.episodes < 1 || s.checkpoint_every < 0)
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/episodes must be >= 1 and " << ns << "/checkpoint_every >= 0");
    return false;
  }
  if (s.select_every < 0 || s.select_from < -1 || !(s.select_seconds > 0.0) ||
      !(s.scan_rate > 0.0 && s.scan_rate <= 1000.0) || !(s.select_margin >= 0.0 && s.select_margin <= 1.0))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/select_every must be >= 0, " << ns << "/select_from >= -1, " << ns
                                    << "/select_seconds > 0, " << ns << "/scan_rate in (0, 1000] Hz, "
                                    << ns << "/select_margin between 0 and 1");
    return false;
  }
  if (!(s.latency >= 0.0 && s.latency <= kMaxLatency) || !(s.dropout >= 0.0 && s.dropout <= 1.0))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/latency must be in [0, " << kMaxLatency << "] s and " << ns
                                    << "/dropout in [0, 1], got " << s.latency << " and " << s.dropout);
    return false;
  }
  if (!(s.contact_margin >= 0.0 && s.contact_margin <= 1.0) || !(s.collision_wait >= 0.0 && s.collision_wait <= 1.0))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/contact_margin must be between 0 and 1 m and " << ns
                                    << "/collision_wait between 0 and 1 s, got " << s.contact_margin << " and "
                                    << s.collision_wait);
    return false;
  }
  if (!findTurtleBot3Model(s.model))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/model must be a TurtleBot3 model (" << turtleBot3ModelNames() << "), got '"
                                    << s.model << "'");
    return false;
  }
  if (s.min_scan_returns < 1)
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/min_scan_returns must be >= 1, got " << s.min_scan_returns);
    return false;
  }
  if (s.mode_id == LearnerMode::kTrain && s.out.empty())
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/out (the output directory) is required in train mode");
    return false;
  }
  if (s.mode_id != LearnerMode::kTrain && s.q_table.empty())
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/q_table is required in " << s.mode << " mode");
    return false;
  }
  StartSelector::Mode start_mode;
  if (!StartSelector::parseMode(s.start_selection, &start_mode))
  {
    ROS_ERROR_STREAM_NAMED(kLog, ns << "/start_selection must be cycle or random, got '" << s.start_selection << "'");
    return false;
  }
  return true;
}

std::string resolveLaunchPath(const std::string& launch_dir, const std::string& path)
{
  if (path.empty() || path[0] == '/' || launch_dir.empty())
  {
    return path;
  }
  return (std::filesystem::path(launch_dir) / path).string();
}

YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value)
{
  // XmlRpcValue's accessors are non-const; it is copied so that the caller's tree stays untouched.
  XmlRpc::XmlRpcValue v = value;
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(formatDouble(static_cast<double>(v)));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node list(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i)
      {
        list.push_back(xmlRpcToYaml(v[i]));
      }
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it)
      {
        map[it->first] = xmlRpcToYaml(it->second);
      }
      return map;
    }
    default:
      return YAML::Node();
  }
}

}  // namespace wallfollow_rl

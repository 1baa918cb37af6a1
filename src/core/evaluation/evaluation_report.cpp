#include "wallfollow_rl/evaluation_report.hpp"
#include "wallfollow_rl/world.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace wallfollow_rl
{
namespace
{
// Enough digits to tell 0.45 from 0.449999 without printing float noise.
constexpr int kYamlPrecision = 9;

std::string fixed(double v, int digits)
{
  if (std::isnan(v))
  {
    return "n/a";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string percent(double share)
{
  return std::isnan(share) ? "n/a" : fixed(100.0 * share, 1) + " %";
}
}  // namespace

EvaluationRegion boxRegion(const std::string& name, double min_x, double min_y, double max_x, double max_y)
{
  if (!(min_x <= max_x) || !(min_y <= max_y))
  {
    throw std::invalid_argument("region '" + name + "': box min must not exceed max");
  }
  return EvaluationRegion{ name,
                           [=](double x, double y) { return x >= min_x && x <= max_x && y >= min_y && y <= max_y; } };
}

EvaluationRegion polygonRegion(const std::string& name, const std::vector<std::pair<double, double>>& vertices)
{
  if (vertices.size() < 3)
  {
    throw std::invalid_argument("region '" + name + "': a polygon needs at least 3 vertices");
  }
  // The same even-odd test the world's regions use.
  Region region;
  region.name = name;
  for (const auto& v : vertices)
  {
    region.polygon.push_back(Vec2{ v.first, v.second });
  }
  return EvaluationRegion{ name, [region](double x, double y) { return region.contains(x, y); } };
}

void writeEvaluationYaml(const std::string& path, const ReportContext& context, const StopConditions& stop,
                         const EvaluationMetrics& m, const MessageCounts& counts)
{
  YAML::Emitter y;
  y.SetDoublePrecision(kYamlPrecision);
  y << YAML::BeginMap;
  y << YAML::Key << "evaluated" << YAML::Value << YAML::BeginMap;
  for (const auto& kv : context)
  {
    y << YAML::Key << kv.first << YAML::Value << kv.second;
  }
  y << YAML::Key << "stop_conditions" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "duration" << YAML::Value << stop.duration;
  y << YAML::Key << "laps" << YAML::Value << stop.laps;
  y << YAML::Key << "on_goal" << YAML::Value << stop.on_goal;
  y << YAML::Key << "on_time_limit" << YAML::Value << stop.on_time_limit;
  y << YAML::Key << "on_collision" << YAML::Value << stop.on_collision;
  y << YAML::EndMap << YAML::EndMap;

  y << YAML::Key << "behaviour" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << (m.has_task ? m.behaviour : std::string());
  y << YAML::Key << "evaluated" << YAML::Value << m.has_task;
  y << YAML::Key << "success" << YAML::Value << m.success;
  y << YAML::Key << "outcome" << YAML::Value << m.outcome;
  y << YAML::Key << "goal_time" << YAML::Value << m.goal_time;
  y << YAML::EndMap;

  y << YAML::Key << "metrics" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "stop_reason" << YAML::Value << m.stop_reason;
  y << YAML::Key << "start_time" << YAML::Value << m.start_time;
  y << YAML::Key << "end_time" << YAML::Value << m.end_time;
  y << YAML::Key << "duration" << YAML::Value << m.duration;
  y << YAML::Key << "samples" << YAML::Value << m.samples;
  y << YAML::Key << "distance" << YAML::Value << m.distance;
  y << YAML::Key << "resets" << YAML::Value << m.resets;
  y << YAML::Key << "band_share" << YAML::Value << m.band_share;
  y << YAML::Key << "mean_abs_error" << YAML::Value << m.mean_abs_error;
  y << YAML::Key << "rms_error" << YAML::Value << m.rms_error;
  y << YAML::Key << "along_wall_time" << YAML::Value << m.along_wall_time;
  y << YAML::Key << "along_wall_distance" << YAML::Value << m.along_wall_distance;
  y << YAML::Key << "along_wall_speed" << YAML::Value << m.along_wall_speed;
  y << YAML::Key << "collisions" << YAML::Value << m.collisions;
  y << YAML::Key << "first_collision_time" << YAML::Value << m.first_collision_time;
  y << YAML::Key << "collisions_per_100m" << YAML::Value << m.collisions_per_100m;
  y << YAML::Key << "switches" << YAML::Value << m.switches;
  y << YAML::Key << "switches_per_metre" << YAML::Value << m.switches_per_metre;
  y << YAML::Key << "laps" << YAML::Value << m.laps;
  y << YAML::Key << "laps_before_collision" << YAML::Value << m.laps_before_collision;
  y << YAML::Key << "lap_times" << YAML::Value << YAML::Flow << m.lap_times;
  y << YAML::EndMap;

  y << YAML::Key << "messages" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "scans" << YAML::Value << counts.scans;
  y << YAML::Key << "ground_truth" << YAML::Value << counts.ground_truth;
  y << YAML::Key << "cmd_vel" << YAML::Value << counts.cmd_vel;
  y << YAML::Key << "collisions" << YAML::Value << counts.collisions;
  y << YAML::Key << "samples" << YAML::Value << counts.samples;
  y << YAML::Key << "scan_gaps" << YAML::Value << counts.scan_gaps;
  y << YAML::Key << "uncommanded" << YAML::Value << counts.uncommanded;
  y << YAML::Key << "pose_mismatch" << YAML::Value << counts.pose_mismatch;
  y << YAML::Key << "duplicate_scans" << YAML::Value << counts.duplicate_scans;
  y << YAML::Key << "command_shift" << YAML::Value << counts.command_shift;
  y << YAML::Key << "command_error" << YAML::Value << counts.command_error;
  y << YAML::EndMap;
  y << YAML::EndMap;
  if (!y.good())
  {
    throw std::runtime_error("cannot format " + path + ": " + y.GetLastError());
  }

  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << "# wallfollow_rl evaluation (metric definitions: include/wallfollow_rl/evaluation.hpp)\n"
        << y.c_str() << "\n";
    if (!out)
    {
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

const char* trajectoryCsvHeader()
{
  return "t,x,y,yaw,d_right,v,w,collision";
}

void writeTrajectoryRow(std::ostream& out, const EvaluationSample& s, bool collision)
{
  out << std::fixed << std::setprecision(4) << s.t << ',' << std::setprecision(5) << s.x << ',' << s.y << ',' << s.yaw
      << ',' << s.d_right << ',' << s.v << ',' << s.w << ',' << (collision ? 1 : 0) << '\n';
}

std::string formatSummary(const ReportContext& context, const EvaluationMetrics& m, const MessageCounts& counts)
{
  std::ostringstream s;
  s << "==== wallfollow_rl evaluation ====\n";
  for (const auto& kv : context)
  {
    s << "  " << std::left << std::setw(22) << kv.first << kv.second << '\n';
  }
  auto line = [&s](const std::string& key, const std::string& value) {
    s << "  " << std::left << std::setw(22) << key << value << '\n';
  };
  if (m.has_task)
  {
    line("behaviour", m.behaviour + ": " + (m.success ? "SUCCESS" : "FAILED") + " (" + m.outcome +
                          (m.success ? ", goal after " + fixed(m.goal_time, 1) + " s" : std::string()) + ")");
  }
  line("stopped by", m.stop_reason.empty() ? "end of input" : m.stop_reason);
  line("simulated time", fixed(m.duration, 1) + " s, " + std::to_string(m.samples) + " samples");
  line("distance", fixed(m.distance, 2) + " m" + (m.resets > 0 ? " (" + std::to_string(m.resets) + " resets)" : ""));
  line("laps", std::to_string(m.laps) + " (" + std::to_string(m.laps_before_collision) + " before a collision)");
  line("in 0.45-0.55 m band", percent(m.band_share));
  line("|d - d_w| mean / RMS", fixed(m.mean_abs_error, 3) + " / " + fixed(m.rms_error, 3) + " m");
  line("speed along the wall", fixed(m.along_wall_speed, 3) + " m/s");
  line("collisions", std::to_string(m.collisions) + " (" + fixed(m.collisions_per_100m, 2) + " per 100 m)");
  line("action switches", std::to_string(m.switches) + " (" + fixed(m.switches_per_metre, 2) + " per m)");
  line("messages", std::to_string(counts.scans) + " scans, " + std::to_string(counts.ground_truth) + " ground truth, " +
                       std::to_string(counts.cmd_vel) + " cmd_vel, " + std::to_string(counts.collisions) +
                       " collisions; " + std::to_string(counts.scan_gaps) + " scan gaps, " +
                       std::to_string(counts.uncommanded) + " uncommanded, " + std::to_string(counts.pose_mismatch) +
                       " pose mismatches");
  return s.str();
}

}  // namespace wallfollow_rl

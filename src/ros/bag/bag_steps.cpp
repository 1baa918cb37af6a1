#include "wallfollow_rl/bag_steps.hpp"
#include "wallfollow_rl/scan_view_ros.hpp"

#include <geometry_msgs/Twist.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>
#include <utility>
#include <cmath>
#include <stdexcept>

#include "wallfollow_rl/Collision.h"
#include "wallfollow_rl/Transition.h"
#include "wallfollow_rl/actions.hpp"
#include "wallfollow_rl/recorded_actions.hpp"

namespace wallfollow_rl
{
namespace
{
// A bag stores topics as the recorder was given them: "scan" (record.launch) or "/scan".
std::vector<std::string> topics(const std::string& ns, const std::string& name)
{
  std::string prefix = ns;
  while (!prefix.empty() && prefix.front() == '/')
    prefix.erase(0, 1);
  while (!prefix.empty() && prefix.back() == '/')
    prefix.pop_back();
  const std::string relative = prefix.empty() ? name : prefix + "/" + name;
  return { relative, "/" + relative };
}

std::vector<std::string> topics(const std::string& ns, const std::vector<std::string>& names)
{
  std::vector<std::string> all;
  for (const std::string& n : names)
  {
    for (const std::string& t : topics(ns, n))
      all.push_back(t);
  }
  return all;
}

struct ScanEvent
{
  double bag_time = 0.0;
  double stamp = 0.0;
  int state = 0;
  double d_right = 0.0;
  double d_front = 0.0;
  int action = -1;  // first command after it
};

template <class Fn>
void forEach(const std::string& path, const std::vector<std::string>& topics, Fn fn)
{
  rosbag::Bag bag;
  try
  {
    bag.open(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& m : view)
      fn(m);
  }
  catch (const rosbag::BagException& e)
  {
    throw std::runtime_error("bag '" + path + "': " + e.what());
  }
}

void fromTransitions(const std::vector<std::string>& bags, const std::vector<std::string>& names, BagSteps* out)
{
  int last_episode = -1;
  for (const std::string& path : bags)
  {
    forEach(path, names, [&](const rosbag::MessageInstance& m) {
      const Transition::ConstPtr t = m.instantiate<Transition>();
      if (!t)
        return;
      out->steps.push_back(RecordedStep{ static_cast<int>(t->episode), static_cast<int>(t->step), t->state, t->action,
                                         t->reward, t->next_state, t->done != 0 });
      if (static_cast<int>(t->episode) != last_episode)
      {
        ++out->episodes;
        last_episode = static_cast<int>(t->episode);
      }
    });
  }
}

void fromScans(const std::vector<std::string>& bags, const BagStepsOptions& o, BagSteps* out)
{
  const StateSpace states(o.state);
  const Reward reward(o.reward);
  std::vector<ScanEvent> scans;
  std::vector<std::pair<double, int>> commands;  // record time, action
  std::vector<double> collisions;
  for (const std::string& path : bags)
  {
    forEach(path, topics(o.ns, { "scan", "cmd_vel", "collision" }), [&](const rosbag::MessageInstance& m) {
      const double bag_time = m.getTime().toSec();
      if (const sensor_msgs::LaserScan::ConstPtr s = m.instantiate<sensor_msgs::LaserScan>())
      {
        const ScanView v = scanViewOf(*s);
        const SectorDistances d = states.distances(v);
        scans.push_back(
            ScanEvent{ bag_time, s->header.stamp.toSec(), states.index(states.bin(d, kStraight)), d.right, d.front, -1 });
      }
      else if (const geometry_msgs::Twist::ConstPtr c = m.instantiate<geometry_msgs::Twist>())
      {
        // A stop (no forward speed) is not one of the five actions.
        if (std::abs(c->linear.x) > 1e-6)
          commands.push_back({ bag_time, nearestAction(c->angular.z) });
      }
      else if (const Collision::ConstPtr c = m.instantiate<Collision>())
      {
        collisions.push_back(c->header.stamp.toSec());
      }
    });
  }
  std::sort(collisions.begin(), collisions.end());
  // A command answers the latest scan stamped at or before its record time: the simulator's clock
  // reached the scan's stamp before the scan went out, and the record clock is that clock. Bags
  // record at the clock's resolution, so record order within one time says nothing. A command
  // for a scan that already has one (the recorder's clock lagging by a period) moves to the next.
  std::stable_sort(scans.begin(), scans.end(),
                   [](const ScanEvent& a, const ScanEvent& b) { return a.stamp < b.stamp; });
  std::vector<double> stamps;
  for (const ScanEvent& e : scans)
    stamps.push_back(e.stamp);
  for (const auto& c : commands)
  {
    const auto it = std::upper_bound(stamps.begin(), stamps.end(), c.first + 1e-6);
    if (it == stamps.begin())
      continue;
    std::size_t i = static_cast<std::size_t>(it - stamps.begin()) - 1;
    if (scans[i].action >= 0 && i + 1 < scans.size() && scans[i + 1].action < 0)
      ++i;
    if (scans[i].action < 0)
      scans[i].action = c.second;
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < scans.size(); ++i)
    gaps.push_back(scans[i].stamp - scans[i - 1].stamp);
  double period = 0.1;
  if (!gaps.empty())
  {
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<long>(gaps.size() / 2), gaps.end());
    period = gaps[gaps.size() / 2];
  }
  const auto chainedPair = [&](const ScanEvent& a, const ScanEvent& b) {
    return a.action >= 0 && b.stamp > a.stamp && b.stamp - a.stamp <= 1.5 * period;
  };
  if (o.state.previous_action)
  {
    // The action being driven at a scan is the command that answered the scan before it, when the
    // two are chained; otherwise the robot starts (or restarts) from standing: "straight".
    for (std::size_t i = scans.size(); i-- > 1;)
    {
      if (chainedPair(scans[i - 1], scans[i]))
        scans[i].state = states.withPrevious(scans[i].state, scans[i - 1].action);
    }
  }
  int episode = 1;
  int step = 0;
  for (std::size_t i = 0; i + 1 < scans.size(); ++i)
  {
    const ScanEvent& a = scans[i];
    const ScanEvent& b = scans[i + 1];
    const bool chained = chainedPair(a, b);
    if (!chained)
    {
      if (step > 0)
        ++episode;
      step = 0;
      continue;
    }
    const auto hit = std::upper_bound(collisions.begin(), collisions.end(), a.stamp);
    const bool collision = hit != collisions.end() && *hit <= b.stamp;
    const bool done = collision && o.end_on_collision;
    out->steps.push_back(RecordedStep{ episode, step, a.state, a.action,
                                       reward(a.action, b.d_right, b.d_front, collision), b.state, done });
    ++step;
    if (done)
    {
      ++episode;
      step = 0;
    }
  }
  out->episodes = out->steps.empty() ? 0 : out->steps.back().episode;
}
}  // namespace

BagSteps readBagSteps(const std::vector<std::string>& bags, const BagStepsOptions& options)
{
  if (options.source != "auto" && options.source != "transition" && options.source != "scan")
  {
    throw std::invalid_argument("source must be auto, transition or scan");
  }
  BagSteps out;
  if (options.source != "scan")
  {
    fromTransitions(bags, topics(options.ns, "transition"), &out);
    out.source = "transition";
    if (!out.steps.empty() || options.source == "transition")
      return out;
  }
  out = BagSteps();
  fromScans(bags, options, &out);
  out.source = "scan";
  return out;
}

}  // namespace wallfollow_rl

#include "learner_selection.hpp"

#include <ros/ros.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "wallfollow_rl/checkpoint_selection.hpp"
#include "wallfollow_rl/training_eta.hpp"
#include "wallfollow_rl/in_process_trainer.hpp"
#include "wallfollow_rl/world_list.hpp"

namespace wallfollow_rl
{
namespace
{
const char* const kLog = "learner";
}  // namespace

LearnerSelection::LearnerSelection(LearnerSetup& setup)
  : setup_(setup), schedule_(setup.settings().select_every, setup.settings().select_from, setup.settings().episodes)
{}

bool LearnerSelection::due(int episode) const
{
  return schedule_.due(episode);
}

std::string LearnerSelection::checkpointPath(int episode) const
{
  return setup_.outPath(checkpointFileName(episode));
}

void LearnerSelection::keep(int episode) const
{
  std::filesystem::create_directories(setup_.outPath("checkpoints"));
  setup_.save(checkpointPath(episode), episode);
}

bool LearnerSelection::choose() const
{
  const LearnerSettings& s = setup_.settings();
  try
  {
    std::vector<World> worlds;
    for (auto& w : loadWorldList(s.select_worlds, s.worlds_dir))
    {
      worlds.push_back(std::move(w.second));
    }
    InProcessConfig conditions = inProcessConfig(setup_.simSeed(), s.noise, s.scan_rate);
    setRealism(conditions, s.latency, s.accel_limits, s.dropout);
    CheckpointSelector selector(std::move(worlds), conditions, setup_.agent().config(), s.select_seconds,
                                s.select_margin);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv(std::fopen(setup_.outPath("selection.csv").c_str(), "w"),
                                                        &std::fclose);
    if (!csv)
    {
      ROS_ERROR_STREAM_NAMED(kLog, "cannot write " << setup_.outPath("selection.csv"));
      return false;
    }
    std::fputs(selectionCsvHeader(), csv.get());
    int count = 0;
    for (int episode = schedule_.from; episode <= s.episodes; ++episode)
    {
      count += due(episode) ? 1 : 0;
    }
    int k = 0;
    const ros::WallTime started = ros::WallTime::now();
    for (int episode = schedule_.from; episode <= s.episodes; ++episode)
    {
      if (!due(episode))
      {
        continue;
      }
      ++k;
      const std::string path = checkpointPath(episode);
      if (!std::filesystem::exists(path))
      {
        ROS_ERROR_STREAM_NAMED(kLog, "checkpoint selection: " << path
                                                              << " is missing (was part of this run trained without "
                                                                 "~select_every?)");
        return false;
      }
      const CheckpointScore& c = selector.score(episode, loadQTable(path));
      const SuiteFigures& f = c.figures;
      std::fputs(selectionCsvRow(c).c_str(), csv.get());
      std::fflush(csv.get());
      // Every checkpoint costs the same (the same starts for the same seconds): the time left is linear.
      const double so_far = (ros::WallTime::now() - started).toSec();
      ROS_INFO_STREAM_NAMED(kLog, "selection: checkpoint " << k << " of " << count << " (episode " << episode
                                                         << "): " << f.crash_free << " of " << f.starts
                                                         << " starts crash-free, " << 100.0 * f.band << " % in band; "
                                                         << formatDuration(so_far) << " so far, ETA "
                                                         << formatDuration(so_far / k * (count - k)));
    }
    QTableFile best = selector.bestTable();
    best.metadata.selection = selectionNote(selector.bestScore(), selector.scores().size(), schedule_.every,
                                            schedule_.from, s.select_seconds, s.select_worlds, s.select_margin);
    saveQTable(setup_.outPath("q_table.yaml"), best);
    ROS_INFO_STREAM_NAMED(kLog, "selected: " << best.metadata.selection);
  }
  catch (const std::exception& e)
  {
    ROS_ERROR_STREAM_NAMED(kLog, "checkpoint selection: " << e.what());
    return false;
  }
  return true;
}

}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "wallfollow_rl/episode_log.hpp"

namespace wallfollow_rl
{
namespace
{
TEST(EpisodeLog, HeaderIsTheSharedOne)
{
  EXPECT_EQ(episodeCsvHeader(),
            "episode,epsilon,steps,sim_time,total_reward,end_reason,distance,good_band_share,mean_abs_error,"
            "watched_hard_left,watched_slight_left,watched_straight,watched_slight_right,watched_hard_right,"
            "visits_hard_left,visits_slight_left,visits_straight,visits_slight_right,visits_hard_right");
}

TEST(EpisodeLog, RowWritesNanForUnvisitedWatchedStates)
{
  EpisodeSummary s;
  s.episode = 3;
  s.epsilon = 0.5;
  s.steps = 120;
  s.sim_time = 12.0;
  s.total_reward = -4.25;
  s.end = EndReason::kStuck;
  s.distance = 2.4;
  s.good_band_share = 0.25;
  s.mean_abs_error = 0.125;
  s.watched.reset();
  const WatchedStates w = WatchedStates::fromYaml("straight: [\"right=good front=far diag=close left=far\"]", "w");
  s.watched.observe(w, 33, { 0, 0, 1, 0, 0 });
  s.watched.observe(w, 33, { 1, 0, 0, 0, 0 });
  EXPECT_EQ(episodeCsvRow(s), "3,0.5,120,12,-4.25,stuck,2.4,0.25,0.125,nan,nan,0.5,nan,nan,0,0,2,0,0");
}

TEST(EpisodeLog, AppendKeepsRowsAndWritesOneHeader)
{
  char tmpl[] = "/tmp/wallfollow_rl_csv_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  const std::string path = dir + "/episodes.csv";
  EpisodeSummary s;
  s.watched.reset();
  {
    EpisodeCsvWriter w(path, false);
    s.episode = 1;
    w.write(s);
  }
  {
    EpisodeCsvWriter w(path, true);
    s.episode = 2;
    w.write(s);
  }
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  int headers = 0;
  while (std::getline(in, line))
  {
    ++lines;
    headers += line == episodeCsvHeader() ? 1 : 0;
  }
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(headers, 1);
  EXPECT_THROW(EpisodeCsvWriter(dir + "/missing/episodes.csv", false), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallfollow_rl

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

std::vector<std::string> linesOf(const std::string& path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
  {
    lines.push_back(line);
  }
  return lines;
}

TEST(EpisodeLog, ResumeKeepsOneRowPerEpisodeThroughTheCheckpoint)
{
  char tmpl[] = "/tmp/wallfollow_rl_csv_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  const std::string path = dir + "/episodes.csv";
  EpisodeSummary s;
  s.watched.reset();
  {
    // A run checkpointed after episode 3, then finished 4 and 5 and was interrupted in 6.
    EpisodeCsvWriter w(path, false);
    for (int e = 1; e <= 5; ++e)
    {
      s.episode = e;
      w.write(s);
    }
    s.episode = 6;
    s.end = EndReason::kShutdown;
    w.write(s);
  }
  {
    std::ofstream torn(path, std::ios::app);
    torn << "7,0.5,12";  // a row cut short by kill -9
  }
  EXPECT_EQ(keepEpisodesThrough(path, 3), 4);
  {
    EpisodeCsvWriter w(path, true);
    for (int e = 4; e <= 6; ++e)
    {
      s.episode = e;
      s.end = EndReason::kTimeLimit;
      w.write(s);
    }
  }
  const std::vector<std::string> lines = linesOf(path);
  ASSERT_EQ(lines.size(), 7U);
  EXPECT_EQ(lines[0], episodeCsvHeader());
  for (int e = 1; e <= 6; ++e)
  {
    EXPECT_EQ(lines[static_cast<std::size_t>(e)].substr(0, 2), std::to_string(e) + ",") << lines[e];
  }
  EXPECT_EQ(lines[6].find("shutdown"), std::string::npos) << "the interrupted episode's row is gone";
  // Nothing to drop: the file is left as it is.
  EXPECT_EQ(keepEpisodesThrough(path, 6), 0);
  EXPECT_EQ(linesOf(path), lines);
  std::filesystem::remove_all(dir);
}

TEST(EpisodeLog, ResumeKeepsTheLastOfDuplicateRowsAndRejectsAForeignFile)
{
  char tmpl[] = "/tmp/wallfollow_rl_csv_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl);
  const std::string path = dir + "/episodes.csv";
  EpisodeSummary s;
  s.watched.reset();
  {
    // An older version's file: episodes 2 and 3 written twice across a resume.
    EpisodeCsvWriter w(path, false);
    for (int e : { 1, 2, 3, 2, 3 })
    {
      s.episode = e;
      s.steps = 10 * e + (s.steps > 0 ? 1 : 0);
      w.write(s);
    }
  }
  EXPECT_EQ(keepEpisodesThrough(path, 3), 2);
  const std::vector<std::string> lines = linesOf(path);
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[2].substr(0, 8), "2,0,21,0") << lines[2];
  EXPECT_EQ(lines[3].substr(0, 8), "3,0,31,0") << lines[3];
  EXPECT_EQ(keepEpisodesThrough(dir + "/missing.csv", 3), 0);
  {
    std::ofstream other(dir + "/other.csv");
    other << "a,b,c\n1,2,3\n";
  }
  EXPECT_THROW(keepEpisodesThrough(dir + "/other.csv", 3), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wallfollow_rl

#include "wallfollow_rl/episode_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{

const std::string& episodeCsvHeader()
{
  static const std::string header =
      "episode,epsilon,steps,sim_time,total_reward,end_reason,distance,good_band_share,mean_abs_error,"
      "watched_hard_left,watched_slight_left,watched_straight,watched_slight_right,watched_hard_right,"
      "visits_hard_left,visits_slight_left,visits_straight,visits_slight_right,visits_hard_right";
  return header;
}

std::string episodeCsvRow(const EpisodeSummary& s)
{
  const auto num = [](double v) { return std::isnan(v) ? std::string("nan") : formatDouble(v); };
  std::string row = std::to_string(s.episode) + "," + num(s.epsilon) + "," + std::to_string(s.steps) + "," +
                    num(s.sim_time) + "," + num(s.total_reward) + "," + endReasonName(s.end) + "," + num(s.distance) +
                    "," + num(s.good_band_share) + "," + num(s.mean_abs_error);
  for (int a = 0; a < kNumActions; ++a)
  {
    row += "," + num(s.watched.ratio(a));
  }
  for (int a = 0; a < kNumActions; ++a)
  {
    row += "," + std::to_string(s.watched.visits(a));
  }
  return row;
}

int keepEpisodesThrough(const std::string& path, int episodes_done)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return 0;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.empty())
  {
    return 0;
  }
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
  {
    lines.push_back(line);
  }
  if (lines.empty() || lines.front() != episodeCsvHeader())
  {
    throw std::runtime_error("episode log '" + path + "': the first line is not the header of episodes.csv (" +
                             episodeCsvHeader() + "); move the file away to resume");
  }
  const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  const auto width = fields(lines.front());
  // The last row of each episode wins: it is the one written before the checkpoint was.
  std::map<long, std::size_t> last_row;
  int dropped = 0;
  for (std::size_t i = 1; i < lines.size(); ++i)
  {
    const std::string& line = lines[i];
    errno = 0;
    char* end = nullptr;
    const long episode = std::strtol(line.c_str(), &end, 10);
    const bool parsed = end != line.c_str() && *end == ',' && errno == 0;
    // A row cut short by a kill has too few fields (or a cut episode number); it can only be of an
    // episode after the checkpoint, since the checkpoint is written after its episode's row.
    if (!parsed || fields(line) != width || episode < 1 || episode > episodes_done)
    {
      ++dropped;
      continue;
    }
    if (last_row.count(episode) > 0)
    {
      ++dropped;
    }
    last_row[episode] = i;
  }
  if (dropped == 0 && text.back() == '\n')
  {
    return 0;
  }
  std::string kept = lines.front() + "\n";
  for (const auto& row : last_row)
  {
    kept += lines[row.second] + "\n";
  }
  writeFileAtomically(path, kept);
  return dropped;
}

EpisodeCsvWriter::EpisodeCsvWriter(const std::string& path, bool append) : path_(path)
{
  bool empty = true;
  if (append)
  {
    std::ifstream existing(path, std::ios::ate);
    empty = !existing || existing.tellg() <= 0;
  }
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!out_)
  {
    throw std::runtime_error("episode log '" + path + "': cannot be opened for writing");
  }
  if (empty)
  {
    out_ << episodeCsvHeader() << "\n";
    out_.flush();
  }
}

void EpisodeCsvWriter::write(const EpisodeSummary& summary)
{
  out_ << episodeCsvRow(summary) << "\n";
  out_.flush();
  if (!out_)
  {
    throw std::runtime_error("episode log '" + path_ + "': write failed");
  }
}

}  // namespace wallfollow_rl

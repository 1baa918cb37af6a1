#include "wallfollow_rl/episode_log.hpp"

#include <cmath>
#include <stdexcept>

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
                    num(s.sim_time) + "," + num(s.total_reward) + "," + endReasonName(s.end) + "," +
                    num(s.distance) + "," + num(s.good_band_share) + "," + num(s.mean_abs_error);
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

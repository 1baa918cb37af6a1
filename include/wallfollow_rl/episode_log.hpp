// episodes.csv (SPEC §3.11; header fixed in COMMON.md): one row per finished episode.
#pragma once

#include <fstream>
#include <string>

#include "wallfollow_rl/agent.hpp"

namespace wallfollow_rl
{

// The header line, without the newline.
const std::string& episodeCsvHeader();

// One row for `summary`, without the newline; ratios of unvisited watched states are "nan".
std::string episodeCsvRow(const EpisodeSummary& summary);

class EpisodeCsvWriter
{
public:
  // Opens `path`; `append` keeps existing rows (resume) and writes the header only into an empty
  // file. Throws std::runtime_error naming the file when it cannot be opened.
  EpisodeCsvWriter(const std::string& path, bool append);
  // Writes and flushes one row, so an interrupted run keeps every finished episode.
  void write(const EpisodeSummary& summary);

private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace wallfollow_rl

// episodes.csv (docs/design.md, "Episodes"; the header is part of the interface): one row per finished episode.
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

// Makes `path` fit a run resumed after `episodes_done` finished episodes, so that the resumed run
// appends each episode's row exactly once: drops the rows of later episodes (written after the
// checkpoint, or the interrupted episode's `shutdown` row), rows cut short by a kill, and all but
// the last row of an episode that appears more than once. Rewrites the file atomically when
// something was dropped and returns how many rows were; a missing file is left alone (0). Throws
// std::runtime_error naming the file when its header is not episodeCsvHeader().
int keepEpisodesThrough(const std::string& path, int episodes_done);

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

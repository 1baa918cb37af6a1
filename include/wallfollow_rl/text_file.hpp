// Reading the package's small YAML files (worlds, presets, Q-tables, watched states) with one set
// of clear errors, before a parser sees a directory, a binary or a huge file and reports nonsense
// ("is empty", "unknown escape character") or takes minutes and gigabytes.
#pragma once

#include <cstddef>
#include <string>

namespace wallfollow_rl
{

// Why `text` cannot be a `kind` (e.g. "world") of at most `max_bytes`, or "" when it can: "is N
// bytes; a KIND may hold at most M bytes", "is binary (a NUL byte at offset N), not a YAML KIND".
std::string textProblem(const std::string& text, std::size_t max_bytes, const std::string& kind);

// Reads `path` into `*text`. Returns "" or the problem: "cannot be opened", "is a directory, not a
// KIND file", "is not a regular file", "is N bytes; a KIND file may hold at most M bytes" (checked
// before reading) or textProblem's binary message.
std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& kind, std::string* text);

// Shortest decimal text that reads back to exactly `v` (tables round-trip bit for bit).
std::string formatDouble(double v);

// Atomic: a temporary file in the same directory, fsync, rename, fsync of the directory, so a
// crash or Ctrl-C leaves either the old or the new file, never half of one.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace wallfollow_rl

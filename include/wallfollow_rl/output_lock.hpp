// One output folder, one writer: a training holds an advisory lock (flock) on OUT/train.lock for as
// long as it runs, so a second training into the same folder is refused before it touches a file.
// The kernel drops the lock when the process ends, however it ends (kill -9 included), so it is
// never left stale; the file itself stays and says who held it last (pid, host, start time).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace wallfollow_rl
{

// Another run holds the folder; the message names it.
class OutputBusy : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class OutputLock
{
public:
  // Locks `dir` (created if missing) for `program` (named in the file, e.g. "learner"). Throws
  // OutputBusy "output folder 'DIR' is in use by another training (pid P on host H since T, PROGRAM):
  // one folder takes one run at a time" when another process holds it, std::runtime_error when the
  // lock file cannot be created.
  static std::unique_ptr<OutputLock> acquire(const std::string& dir, const std::string& program);

  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  // OUT/train.lock.
  static std::string lockPath(const std::string& dir);

private:
  explicit OutputLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace wallfollow_rl

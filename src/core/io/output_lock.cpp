// The output folder's lock (output_lock.hpp).
#include "wallfollow_rl/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

namespace wallfollow_rl
{
namespace
{
// The holder's own line, for the refusal of the next run.
std::string holderOf(int fd)
{
  char buffer[512];
  const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
  std::string text(buffer, n > 0 ? static_cast<std::size_t>(n) : 0U);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text.empty() ? std::string("a process that has not written its name yet") : text;
}

std::string ownLine(const std::string& program)
{
  char host[256] = "unknown";
  ::gethostname(host, sizeof(host) - 1);
  host[sizeof(host) - 1] = '\0';
  char since[32] = "?";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  if (::gmtime_r(&now, &utc))
  {
    std::strftime(since, sizeof(since), "%Y-%m-%dT%H:%M:%SZ", &utc);
  }
  return "pid " + std::to_string(::getpid()) + " on host " + host + " since " + since + ", " + program + "\n";
}
}  // namespace

std::string OutputLock::lockPath(const std::string& dir)
{
  return (std::filesystem::path(dir) / "train.lock").string();
}

std::unique_ptr<OutputLock> OutputLock::acquire(const std::string& dir, const std::string& program)
{
  std::filesystem::create_directories(dir);
  const std::string path = lockPath(dir);
  // Never unlinked: a run that removed it could lock a new file while another still holds the old.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
  {
    throw std::runtime_error("cannot open the lock file '" + path + "': " + std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
  {
    const int error = errno;
    const std::string holder = holderOf(fd);
    ::close(fd);
    if (error == EWOULDBLOCK)
    {
      throw OutputBusy("output folder '" + dir + "' is in use by another training (" + holder +
                       "): one folder takes one run at a time; wait for it, stop it or choose another folder");
    }
    throw std::runtime_error("cannot lock '" + path + "': " + std::strerror(error));
  }
  const std::string line = ownLine(program);
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size()))
  {
    const int error = errno;
    ::close(fd);
    throw std::runtime_error("cannot write the lock file '" + path + "': " + std::strerror(error));
  }
  return std::unique_ptr<OutputLock>(new OutputLock(fd));
}

OutputLock::~OutputLock()
{
  ::close(fd_);  // releases the lock
}

}  // namespace wallfollow_rl

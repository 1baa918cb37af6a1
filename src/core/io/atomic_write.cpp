// Atomic replacement of a file (docs/design.md, "Q-table files"): a crash or Ctrl-C leaves the old or the new contents.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "wallfollow_rl/text_file.hpp"
#include "wallfollow_rl/yaml_reader.hpp"

namespace wallfollow_rl
{

void writeFileAtomically(const std::string& path, const std::string& contents)
{
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmpl = dir + "/." + base + ".tmp.XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
  {
    throw ConfigError("cannot create a temporary file beside '" + path + "': " + std::strerror(errno));
  }
  const std::string tmp(name.data());
  std::size_t written = 0;
  bool ok = true;
  while (written < contents.size())
  {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      ok = false;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  ok = ok && ::fchmod(fd, 0644) == 0 && ::fsync(fd) == 0;
  const int saved_errno = errno;
  ok = (::close(fd) == 0) && ok;
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string why = std::strerror(ok ? errno : saved_errno);
    ::unlink(tmp.c_str());
    throw ConfigError("cannot write '" + path + "': " + why);
  }
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0)
  {
    // Makes the rename itself durable; a failure here leaves a correct file, so it is not fatal.
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace wallfollow_rl

#include "wallfollow_rl/text_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace wallfollow_rl
{
namespace
{
std::string tooLarge(std::uintmax_t size, std::size_t max_bytes, const std::string& what)
{
  return "is " + std::to_string(size) + " bytes; a " + what + " may hold at most " + std::to_string(max_bytes) +
         " bytes";
}
}  // namespace

std::string textProblem(const std::string& text, std::size_t max_bytes, const std::string& kind)
{
  if (text.size() > max_bytes)
  {
    return tooLarge(text.size(), max_bytes, kind);
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos)
  {
    return "is binary (a NUL byte at offset " + std::to_string(nul) + "), not a YAML " + kind;
  }
  return "";
}

std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& kind, std::string* text)
{
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
  {
    return "is a directory, not a " + kind + " file";
  }
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
  {
    return "is not a regular file";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
  {
    return tooLarge(size, max_bytes, kind + " file");
  }
  // At most one byte past the limit, in case the file grew since its size was taken.
  text->assign(max_bytes + 1, '\0');
  in.read(&(*text)[0], static_cast<std::streamsize>(text->size()));
  text->resize(static_cast<std::size_t>(in.gcount()));
  return textProblem(*text, max_bytes, kind);
}

std::string formatDouble(double v)
{
  // Plain notation for ordinary magnitudes: "30", not the equally short "3e+01".
  const bool plain = v == 0.0 || (std::abs(v) >= 1e-4 && std::abs(v) < 1e15);
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision)
  {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v && (!plain || std::strchr(buf, 'e') == nullptr || precision == 17))
    {
      break;
    }
  }
  return buf;
}

}  // namespace wallfollow_rl

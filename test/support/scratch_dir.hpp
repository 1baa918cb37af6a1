// A gtest fixture for tests that run the package's programs: a fresh directory per test (removed
// afterwards), a shell command's exit status, and a file's text.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace wallfollow_rl
{
namespace test
{

class ScratchDirTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("wallfollow_rl_" + std::string(info->test_suite_name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override
  {
    std::filesystem::remove_all(dir_);
  }

  // Exit status of `command` run by the shell (-1 if it did not exit normally).
  static int shell(const std::string& command)
  {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // The whole text of a file ("" if it cannot be read).
  static std::string readFile(const std::filesystem::path& p)
  {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  static void writeFile(const std::filesystem::path& p, const std::string& text)
  {
    std::ofstream(p) << text;
  }

  std::filesystem::path dir_;
};

}  // namespace test
}  // namespace wallfollow_rl

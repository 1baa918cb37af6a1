// `roslaunch --ros-args FILE` works on every launch file of the package (launch/ and bench/) and
// documents every argument a user can set (no "undocumented"), and robot.launch asks for its table.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kRepo = WALLFOLLOW_RL_SOURCE_DIR;

class LaunchArgs : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Exit status of roslaunch --ros-args on `file`, its output in dir_/args.txt.
  int rosArgs(const std::string& file)
  {
    return shell("roslaunch --ros-args " + file + " > " + (dir_ / "args.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "args.txt");
  }
};

TEST_F(LaunchArgs, EveryLaunchFileListsItsArgumentsAllDocumented)
{
  int files = 0;
  for (const std::string dir : { "/launch", "/bench" })
  {
    for (const auto& entry : std::filesystem::directory_iterator(kRepo + dir))
    {
      if (entry.path().extension() != ".launch")
        continue;
      ++files;
      const std::string file = entry.path().string();
      EXPECT_EQ(rosArgs(file), 0) << file << ":\n" << output();
      EXPECT_NE(output().find("Arguments:"), std::string::npos) << file << ":\n" << output();
      EXPECT_EQ(output().find("undocumented"), std::string::npos) << file << ":\n" << output();
    }
  }
  EXPECT_GE(files, 9);
}

TEST_F(LaunchArgs, RobotLaunchRequiresOnlyTheTableAndReadsTheModel)
{
  ASSERT_EQ(rosArgs(kRepo + "/launch/robot.launch"), 0) << output();
  const std::string out = output();
  const auto required = out.find("Required Arguments:");
  const auto optional = out.find("Optional Arguments:");
  ASSERT_NE(required, std::string::npos) << out;
  ASSERT_NE(optional, std::string::npos) << out;
  const std::string required_part = out.substr(required, optional - required);
  EXPECT_NE(required_part.find("  q_table: "), std::string::npos) << out;
  EXPECT_EQ(required_part.find("\n  ", required_part.find("  q_table: ") + 2), std::string::npos)
      << "more than q_table required:\n" << out;
  EXPECT_NE(out.find("  model (default "), std::string::npos) << out;
}

}  // namespace

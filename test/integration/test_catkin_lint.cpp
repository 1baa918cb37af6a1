// catkin_lint -W2 --strict finds nothing in the package (errors, warnings and notices alike; the two
// notices CMakeLists.txt ignores are named there with the reason), and the same check fails, naming
// the problem, on a copy with one undeclared dependency.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kRepo = WALLFOLLOW_RL_SOURCE_DIR;

class CatkinLint : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Exit status of catkin_lint on the package at `dir` (its folder named as the package, as in a
  // workspace), with its output in dir_/lint.txt.
  int lint(const std::string& dir)
  {
    return shell("catkin_lint -W2 --strict " + dir + " > " + (dir_ / "lint.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "lint.txt");
  }
};

TEST_F(CatkinLint, ThePackageHasNoFinding)
{
  const std::string link = (dir_ / "wallfollow_rl").string();
  ASSERT_EQ(shell("ln -s " + kRepo + " " + link), 0);
  EXPECT_EQ(lint(link), 0) << output();
  EXPECT_NE(output().find("checked 1 packages and found 0 problems"), std::string::npos) << output();
}

TEST_F(CatkinLint, ABuildDependNotInFindPackageIsAFinding)
{
  const std::string copy = (dir_ / "wallfollow_rl").string();
  ASSERT_EQ(shell("mkdir " + copy + " && tar -C " + kRepo + " --exclude=.git -cf - . | tar -C " + copy +
                  " -xf - && sed -i 's|<depend>roscpp</depend>|<depend>roscpp</depend><depend>tf2_geometry_msgs</depend>|' " +
                  copy + "/package.xml"),
            0);
  EXPECT_NE(lint(copy), 0) << output();
  EXPECT_NE(output().find("unconfigured build_depend on 'tf2_geometry_msgs'"), std::string::npos) << output();
}

}  // namespace

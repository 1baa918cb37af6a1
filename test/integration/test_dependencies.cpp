// scripts/lib.sh installs, and package.xml declares, everything the package uses: the check
// (test/integration/check_dependencies.py) passes on the shipped list and fails, naming the package, on a list
// that lacks any one of the packages a fresh machine once missed.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kRepo = WALLFOLLOW_RL_SOURCE_DIR;
const std::string kCheck = "/usr/bin/python3 " + kRepo + "/test/integration/check_dependencies.py --repo " + kRepo;

class Dependencies : public wallfollow_rl::test::ScratchDirTest
{
protected:
  // Exit status of the check, with its output in dir_/out.txt; extra arguments appended.
  int check(const std::string& args = "")
  {
    return shell(kCheck + " " + args + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }

  // lib.sh's list without `drop`, written to a file for --packages.
  std::string listWithout(const std::string& drop)
  {
    const std::string file = (dir_ / ("without_" + drop + ".txt")).string();
    EXPECT_EQ(
        shell("bash -c 'source " + kRepo +
              "/scripts/lib.sh >/dev/null; printf \"%s\\n\" \"${DEB_PACKAGES[@]}\"' | grep -vx " + drop + " > " + file),
        0);
    return file;
  }
};

TEST_F(Dependencies, EverythingUsedIsOnTheInstallListAndDeclared)
{
  EXPECT_EQ(check(), 0) << output();
}

TEST_F(Dependencies, AListWithoutAPythonMessageModuleOrRosbashFailsNamingIt)
{
  for (const std::string deb : { "python3-geometry-msgs", "python3-nav-msgs", "python3-sensor-msgs", "rosbash" })
  {
    EXPECT_EQ(check("--packages " + listWithout(deb)), 1) << deb << ": " << output();
    EXPECT_NE(output().find("Debian package " + deb + ", which scripts/lib.sh does not install"), std::string::npos)
        << deb << ": " << output();
  }
}

TEST_F(Dependencies, APackageXmlWithoutAnUsedRosPackageFails)
{
  // A copy of the repository's files the check reads, with rosbash's <exec_depend> removed.
  const std::string copy = (dir_ / "repo").string();
  ASSERT_EQ(shell("mkdir -p " + copy + " && cp -r " + kRepo + "/scripts " + kRepo + "/test " + kRepo + "/launch " +
                  kRepo + "/CMakeLists.txt " + copy + "/ && grep -v '<exec_depend>rosbash</exec_depend>' " + kRepo +
                  "/package.xml > " + copy + "/package.xml"),
            0);
  EXPECT_EQ(shell("/usr/bin/python3 " + copy + "/test/integration/check_dependencies.py --repo " + copy + " > " +
                  (dir_ / "out.txt").string() + " 2>&1"),
            1);
  EXPECT_NE(output().find("ROS package rosbash is used by command rosrun"), std::string::npos) << output();
}

}  // namespace

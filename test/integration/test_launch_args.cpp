// `roslaunch --ros-args FILE` works on every launch file of the package (launch/ and bench/),
// documents every argument a user can set (no "undocumented") and lists as required only the
// arguments that have no default, each saying why; an empty argument means the same as its word
// default (test/integration/check_launch_defaults.py); robot.launch asks for its table.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kRepo = WALLFOLLOW_RL_SOURCE_DIR;
const std::string kCheckDefaults = "/usr/bin/python3 " + kRepo + "/test/integration/check_launch_defaults.py --repo ";

// The arguments without a default: nothing sensible stands in for them.
const std::map<std::string, std::set<std::string>> kRequired = {
  { "evaluate.launch", { "out" } },
  { "play.launch", { "bag" } },
  { "robot.launch", { "q_table" } },
  { "run.launch", { "q_table" } },
};

// The "Required Arguments:" section of a --ros-args listing: name -> doc.
std::map<std::string, std::string> requiredArguments(const std::string& listing)
{
  std::map<std::string, std::string> required;
  std::istringstream in(listing);
  std::string line;
  bool inside = false;
  while (std::getline(in, line))
  {
    if (line.rfind("Required Arguments:", 0) == 0)
      inside = true;
    else if (line.rfind("  ", 0) != 0)
      inside = false;
    else if (inside && line.find(": ") != std::string::npos)
      required[line.substr(2, line.find(": ") - 2)] = line.substr(line.find(": ") + 2);
  }
  return required;
}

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

TEST_F(LaunchArgs, EveryLaunchFileListsItsArgumentsDocumentedAndRequiresOnlyWhatHasNoDefault)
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
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(rosArgs(file), 0) << file << ":\n" << output();
      EXPECT_NE(output().find("Arguments:"), std::string::npos) << file << ":\n" << output();
      EXPECT_EQ(output().find("undocumented"), std::string::npos) << file << ":\n" << output();
      std::set<std::string> required;
      for (const auto& [arg, doc] : requiredArguments(output()))
      {
        required.insert(arg);
        EXPECT_NE(doc.find("required"), std::string::npos) << name << ": " << arg << "'s doc does not say why it is required";
      }
      EXPECT_EQ(required, kRequired.count(name) ? kRequired.at(name) : std::set<std::string>{}) << file << ":\n" << output();
    }
  }
  EXPECT_GE(files, 9);
}

TEST_F(LaunchArgs, AnEmptyArgumentMeansTheSameAsItsWordDefault)
{
  const std::string out = (dir_ / "check.txt").string();
  EXPECT_EQ(shell(kCheckDefaults + kRepo + " > " + out + " 2>&1"), 0) << readFile(out);
  EXPECT_NE(readFile(out).find("an empty value means the same"), std::string::npos) << readFile(out);
}

TEST_F(LaunchArgs, AnEmptyArgumentThatDiffersFromItsDefaultIsNamed)
{
  // A copy of launch/ whose train.launch sets ~alpha to "" when alpha is given empty.
  const std::string copy = (dir_ / "repo").string();
  ASSERT_EQ(shell("mkdir -p " + copy + " && cp -r " + kRepo + "/launch " + copy + "/ && sed -i \"s/arg('alpha') in ('', 'preset')/arg('alpha') == 'preset'/\" " +
                  copy + "/launch/train.launch"),
            0);
  const std::string out = (dir_ / "check.txt").string();
  EXPECT_EQ(shell(kCheckDefaults + copy + " > " + out + " 2>&1"), 1) << readFile(out);
  EXPECT_NE(readFile(out).find("param /learner/alpha = ''"), std::string::npos) << readFile(out);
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

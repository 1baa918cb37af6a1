// Runs pd_state_actions as a user does: the PD baseline on the straight-wall world, every scan
// counted once in the CSV, the reference state's scans mapped to "straight", and bad options
// rejected with exit status 2.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.hpp"

namespace
{
class PdStateActions : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(const std::string& args)
  {
    return shell(std::string(PD_STATE_ACTIONS_PATH) + " " + args + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
};

std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (char c : line)
  {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
    {
      fields.push_back(field);
      field.clear();
    }
    else
      field += c;
  }
  fields.push_back(field);
  return fields;
}

TEST_F(PdStateActions, CountsEveryScanOnceAndMapsTheReferenceStateToStraight)
{
  const std::string csv_path = (dir_ / "states.csv").string();
  // With scan noise (seeded): without it the robot rides at exactly 0.5 m, on the diagonal bound.
  ASSERT_EQ(run("--world straight --seconds 40 --out " + csv_path), 0) << readFile(dir_ / "out.txt");
  const std::string out = readFile(dir_ / "out.txt");
  // One line per start; the PD drives the straight wall without a collision.
  int starts = 0;
  for (std::size_t at = out.find("PD from"); at != std::string::npos; at = out.find("PD from", at + 1))
    ++starts;
  ASSERT_GT(starts, 0) << out;
  EXPECT_EQ(out.find("collision"), std::string::npos) << out;
  EXPECT_NE(out.find("straight: "), std::string::npos) << out;

  std::istringstream csv(readFile(csv_path));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "state,label,scans,hard_left,slight_left,straight,slight_right,hard_right,watched");
  long total = 0;
  int rows = 0;
  long reference_scans = 0;
  long reference_straight = 0;
  while (std::getline(csv, line))
  {
    const std::vector<std::string> f = splitCsv(line);
    ASSERT_EQ(f.size(), 9U) << line;
    const long scans = std::stol(f[2]);
    long per_action = 0;
    for (int a = 3; a < 8; ++a)
      per_action += std::stol(f[static_cast<std::size_t>(a)]);
    EXPECT_EQ(per_action, scans) << line;
    total += scans;
    ++rows;
    if (f[1] == "right=good front=far diag=close left=far")
    {
      reference_scans = scans;
      reference_straight = std::stol(f[5]);
      EXPECT_EQ(f[8], "straight");
    }
  }
  EXPECT_EQ(rows, 60);
  EXPECT_EQ(total, 400L * starts);  // 40 s at 10 scans/s from each start
  // Along a straight wall at 0.5 m the PD's corrections are small: the nearest action is straight.
  ASSERT_GT(reference_scans, 200);
  EXPECT_GT(reference_straight, 0.9 * reference_scans);
}

TEST_F(PdStateActions, RejectsBadOptions)
{
  EXPECT_EQ(run("--seconds 0"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("--seconds must be > 0"), std::string::npos);
  EXPECT_EQ(run("--world no_such_world"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("no_such_world"), std::string::npos) << readFile(dir_ / "out.txt");
  EXPECT_EQ(run("--bogus"), 2);
  EXPECT_NE(readFile(dir_ / "out.txt").find("unknown option '--bogus'"), std::string::npos);
}
}  // namespace

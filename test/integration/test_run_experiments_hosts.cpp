// run_experiments.py --hosts spreads its runs over this host and a second "machine" reached over
// SSH (Debian's sshd started by run_experiments_hosts.py on a loopback port, stopped afterwards):
// each host ran the runs dealt to it, the results equal a run on this host alone, and a bad hosts
// file is refused. One master of its own (port 11781); nothing is timed.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kScript = std::string(WALLFOLLOW_RL_SOURCE_DIR) + "/test/integration/run_experiments_hosts.py";

class RunExperimentsHosts : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int run(int port)
  {
    return shell("PATH=/usr/bin:$PATH /usr/bin/python3 " + kScript + " " + std::to_string(port) + " > " +
                 (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }
};

TEST_F(RunExperimentsHosts, RunsSpreadOverSshGiveTheResultsOfALocalRun)
{
  EXPECT_EQ(run(11781), 0) << output();
}

}  // namespace

// docs/nodes.md documents exactly the private parameters each node reads
// (test/integration/check_node_params.py): it agrees on the repository, and it names the
// parameter on a copy whose documentation lost one row or gained one.
#include <gtest/gtest.h>

#include <string>

#include "scratch_dir.hpp"

namespace
{
const std::string kRepo = WALLFOLLOW_RL_SOURCE_DIR;
const std::string kCheck = "/usr/bin/python3 " + kRepo + "/test/integration/check_node_params.py --repo ";

class NodeParams : public wallfollow_rl::test::ScratchDirTest
{
protected:
  int check(const std::string& repo)
  {
    return shell(kCheck + repo + " > " + (dir_ / "out.txt").string() + " 2>&1");
  }
  std::string output() const
  {
    return readFile(dir_ / "out.txt");
  }
  // A copy of the files the check reads, with `sed` applied to docs/nodes.md.
  std::string copyWithDocs(const std::string& sed)
  {
    const std::string copy = (dir_ / "repo").string();
    EXPECT_EQ(shell("mkdir -p " + copy + " && cp -r " + kRepo + "/docs " + kRepo + "/src " + copy + "/ && sed -i " +
                    sed + " " + copy + "/docs/nodes.md"),
              0);
    return copy;
  }
};

TEST_F(NodeParams, TheDocsListWhatEachNodeReads)
{
  EXPECT_EQ(check(kRepo), 0) << output();
}

TEST_F(NodeParams, AnUndocumentedParameterIsNamed)
{
  EXPECT_EQ(check(copyWithDocs("'/^| `~record` |/d'")), 1) << output();
  EXPECT_NE(output().find("simulator reads ~record"), std::string::npos) << output();
}

TEST_F(NodeParams, ADocumentedParameterNoCodeReadsIsNamed)
{
  EXPECT_EQ(check(copyWithDocs("'s/^| `~kd` |/| `~kd`, `~ki` |/'")), 1) << output();
  EXPECT_NE(output().find("documents ~ki of pd_follower"), std::string::npos) << output();
}

}  // namespace

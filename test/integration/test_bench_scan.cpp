// bench_scan on a bad world or bad arguments: one named error and a non-zero exit, never an
// uncaught exception. Timings are not looked at.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace
{
const std::string kFixtures = TEST_WORLDS_DIR;

struct Outcome
{
  int status = -1;     // exit status, -1 when killed by a signal (an abort)
  std::string output;  // stdout and stderr
};

Outcome benchScan(const std::string& args)
{
  Outcome r;
  FILE* pipe = popen((std::string(BENCH_SCAN_PATH) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe)
    return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe))
    r.output += buf;
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(BenchScan, ABadWorldIsANamedErrorAndExitOne)
{
  const std::string bad = kFixtures + "/bad_thickness.yaml";
  const Outcome r = benchScan(bad + " 10");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output, "bench_scan: " + bad + ": walls[3].thickness: must be > 0\n");
  const Outcome missing = benchScan(kFixtures + "/missing.yaml 10");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_EQ(missing.output.find("terminate called"), std::string::npos) << missing.output;
}

TEST(BenchScan, BadIterationsPrintTheUsageAndExitTwo)
{
  for (const std::string args : { "x.yaml abc", "x.yaml 0", "x.yaml -5", "x.yaml 10 extra" })
  {
    const Outcome r = benchScan(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_EQ(r.output.rfind("usage: bench_scan", 0), 0U) << args << ": " << r.output;
  }
}

TEST(BenchScan, AGoodWorldRuns)
{
  const Outcome r = benchScan(kFixtures + "/good.yaml 10");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("full step"), std::string::npos) << r.output;
}

}  // namespace

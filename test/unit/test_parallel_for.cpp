// parallelFor: every job runs exactly once whatever the thread count, each into its own slot, and a
// job's exception reaches the caller after the threads have stopped.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "wallfollow_rl/parallel_for.hpp"

namespace wf = wallfollow_rl;

TEST(ParallelFor, RunsEveryJobOnceForAnyThreadCount)
{
  for (const int threads : { -1, 0, 1, 2, 7, 64 })
  {
    for (const std::size_t count : { 0UL, 1UL, 5UL, 200UL })
    {
      std::vector<int> runs(count, 0);
      std::vector<double> out(count, 0.0);
      wf::parallelFor(count, threads, [&](std::size_t i) {
        ++runs[i];
        out[i] = 0.5 * static_cast<double>(i * i);
      });
      for (std::size_t i = 0; i < count; ++i)
      {
        EXPECT_EQ(runs[i], 1) << "threads " << threads << " job " << i;
        EXPECT_EQ(out[i], 0.5 * static_cast<double>(i * i));
      }
    }
  }
}

TEST(ParallelFor, OneThreadRunsTheJobsInOrderOnTheCallingThread)
{
  std::vector<std::size_t> order;
  wf::parallelFor(6, 1, [&](std::size_t i) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<std::size_t>{ 0, 1, 2, 3, 4, 5 }));
}

TEST(ParallelFor, AJobsExceptionReachesTheCaller)
{
  for (const int threads : { 1, 3 })
  {
    std::atomic<int> ran{ 0 };
    EXPECT_THROW(wf::parallelFor(100, threads,
                                 [&](std::size_t i) {
                                   ++ran;
                                   if (i == 10)
                                     throw std::runtime_error("job 10");
                                 }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 11);
    // One thread stops at the failed job; several stop handing out jobs soon after it.
    if (threads == 1)
      EXPECT_EQ(ran.load(), 11);
  }
}

TEST(ParallelFor, TheDefaultIsAtLeastOneThread)
{
  EXPECT_GE(wf::defaultThreads(), 1);
}

// runInLoopGroup (loop_group.hpp): the members' passes run on one thread, in turn, each until it
// is done; a message one member leaves for another is handled in the other's next pass; a member
// may join while others run; an exception in a pass ends only that member and reaches its caller.
#include <gtest/gtest.h>

#include <atomic>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "wallfollow_rl/loop_group.hpp"

namespace
{
using wallfollow_rl::LoopPass;
using wallfollow_rl::runInLoopGroup;

// One end of a ping-pong: a pass takes what the other end left in `inbox` and answers in `outbox`,
// the way the simulator's scan and the learner's command go back and forth in lockstep.
struct Player
{
  std::deque<int>* inbox;
  std::deque<int>* outbox;
  int rounds;  // balls to return before the loop ends
  std::vector<int> seen;
  std::vector<std::thread::id> threads;

  LoopPass pass(ros::WallDuration /*wait*/)
  {
    threads.push_back(std::this_thread::get_id());
    if (static_cast<int>(seen.size()) == rounds)
    {
      return LoopPass::kDone;
    }
    if (inbox->empty())
    {
      return LoopPass::kIdle;
    }
    seen.push_back(inbox->front());
    inbox->pop_front();
    outbox->push_back(seen.back() + 1);
    return LoopPass::kBusy;
  }
};

TEST(LoopGroup, TwoMembersPlayPingPongOnOneThreadInOrder)
{
  std::deque<int> to_a{ 0 };
  std::deque<int> to_b;
  Player a{ &to_a, &to_b, 1000, {}, {} };
  Player b{ &to_b, &to_a, 1000, {}, {} };
  std::thread::id caller_a;
  std::thread ta([&a, &caller_a] {
    caller_a = std::this_thread::get_id();
    runInLoopGroup("ping_pong", [&a](ros::WallDuration w) { return a.pass(w); });
  });
  std::thread tb([&b] { runInLoopGroup("ping_pong", [&b](ros::WallDuration w) { return b.pass(w); }); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.seen.size(), 1000U);
  ASSERT_EQ(b.seen.size(), 1000U);
  for (int i = 0; i < 1000; ++i)
  {
    EXPECT_EQ(a.seen[static_cast<std::size_t>(i)], 2 * i);
    EXPECT_EQ(b.seen[static_cast<std::size_t>(i)], 2 * i + 1);
  }
  // Every pass of both on the one thread of the group, neither on its caller's.
  const std::thread::id group = a.threads.front();
  for (const auto& id : a.threads)
    EXPECT_EQ(id, group);
  for (const auto& id : b.threads)
    EXPECT_EQ(id, group);
  EXPECT_NE(group, caller_a);
}

TEST(LoopGroup, AMemberJoinsWhileAnotherRunsAndTheGroupEndsWithItsLastMember)
{
  std::atomic<bool> b_done{ false };
  std::atomic<int> a_passes{ 0 };
  // a runs until b has been served and ended; b ends on its third pass.
  std::thread ta([&] {
    runInLoopGroup("join_later", [&](ros::WallDuration) {
      ++a_passes;
      return b_done ? LoopPass::kDone : LoopPass::kIdle;
    });
  });
  while (a_passes < 3)
  {
    std::this_thread::yield();
  }
  int b_passes = 0;
  runInLoopGroup("join_later", [&](ros::WallDuration) {
    if (++b_passes == 3)
    {
      b_done = true;
      return LoopPass::kDone;
    }
    return LoopPass::kBusy;
  });
  ta.join();
  EXPECT_EQ(b_passes, 3);
  // The group's thread has ended with a; a new member gets a new one.
  int c_passes = 0;
  runInLoopGroup("join_later", [&](ros::WallDuration) { return ++c_passes == 2 ? LoopPass::kDone : LoopPass::kBusy; });
  EXPECT_EQ(c_passes, 2);
}

TEST(LoopGroup, IdleRoundsWaitAndBusyOnesDoNot)
{
  std::vector<double> waits;
  int pass = 0;
  runInLoopGroup("waits", [&](ros::WallDuration wait) {
    waits.push_back(wait.toSec());
    ++pass;
    if (pass == 4)
      return LoopPass::kDone;
    return pass == 2 ? LoopPass::kBusy : LoopPass::kIdle;
  });
  ASSERT_EQ(waits.size(), 4U);
  EXPECT_EQ(waits[0], 0.0);  // a member that just joined
  EXPECT_GT(waits[1], 0.0);  // after an idle round
  EXPECT_EQ(waits[2], 0.0);  // after a busy one
  EXPECT_GT(waits[3], 0.0);
}

TEST(LoopGroup, AnExceptionEndsOnlyItsMemberAndReachesItsCaller)
{
  std::atomic<bool> thrown{ false };
  std::atomic<int> other_passes{ 0 };
  std::thread other([&] {
    runInLoopGroup("throws", [&](ros::WallDuration) {
      ++other_passes;
      return thrown && other_passes > 1000 ? LoopPass::kDone : LoopPass::kBusy;
    });
  });
  std::string what;
  try
  {
    runInLoopGroup("throws", [&](ros::WallDuration) -> LoopPass {
      thrown = true;
      throw std::runtime_error("bad pass");
    });
  }
  catch (const std::runtime_error& e)
  {
    what = e.what();
  }
  other.join();
  EXPECT_EQ(what, "bad pass");
  EXPECT_GT(other_passes, 1000);  // it went on after the other member's exception
}

}  // namespace

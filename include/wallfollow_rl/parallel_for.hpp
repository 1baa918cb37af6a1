// Independent jobs over a few threads, with results that do not depend on how many: job i writes
// only its own slot, so a caller that keeps its results in a vector indexed by i and reads them in
// order after the call gets the same figures for any thread count. The greedy drives of the
// checkpoint selection use it (one job per start; every start drives in simulators of its own).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace wallfollow_rl
{

// The threads to use by default: every core (at least 1).
inline int defaultThreads()
{
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

// Calls job(i) for every i in [0, count) on at most `threads` threads (the calling one among them;
// threads <= 1 or a single job: all on the calling thread, in order). Jobs are handed out one at a
// time, so a few long ones do not leave the other threads idle. The first exception a job throws is
// rethrown here after every thread has stopped; jobs not yet begun then are not run.
template <typename Job>
void parallelFor(std::size_t count, int threads, const Job& job)
{
  const std::size_t workers = std::min<std::size_t>(count, threads < 1 ? 1 : static_cast<std::size_t>(threads));
  if (workers <= 1)
  {
    for (std::size_t i = 0; i < count; ++i)
      job(i);
    return;
  }
  std::atomic<std::size_t> next{ 0 };
  std::atomic<bool> failed{ false };
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < count && !failed; i = next++)
    {
      try
      {
        job(i);
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error)
          error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t)
  {
    try
    {
      pool.emplace_back(work);
    }
    catch (const std::system_error&)
    {
      break;  // no more threads to be had: those running (and this one) do every job
    }
  }
  work();
  for (std::thread& t : pool)
    t.join();
  if (error)
    std::rethrow_exception(error);
}

}  // namespace wallfollow_rl

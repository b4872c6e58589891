// SPDX-License-Identifier: BSD-3-Clause
// ThreadPool: every item runs exactly once, on the caller and the workers, run after run;
// each thread starts with its own block of the items; a call made during another (nested, or from a second thread) runs in its caller; a
// body's exception reaches the caller and leaves the pool usable; threads asleep between
// runs are woken.
#include "Simulation/ThreadPool.h"

#include "Simulation/Simulation.h"
#include "Status.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace bezmesh
{
namespace
{

TEST(ThreadPool, EveryItemRunsOnceInEveryRun)
{
  ThreadPool pool(2);
  for (int run = 0; run < 200; ++run)
  {
    const int count = run % 7 == 0 ? 1 : 50 + run;
    std::vector<std::atomic<int>> hits(count);
    pool.run(count, [&](int i) { ++hits[i]; });
    for (int i = 0; i < count; ++i)
    {
      ASSERT_EQ(hits[i].load(), 1) << "run " << run << " item " << i;
    }
  }
}

TEST(ThreadPool, WorkersAndCallerShareTheItems)
{
  ThreadPool pool(2);
  std::mutex lock;
  std::set<std::thread::id> threads;
  // Each item waits until two threads have taken one, so one thread cannot take them all.
  std::atomic<int> started{ 0 };
  pool.run(2,
    [&](int)
    {
      ++started;
      while (started.load() < 2)
      {
        std::this_thread::yield();
      }
      const std::lock_guard<std::mutex> guard(lock);
      threads.insert(std::this_thread::get_id());
    });
  EXPECT_EQ(threads.size(), 2u);
  EXPECT_EQ(threads.count(std::this_thread::get_id()), 1u);
}

// Workers and callers spin for a while before they sleep (ThreadPool.h): here every run
// starts after the worker has gone to sleep, and the caller waits longer than it spins for
// the worker's item, so both sleep and are woken, run after run.
TEST(ThreadPool, ThreadsThatSleptBetweenRunsAreWoken)
{
  ThreadPool pool(2);
  for (int run = 0; run < 5; ++run)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::atomic<int> started{ 0 };
    std::atomic<int> onWorker{ 0 };
    const std::thread::id caller = std::this_thread::get_id();
    pool.run(2,
      [&](int)
      {
        ++started;
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (started.load() < 2 && std::chrono::steady_clock::now() < giveUp)
        {
          std::this_thread::yield();
        }
        if (std::this_thread::get_id() != caller)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          ++onWorker;
        }
      });
    ASSERT_EQ(started.load(), 2) << "run " << run;
    ASSERT_EQ(onWorker.load(), 1) << "run " << run;
  }
}

// The caller owns the first half of the items, the worker the second: with the caller
// held in item 0 until another item starts, the worker starts item 2, not item 1.
TEST(ThreadPool, EachThreadStartsWithItsOwnBlock)
{
  ThreadPool pool(2);
  std::atomic<int> firstOther{ -1 };
  pool.run(4,
    [&](int i)
    {
      if (i == 0)
      {
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (firstOther.load() < 0 && std::chrono::steady_clock::now() < giveUp)
        {
          std::this_thread::yield();
        }
        return;
      }
      int none = -1;
      firstOther.compare_exchange_strong(none, i);
    });
  EXPECT_EQ(firstOther.load(), 2);
}

TEST(ThreadPool, NestedCallRunsInItsCaller)
{
  ThreadPool pool(2);
  std::atomic<int> inner{ 0 };
  pool.run(4,
    [&](int)
    {
      const std::thread::id outer = std::this_thread::get_id();
      pool.run(3,
        [&](int)
        {
          EXPECT_EQ(std::this_thread::get_id(), outer);
          ++inner;
        });
    });
  EXPECT_EQ(inner.load(), 12);
}

TEST(ThreadPool, CallsFromTwoThreadsBothComplete)
{
  ThreadPool pool(2);
  std::vector<std::atomic<long>> sums(2);
  auto caller = [&](int c)
  {
    for (int run = 0; run < 100; ++run)
    {
      pool.run(100, [&](int i) { sums[c] += i; });
    }
  };
  std::thread other(caller, 1);
  caller(0);
  other.join();
  EXPECT_EQ(sums[0].load(), 100L * 4950);
  EXPECT_EQ(sums[1].load(), 100L * 4950);
}

TEST(ThreadPool, ExceptionReachesTheCallerAndThePoolStaysUsable)
{
  ThreadPool pool(2);
  EXPECT_THROW(pool.run(100,
                 [](int i)
                 {
                   if (i == 37)
                   {
                     throw std::runtime_error("item 37");
                   }
                 }),
    std::runtime_error);
  std::atomic<int> hits{ 0 };
  pool.run(100, [&](int) { ++hits; });
  EXPECT_EQ(hits.load(), 100);
}

TEST(ThreadPool, RefusesNoThreads)
{
  EXPECT_THROW(ThreadPool(0), InputError);
  EXPECT_THROW(threadedFor(0), InputError);
}

// The threads of this process (Linux: one entry per thread in /proc/self/task).
int threadsOfThisProcess()
{
  int count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/task"))
  {
    ++count;
  }
  return count;
}

// threadedFor starts its worker once, and its copies share it (a simulation's settings
// are copied by value): the process has one thread more, before, between and after calls.
TEST(ThreadPool, ThreadedForStartsItsWorkersOnceForAllCopies)
{
  const int before = threadsOfThisProcess();
  const ParallelFor parallelFor = threadedFor(2);
  const ParallelFor copy = parallelFor; // NOLINT(performance-unnecessary-copy-initialization)
  EXPECT_EQ(threadsOfThisProcess(), before + 1);
  std::atomic<int> hits{ 0 };
  for (int run = 0; run < 20; ++run)
  {
    parallelFor(10, [&](int) { ++hits; });
    copy(10, [&](int) { ++hits; });
    EXPECT_EQ(threadsOfThisProcess(), before + 1);
  }
  EXPECT_EQ(hits.load(), 400);
}

} // namespace
} // namespace bezmesh

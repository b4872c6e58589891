// SPDX-License-Identifier: BSD-3-Clause
// ThreadPool: worker threads started once and reused by every run, for threadedFor.
//
// A simulation calls its ParallelFor once a step. Threads started and joined every step
// each begin with an empty allocator cache, and a step's objects are small; reused
// workers keep theirs warm (as vtkSMPTools' STDThread backend keeps its pool).
//
// Items: thread k (the caller is thread 0) owns the k-th of equal consecutive blocks of
// the items and takes its own first; a thread whose block is done takes the items left
// in the others'. An object kept from step to step is then stepped by the same thread
// each step, its memory in that core's cache; items taken by whichever thread comes first
// would move between cores from step to step.
//
// Waiting: a worker done with a job, and a caller waiting for the workers, spin for a
// while (SpinBeforeSleeping) before they sleep. A thread woken from a condition variable
// can start tens of microseconds late, and a step runs two jobs (its objects, then their
// join) with some microseconds between, its next step's objects following the join as
// closely.
#ifndef bezmesh_ThreadPool_h
#define bezmesh_ThreadPool_h

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bezmesh
{

class ThreadPool
{
public:
  // threads >= 1 in all, the caller of run() being one of them.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Runs body(i) for every i in [0, count) on the workers and the calling thread, and
  // returns when all are done. A call made while another runs (from another thread, or
  // from inside a body) runs its items in the calling thread. The first exception a body
  // throws is rethrown here, after the others have stopped; items not yet started are
  // then skipped.
  void run(int count, const std::function<void(int)>& body);

private:
  void workerLoop(int thread);
  void takeItems(int thread);

  std::vector<std::thread> Workers;
  std::mutex Running;  // held by the run in progress
  std::mutex Lock;     // guards the job fields below and the worker handshake
  std::condition_variable Wake;
  std::condition_variable Finished;
  const std::function<void(int)>* Body = nullptr;
  // The items of thread k are [Blocks[k].next, Blocks[k].end), next taken by any thread.
  struct alignas(64) Block
  {
    std::atomic<int> next{ 0 };
    int end = 0;
  };
  std::vector<Block> Blocks;
  // Job and Stopping are written under Lock, Busy is set under it and counted down by the
  // workers without it; all three are read without it while spinning.
  std::atomic<std::uint64_t> Job{ 0 }; // incremented to start a job
  std::atomic<int> Busy{ 0 };          // workers not yet done with the current job
  std::atomic<bool> Stopping{ false };
  std::exception_ptr Failure;
};

} // namespace bezmesh

#endif

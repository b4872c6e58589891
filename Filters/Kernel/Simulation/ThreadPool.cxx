// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/ThreadPool.h"

#include "Status.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace bezmesh
{
namespace
{
// Long enough to cover the gaps within a step and between steps (see the header),
// short enough that an idle pool gives its vCPUs back at once.
constexpr std::chrono::microseconds SpinBeforeSleeping(300);

void relaxCpu()
{
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins until ready() or SpinBeforeSleeping has passed; whether ready() became true.
template <typename Ready>
bool spinUntil(const Ready& ready)
{
  const auto until = std::chrono::steady_clock::now() + SpinBeforeSleeping;
  for (;;)
  {
    for (int k = 0; k < 64; ++k) // reading the clock costs more than a pause
    {
      if (ready())
      {
        return true;
      }
      relaxCpu();
    }
    if (std::chrono::steady_clock::now() >= until)
    {
      return ready();
    }
  }
}
} // namespace

ThreadPool::ThreadPool(int threads)
{
  if (threads < 1)
  {
    throw InputError("ThreadPool: threads must be >= 1");
  }
  this->Blocks = std::vector<Block>(static_cast<std::size_t>(threads));
  for (int k = 1; k < threads; ++k)
  {
    this->Workers.emplace_back([this, k] { this->workerLoop(k); });
  }
}

ThreadPool::~ThreadPool()
{
  {
    const std::lock_guard<std::mutex> lock(this->Lock);
    this->Stopping = true;
  }
  this->Wake.notify_all();
  for (std::thread& worker : this->Workers)
  {
    worker.join();
  }
}

void ThreadPool::run(int count, const std::function<void(int)>& body)
{
  std::unique_lock<std::mutex> running(this->Running, std::try_to_lock);
  if (!running.owns_lock() || this->Workers.empty() || count <= 1)
  {
    for (int i = 0; i < count; ++i)
    {
      body(i);
    }
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(this->Lock);
    this->Body = &body;
    const auto threads = static_cast<long long>(this->Blocks.size());
    for (long long k = 0; k < threads; ++k)
    {
      this->Blocks[k].next = static_cast<int>(k * count / threads);
      this->Blocks[k].end = static_cast<int>((k + 1) * count / threads);
    }
    this->Busy = static_cast<int>(this->Workers.size());
    this->Failure = nullptr;
    ++this->Job;
  }
  this->Wake.notify_all();
  this->takeItems(0);
  const auto allDone = [this] { return this->Busy.load() == 0; };
  spinUntil(allDone);
  std::unique_lock<std::mutex> lock(this->Lock);
  this->Finished.wait(lock, allDone);
  this->Body = nullptr;
  if (this->Failure)
  {
    std::rethrow_exception(this->Failure);
  }
}

void ThreadPool::workerLoop(int thread)
{
  std::uint64_t done = 0;
  for (;;)
  {
    const auto woken = [&] { return this->Stopping.load() || this->Job.load() != done; };
    if (!spinUntil(woken))
    {
      std::unique_lock<std::mutex> lock(this->Lock);
      this->Wake.wait(lock, woken);
    }
    if (this->Stopping)
    {
      return;
    }
    done = this->Job;
    this->takeItems(thread);
    if (--this->Busy == 0)
    {
      // Under the lock: the caller, between its check of Busy and its sleep, holds it.
      const std::lock_guard<std::mutex> lock(this->Lock);
      this->Finished.notify_one();
    }
  }
}

// The thread's own block first, then what is left of the others' (each item's index
// taken once, by an atomic counter per block).
void ThreadPool::takeItems(int thread)
{
  const int blocks = static_cast<int>(this->Blocks.size());
  for (int b = 0; b < blocks; ++b)
  {
    Block& block = this->Blocks[(thread + b) % blocks];
    for (int i = block.next++; i < block.end; i = block.next++)
    {
      try
      {
        (*this->Body)(i);
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(this->Lock);
        if (!this->Failure)
        {
          this->Failure = std::current_exception();
        }
        for (Block& stopped : this->Blocks)
        {
          stopped.next = stopped.end; // the others stop after their current item
        }
      }
    }
  }
}

} // namespace bezmesh

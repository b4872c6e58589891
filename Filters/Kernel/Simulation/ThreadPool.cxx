#include "Simulation/ThreadPool.h"

#include "Status.h"

namespace bezmesh
{

ThreadPool::ThreadPool(int threads)
{
  if (threads < 1)
  {
    throw InputError("ThreadPool: threads must be >= 1");
  }
  for (int k = 1; k < threads; ++k)
  {
    this->Workers.emplace_back([this] { this->workerLoop(); });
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
    this->Count = count;
    this->Next = 0;
    this->Busy = static_cast<int>(this->Workers.size());
    this->Failure = nullptr;
    ++this->Job;
  }
  this->Wake.notify_all();
  this->takeItems();
  std::unique_lock<std::mutex> lock(this->Lock);
  this->Finished.wait(lock, [this] { return this->Busy == 0; });
  this->Body = nullptr;
  if (this->Failure)
  {
    std::rethrow_exception(this->Failure);
  }
}

void ThreadPool::workerLoop()
{
  std::uint64_t done = 0;
  for (;;)
  {
    {
      std::unique_lock<std::mutex> lock(this->Lock);
      this->Wake.wait(lock, [&] { return this->Stopping || this->Job != done; });
      if (this->Stopping)
      {
        return;
      }
      done = this->Job;
    }
    this->takeItems();
    const std::lock_guard<std::mutex> lock(this->Lock);
    if (--this->Busy == 0)
    {
      this->Finished.notify_one();
    }
  }
}

// Items by an atomic counter, so that a thread held up by a large object takes fewer.
void ThreadPool::takeItems()
{
  for (int i = this->Next++; i < this->Count; i = this->Next++)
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
      this->Next = this->Count; // the others stop after their current item
    }
  }
}

} // namespace bezmesh

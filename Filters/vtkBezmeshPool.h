// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkBezmeshPool.h
 * @brief   Objects lent to one thread at a time: how a velocity field that needs scratch
 *          state (an expression evaluator, a cell to locate a point in) is sampled from
 *          several threads at once.
 *
 * Private to the module. Take() gives an idle object, or a new one made by the pool's
 * factory when every object is lent; Give() puts it back. A Lease takes one for its
 * lifetime. The pool grows to the number of threads that sample at once and keeps its
 * objects until it is destroyed.
 */
#ifndef vtkBezmeshPool_h
#define vtkBezmeshPool_h

#include <functional>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

template <typename T>
class vtkBezmeshPool
{
public:
  using Factory = std::function<std::unique_ptr<T>()>;

  explicit vtkBezmeshPool(Factory make)
    : Make(std::move(make))
  {
  }

  std::unique_ptr<T> Take() const
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (!this->Idle.empty())
      {
        std::unique_ptr<T> object = std::move(this->Idle.back());
        this->Idle.pop_back();
        return object;
      }
    }
    return this->Make();
  }

  void Give(std::unique_ptr<T> object) const
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Idle.push_back(std::move(object));
  }

  // One object of the pool for the lifetime of the lease.
  class Lease
  {
  public:
    explicit Lease(const vtkBezmeshPool& pool)
      : Pool(pool)
      , Object(pool.Take())
    {
    }
    ~Lease() { this->Pool.Give(std::move(this->Object)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    T& operator*() const { return *this->Object; }
    T* operator->() const { return this->Object.get(); }

  private:
    const vtkBezmeshPool& Pool;
    std::unique_ptr<T> Object;
  };

private:
  Factory Make;
  mutable std::mutex Mutex;
  mutable std::vector<std::unique_ptr<T>> Idle;
};

#endif

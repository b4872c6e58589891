// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshControllerExchange.h"

#include "vtkMultiProcessController.h"

#include <algorithm>
#include <numeric>

namespace
{
// Every process's `count` values of `mine`, in process order.
template <class T>
std::vector<std::vector<T>> gathered(
  vtkMultiProcessController* controller, const T* mine, vtkIdType count)
{
  const int processes = controller->GetNumberOfProcesses();
  std::vector<vtkIdType> lengths(processes, 0);
  controller->AllGather(&count, lengths.data(), 1);
  std::vector<vtkIdType> offsets(processes, 0);
  std::partial_sum(lengths.begin(), lengths.end() - 1, offsets.begin() + 1);
  const vtkIdType total = offsets.back() + lengths.back();
  // AllGatherV reads and writes one value at least.
  std::vector<T> all(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  const T none{};
  controller->AllGatherV(
    count > 0 ? mine : &none, all.data(), count, lengths.data(), offsets.data());
  std::vector<std::vector<T>> split(processes);
  for (int p = 0; p < processes; ++p)
  {
    split[p].assign(all.begin() + offsets[p], all.begin() + offsets[p] + lengths[p]);
  }
  return split;
}
} // namespace

vtkBezmeshControllerExchange::vtkBezmeshControllerExchange(vtkMultiProcessController* controller)
  : Controller(controller)
{
}

vtkBezmeshControllerExchange::~vtkBezmeshControllerExchange() = default;

int vtkBezmeshControllerExchange::rank() const
{
  return this->Controller->GetLocalProcessId();
}

std::vector<std::vector<double>> vtkBezmeshControllerExchange::allGather(
  const std::vector<double>& mine)
{
  return gathered(this->Controller.Get(), mine.data(), static_cast<vtkIdType>(mine.size()));
}

std::vector<std::string> vtkBezmeshControllerExchange::allGather(const std::string& mine)
{
  std::vector<std::string> strings;
  for (const std::vector<char>& chars :
    gathered(this->Controller.Get(), mine.data(), static_cast<vtkIdType>(mine.size())))
  {
    strings.emplace_back(chars.begin(), chars.end());
  }
  return strings;
}

// SPDX-License-Identifier: BSD-3-Clause
// Error policy of the kernel.
//
// Malformed input (NaN or infinite coordinates, too few points, a degree that does not
// match the number of control points) throws bezmesh::InputError with a message that
// names the function and what was wrong. Algorithms that may fail on well-formed input
// (Newton that does not converge, a subdivision budget that runs out) never throw: they
// return a result that carries a Status, so callers can recover without try/catch.
#ifndef bezmesh_Status_h
#define bezmesh_Status_h

#include <stdexcept>
#include <string>
#include <utility>

namespace bezmesh
{

class InputError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

enum class StatusCode
{
  Ok,
  InvalidInput,
  NotConverged,
  BudgetExhausted,
  Degenerate
};

class Status
{
public:
  Status() = default;
  static Status ok() { return Status(); }
  static Status error(StatusCode code, std::string message)
  {
    Status s;
    s.Code = code;
    s.Message = std::move(message);
    return s;
  }

  bool isOk() const { return this->Code == StatusCode::Ok; }
  StatusCode code() const { return this->Code; }
  const std::string& message() const { return this->Message; }

private:
  StatusCode Code = StatusCode::Ok;
  std::string Message;
};

} // namespace bezmesh

#endif

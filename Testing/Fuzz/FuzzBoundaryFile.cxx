// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the boundary file reader (Geometry/BoundaryFile.h).
//
// For any input the reader must return without crashing, leaking or undefined behaviour
// (the build adds AddressSanitizer and UBSan), and:
// - on error: an empty boundary and a message "readBoundary: line L: ..." (L >= 1), or
//   "readBoundary: ..." for a read error;
// - on success: write -> read gives the same boundary bit for bit and the same text, and
//   checkBoundary answers (small boundaries only, to keep each run short).
// A broken property aborts, which libFuzzer reports as a crash with the input saved.
#include "Geometry/BoundaryFile.h"
#include "Geometry/Shapes.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

namespace
{
void require(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "FuzzBoundaryFile: property broken: %s\n", what);
    std::abort();
  }
}

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

bool identical(const bezmesh::Boundary& a, const bezmesh::Boundary& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (std::size_t l = 0; l < a.size(); ++l)
  {
    if (a[l].curves.size() != b[l].curves.size())
    {
      return false;
    }
    for (std::size_t c = 0; c < a[l].curves.size(); ++c)
    {
      const bezmesh::QuadraticBSpline& x = a[l].curves[c];
      const bezmesh::QuadraticBSpline& y = b[l].curves[c];
      if (x.isClosed() != y.isClosed() || x.deBoorPointCount() != y.deBoorPointCount() ||
        x.knots().size() != y.knots().size())
      {
        return false;
      }
      for (int i = 0; i < x.deBoorPointCount(); ++i)
      {
        if (!sameBits(x.deBoorPoint(i).x(), y.deBoorPoint(i).x()) ||
          !sameBits(x.deBoorPoint(i).y(), y.deBoorPoint(i).y()))
        {
          return false;
        }
      }
      for (std::size_t i = 0; i < x.knots().size(); ++i)
      {
        if (!sameBits(x.knots()[i], y.knots()[i]))
        {
          return false;
        }
      }
    }
  }
  return true;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream input(std::string(reinterpret_cast<const char*>(data), size));
  const bezmesh::BoundaryReadResult r = bezmesh::readBoundary(input);
  if (!r.status.isOk())
  {
    require(r.boundary.empty(), "an error left a partial boundary");
    require(r.status.message().rfind("readBoundary: ", 0) == 0, "error message prefix");
    require(r.line >= 1, "error line number");
    return 0;
  }
  require(!r.boundary.empty() && r.line == 0, "success has loops and no error line");

  std::ostringstream first;
  bezmesh::writeBoundary(first, r.boundary);
  std::istringstream again(first.str());
  const bezmesh::BoundaryReadResult back = bezmesh::readBoundary(again);
  require(back.status.isOk(), "the written boundary reads back");
  require(identical(back.boundary, r.boundary), "write -> read is exact");
  std::ostringstream second;
  bezmesh::writeBoundary(second, back.boundary);
  require(second.str() == first.str(), "writing is deterministic");

  int pieces = 0;
  for (const bezmesh::BoundaryLoop& loop : r.boundary)
  {
    for (const bezmesh::QuadraticBSpline& curve : loop.curves)
    {
      pieces += curve.pieceCount();
    }
  }
  if (pieces <= 32)
  {
    const bezmesh::Status check = bezmesh::checkBoundary(r.boundary);
    require(check.isOk() || !check.message().empty(), "checkBoundary explains a failure");
  }
  return 0;
}

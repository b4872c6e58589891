// Kernel triangles -> vtkUnstructuredGrid -> kernel triangles is exact, and neighbours
// share their edge's corners and mid-edge node.
#include "vtkBezmeshConversion.h"

#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>
#include <iostream>

namespace
{
bool check(bool condition, const char* what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}
}

int TestBezmeshConversion(int, char*[])
{
  using bezmesh::Point2;
  // Two curved triangles sharing the edge (1,0)-(0,1), whose control point is (0.625, 0.625).
  // Dyadic coordinates make every conversion exact in binary floating point.
  const bezmesh::QuadraticTriangle a = { Point2(0, 0), Point2(1, 0), Point2(0, 1),
    Point2(0.5, -0.125), Point2(0.625, 0.625), Point2(-0.125, 0.5) };
  const bezmesh::QuadraticTriangle b = { Point2(1, 0), Point2(1, 1), Point2(0, 1),
    Point2(1.125, 0.5), Point2(0.5, 1.125), Point2(0.625, 0.625) };

  auto grid = vtkBezmeshConversion::GridFromTriangles({ a, b });
  bool ok = true;
  ok &= check(grid->GetNumberOfCells() == 2, "two cells");
  // 4 corners + 5 distinct edges: the shared edge's mid-edge node appears once.
  ok &= check(grid->GetNumberOfPoints() == 9, "nine points (shared edge merged)");
  ok &= check(grid->GetCellType(0) == VTK_QUADRATIC_TRIANGLE, "quadratic triangle cells");

  // The mid-edge node of edge (0,1) of `a` is (P0 + 2 P1 + P2) / 4 = (0.5, -0.0625).
  double m[3];
  grid->GetPoint(grid->GetCell(0)->GetPointId(3), m);
  ok &= check(m[0] == 0.5 && m[1] == -0.0625 && m[2] == 0.0, "mid-edge node on the curve");

  const bezmesh::QuadraticTriangle* expected[2] = { &a, &b };
  for (vtkIdType c = 0; c < 2; ++c)
  {
    bezmesh::QuadraticTriangle back;
    ok &= check(vtkBezmeshConversion::GetCellControlPoints(grid, c, back), "cell readable");
    for (int i = 0; i < 6; ++i)
    {
      ok &= check(back[i] == (*expected[c])[i], "round trip is bit-exact");
    }
  }

  // A linear triangle is not a Bezmesh cell.
  vtkIdType ids[3] = { 0, 1, 2 };
  grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
  bezmesh::QuadraticTriangle untouched = a;
  ok &= check(!vtkBezmeshConversion::GetCellControlPoints(grid, 2, untouched), "linear cell refused");
  ok &= check(untouched[0] == a[0], "refused cell leaves the output alone");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

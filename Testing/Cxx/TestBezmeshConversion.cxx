// SPDX-License-Identifier: BSD-3-Clause
// Kernel triangles -> vtkUnstructuredGrid -> kernel triangles is exact, and neighbours
// share their edge's corners and mid-edge node.
#include "vtkBezmeshConversion.h"

#include "vtkBezmeshArrays.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <random>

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

// Two grids are the same to the bit: points, connectivity and every point array.
bool sameGrids(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2])
    {
      return false;
    }
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    for (int i = 0; i < 6; ++i)
    {
      if (a->GetCell(c)->GetPointId(i) != b->GetCell(c)->GetPointId(i))
      {
        return false;
      }
    }
  }
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y || x->GetNumberOfComponents() != y->GetNumberOfComponents())
    {
      return false;
    }
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int k = 0; k < x->GetNumberOfComponents(); ++k)
      {
        const double u = x->GetComponent(t, k), v = y->GetComponent(t, k);
        if (u != v && !(std::isnan(u) && std::isnan(v)))
        {
          return false;
        }
      }
    }
  }
  return true;
}

// A fan of curved triangles around the origin with random (non-dyadic) coordinates.
bezmesh::CurvedMesh randomFan(int sectors, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  bezmesh::MeshInput input;
  input.vertices.emplace_back(jitter(rng), jitter(rng));
  for (int i = 0; i < sectors; ++i)
  {
    const double angle = 2 * M_PI * i / sectors;
    input.vertices.emplace_back(std::cos(angle) + jitter(rng), std::sin(angle) + jitter(rng));
  }
  std::vector<bezmesh::Point2> spokes(sectors), rims(sectors);
  for (int i = 0; i < sectors; ++i)
  {
    const bezmesh::Point2 rim = input.vertices[1 + i];
    const bezmesh::Point2 next = input.vertices[1 + (i + 1) % sectors];
    spokes[i] = 0.5 * (input.vertices[0] + rim) + bezmesh::Point2(jitter(rng), jitter(rng)) * 0.2;
    rims[i] = 0.55 * (rim + next); // bulges outward a little
  }
  for (int i = 0; i < sectors; ++i)
  {
    const int j = (i + 1) % sectors;
    input.triangles.push_back({ 0, 1 + i, 1 + j });
    input.edgeControlPoints.push_back({ spokes[i], rims[i], spokes[j] });
    input.objectIds.push_back(i % 3);
  }
  return bezmesh::CurvedMesh::fromTriangles(input);
}

bool checkMeshRoundTrip()
{
  bool ok = true;
  const bezmesh::CurvedMesh mesh = randomFan(12, 5);
  auto grid = vtkBezmeshConversion::GridFromMesh(mesh);
  ok &= check(grid->GetNumberOfCells() == 12, "one cell per triangle");
  ok &= check(grid->GetNumberOfPoints() == 13 + 24, "one point per vertex and per edge");

  bezmesh::CurvedMesh back;
  std::string error;
  ok &= check(vtkBezmeshConversion::MeshFromGrid(grid, back, error), "grid converts back");
  ok &= check(back.triangleCount() == 12 && back.edgeCount() == 24, "same mesh size");
  for (bezmesh::TriangleId t : back.triangleIds())
  {
    const bezmesh::QuadraticTriangle x = mesh.bezierTriangle(t), y = back.bezierTriangle(t);
    for (int i = 0; i < 6; ++i)
    {
      ok &= check(x[i] == y[i], "mesh -> grid -> mesh keeps every control point bit-exactly");
    }
    ok &= check(mesh.triangle(t).objectId == back.triangle(t).objectId, "object ids kept");
  }
  auto again = vtkBezmeshConversion::GridFromMesh(back);
  ok &= check(sameGrids(grid, again), "grid -> mesh -> grid is bit-exact");

  // A foreign grid without the control-point array: the control points come from the
  // nodes, P1 = 2 M - (P0 + P2) / 2, and the nodes come back within a rounding or two.
  grid->GetPointData()->RemoveArray(vtkBezmeshArrays::BezierControlPoint);
  ok &= check(vtkBezmeshConversion::MeshFromGrid(grid, back, error), "foreign grid converts");
  auto foreign = vtkBezmeshConversion::GridFromMesh(back);
  double worst = 0;
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    grid->GetPoint(p, x);
    foreign->GetPoint(p, y);
    worst = std::max({ worst, std::abs(x[0] - y[0]), std::abs(x[1] - y[1]) });
  }
  ok &= check(worst <= 4e-16, "foreign grid's nodes reproduced to rounding (|x| <= 1.1)");

  // Not a Bezmesh grid: a clear refusal.
  vtkNew<vtkUnstructuredGrid> linear;
  linear->SetPoints(grid->GetPoints());
  vtkIdType tri[3] = { 0, 1, 2 };
  linear->InsertNextCell(VTK_TRIANGLE, 3, tri);
  ok &= check(!vtkBezmeshConversion::MeshFromGrid(linear, back, error), "linear grid refused");
  ok &= check(error.find("VTK_QUADRATIC_TRIANGLE") != std::string::npos, "message names the cell type");
  return ok;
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

  ok &= checkMeshRoundTrip();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

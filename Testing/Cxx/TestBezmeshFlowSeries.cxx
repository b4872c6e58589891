// SPDX-License-Identifier: BSD-3-Clause
// Flows from solvers: a dataset's quadratic cells interpolated with their own shape
// functions (exact on fields the cells reproduce, where VTK's linear location is not), and
// time series of datasets (.pvd, file patterns) followed within the bound of their space and
// time interpolation errors.
//
// Writes the series it reads into BEZMESH_SERIES_DIR, where the bezmesh app's test
// App.bezmesh.DatasetSeries reads them too.
#include "vtkBezmeshFlowSeries.h"
#include "vtkBezmeshVelocityFields.h"

#include "Simulation/Integrators.h"

#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

namespace
{
using bezmesh::Point2;
const double pi = 3.141592653589793;
const std::string folder = BEZMESH_SERIES_DIR;

bool check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

// --- Grids ------------------------------------------------------------------------------
enum class Cells
{
  QuadraticTriangles, // two VTK_QUADRATIC_TRIANGLE per square, split along its diagonal
  QuadraticQuads,     // VTK_QUADRATIC_QUAD (8 nodes; the lattice's centres are unused)
  BiquadraticQuads    // VTK_BIQUADRATIC_QUAD (9 nodes)
};

using Map = std::function<Point2(double, double)>;

// The image under `map` of the nx x ny squares of [0, 1]^2, quadratic cells whose nodes
// are the images of the reference nodes: an isoparametric grid, curved where `map` is not
// affine. The point array "Velocity" is f at every node.
vtkSmartPointer<vtkUnstructuredGrid> quadraticGrid(
  int nx, int ny, const Map& map, Cells cells, const std::function<Point2(const Point2&)>& f)
{
  const int mx = 2 * nx + 1;
  const int my = 2 * ny + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  for (int j = 0; j < my; ++j)
  {
    for (int i = 0; i < mx; ++i)
    {
      const Point2 x = map(i / (2.0 * nx), j / (2.0 * ny));
      points->InsertNextPoint(x.x(), x.y(), 0.0);
      const Point2 u = f(x);
      velocity->InsertNextTuple3(u.x(), u.y(), 0.0);
    }
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(velocity);
  grid->GetPointData()->SetActiveVectors("Velocity");
  for (int b = 0; b < ny; ++b)
  {
    for (int a = 0; a < nx; ++a)
    {
      // Node (di, dj) of the square (a, b), di, dj in 0..2.
      auto n = [&](int di, int dj) -> vtkIdType { return (2 * b + dj) * mx + 2 * a + di; };
      if (cells == Cells::QuadraticTriangles)
      {
        const vtkIdType t1[6] = { n(0, 0), n(2, 0), n(2, 2), n(1, 0), n(2, 1), n(1, 1) };
        const vtkIdType t2[6] = { n(0, 0), n(2, 2), n(0, 2), n(1, 1), n(1, 2), n(0, 1) };
        grid->InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, t1);
        grid->InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, t2);
      }
      else
      {
        const vtkIdType q[9] = { n(0, 0), n(2, 0), n(2, 2), n(0, 2), n(1, 0), n(2, 1), n(1, 2),
          n(0, 1), n(1, 1) };
        const bool nine = cells == Cells::BiquadraticQuads;
        grid->InsertNextCell(nine ? VTK_BIQUADRATIC_QUAD : VTK_QUADRATIC_QUAD, nine ? 9 : 8, q);
      }
    }
  }
  return grid;
}

Point2 identity(double u, double v)
{
  return Point2(u, v);
}

// The unit square onto itself, its inside bent (Jacobian 1 + 0.08 pi sin(pi (u + v)) > 0):
// the cells' inner edges are curved, the boundary straight.
Point2 bent(double u, double v)
{
  const double s = 0.08 * std::sin(pi * u) * std::sin(pi * v);
  return Point2(u + s, v + s);
}

// The half annulus 0.5 <= r <= 1, 0 <= theta <= pi: every edge along theta is an arc.
Point2 halfAnnulus(double u, double v)
{
  const double r = 0.5 + 0.5 * u;
  return Point2(r * std::cos(pi * v), r * std::sin(pi * v));
}

Point2 linearField(const Point2& x)
{
  return Point2(2 * x.x() - x.y() + 1, 0.5 * x.x() + 3 * x.y() - 2);
}

Point2 quadraticField(const Point2& x)
{
  return Point2(
    x.x() * x.x() - x.x() * x.y() + 0.5 * x.y() * x.y(), 3 * x.x() * x.y() - x.y() * x.y() + x.x());
}

// Points of the grid's cells, drawn uniformly in random cells' parametric domains (a
// quarter of them within 1e-3 of an edge), mapped by the cells' own maps: inside the grid
// exactly as its cells define it, curved boundary bulges included.
std::vector<Point2> pointsInCells(vtkUnstructuredGrid* grid, int count, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<vtkIdType> cell(0, grid->GetNumberOfCells() - 1);
  vtkNew<vtkGenericCell> c;
  std::vector<double> weights(9);
  std::vector<Point2> points;
  for (int k = 0; k < count; ++k)
  {
    grid->GetCell(cell(random), c);
    double p[3] = { unit(random), unit(random), 0.0 };
    if (k % 4 == 0)
    {
      p[1] = 1e-3 * p[1]; // near the edge s = 0
    }
    if (c->GetCellType() == VTK_QUADRATIC_TRIANGLE && p[0] + p[1] > 1.0)
    {
      p[0] = 1.0 - p[0];
      p[1] = 1.0 - p[1];
    }
    double x[3];
    int subId = 0;
    c->EvaluateLocation(subId, p, x, weights.data());
    points.emplace_back(x[0], x[1]);
  }
  return points;
}

// The largest error of VTK's own location (vtkStaticCellLocator::FindCell's weights), and
// the number of points it finds in no cell.
void linearLocationError(vtkUnstructuredGrid* grid, const std::vector<Point2>& points,
  const std::function<Point2(const Point2&)>& f, double& worst, int& lost)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(grid);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  vtkDataArray* v = grid->GetPointData()->GetArray("Velocity");
  std::vector<double> weights(9);
  worst = 0.0;
  lost = 0;
  for (const Point2& x : points)
  {
    double position[3] = { x.x(), x.y(), 0.0 }, pcoords[3];
    if (locator->FindCell(position, 0.0, cell, pcoords, weights.data()) < 0)
    {
      ++lost;
      continue;
    }
    Point2 u = Point2::Zero();
    for (vtkIdType i = 0; i < cell->GetNumberOfPoints(); ++i)
    {
      const vtkIdType p = cell->GetPointId(i);
      u += weights[i] * Point2(v->GetComponent(p, 0), v->GetComponent(p, 1));
    }
    worst = std::max(worst, (u - f(x)).norm());
  }
}

const char* nameOf(Cells cells)
{
  return cells == Cells::QuadraticTriangles ? "quadratic triangles"
    : cells == Cells::QuadraticQuads        ? "quadratic quads"
                                            : "biquadratic quads";
}

// A linear field on curved cells, a quadratic one on straight cells: reproduced to rounding
// at points everywhere in the cells, also where VTK's linear location errs or finds none.
bool testQuadraticCells()
{
  bool ok = true;
  struct Case
  {
    const char* Shape;
    Map Geometry;
    std::function<Point2(const Point2&)> Field;
    bool Curved;
  };
  const Case cases[] = { { "bent square, linear field", bent, linearField, true },
    { "half annulus, linear field", halfAnnulus, linearField, true },
    { "straight square, quadratic field", identity, quadraticField, false } };
  for (const Case& c : cases)
  {
    for (Cells cells :
      { Cells::QuadraticTriangles, Cells::QuadraticQuads, Cells::BiquadraticQuads })
    {
      vtkSmartPointer<vtkUnstructuredGrid> grid = quadraticGrid(6, 5, c.Geometry, cells, c.Field);
      std::string error;
      auto field = vtkBezmeshDataSetField::Create(grid, "Velocity", error);
      if (!check(field != nullptr, "dataset field of the grid: " + error))
      {
        return false;
      }
      const std::vector<Point2> points = pointsInCells(grid, 4000, 7);
      double worst = 0.0;
      int outside = 0;
      for (const Point2& x : points)
      {
        const bezmesh::FieldSample s = field->sample(x, 0.0);
        outside += s.status != bezmesh::SampleStatus::Ok;
        if (s.status == bezmesh::SampleStatus::Ok)
        {
          worst = std::max(worst, (s.velocity - c.Field(x)).norm());
        }
      }
      double linearWorst = 0.0;
      int lost = 0;
      linearLocationError(grid, points, c.Field, linearWorst, lost);
      std::cout << c.Shape << ", " << nameOf(cells) << ": max error " << worst << ", " << outside
                << " of " << points.size() << " points not found; VTK's linear location: max error "
                << linearWorst << ", " << lost << " not found\n";
      const std::string what = std::string(c.Shape) + ", " + nameOf(cells);
      ok &= check(outside == 0, what + ": every point of a cell is found");
      // |u| <= 5 on these grids: rounding only.
      ok &= check(worst < 1e-12, what + ": the field is reproduced");
      if (c.Curved)
      {
        // The test tells the two apart: the linear location is wrong on curved cells.
        ok &= check(linearWorst > 1e-5, what + ": VTK's linear location errs on curved cells");
      }
    }
  }
  // The half annulus's outer arcs bulge beyond their chords: points there are in no linear
  // sub-cell, yet in the grid.
  vtkSmartPointer<vtkUnstructuredGrid> annulus =
    quadraticGrid(2, 4, halfAnnulus, Cells::QuadraticTriangles, linearField);
  std::string error;
  auto field = vtkBezmeshDataSetField::Create(annulus, "Velocity", error);
  const Point2 bulge(0.999 * std::cos(pi / 16), 0.999 * std::sin(pi / 16)); // mid-arc, inside
  const bezmesh::FieldSample s = field->sample(bulge, 0.0);
  ok &=
    check(s.status == bezmesh::SampleStatus::Ok && (s.velocity - linearField(bulge)).norm() < 1e-12,
      "a point in the bulge of a curved boundary edge is found and interpolated exactly");
  for (const Point2& outside : { Point2(1.01 * std::cos(pi / 16), 1.01 * std::sin(pi / 16)),
         Point2(0.0, 0.3), Point2(0.0, -0.8), Point2(0.7, -1e-3), Point2(5.0, 5.0) })
  {
    ok &= check(field->sample(outside, 0.0).status == bezmesh::SampleStatus::OutOfDomain,
      "beyond the curved boundary, in the hole, below: outside (" + std::to_string(outside.x()) +
        ", " + std::to_string(outside.y()) + ")");
  }
  return ok;
}

// --- Series on disk ---------------------------------------------------------------------
void writeGrid(vtkUnstructuredGrid* grid, const std::string& path, bool timeValue, double time)
{
  vtkNew<vtkUnstructuredGrid> copy;
  copy->ShallowCopy(grid);
  if (timeValue)
  {
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->InsertNextValue(time);
    copy->GetFieldData()->AddArray(t);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(copy);
  writer->SetFileName(path.c_str());
  writer->Write();
}

std::string numbered(const std::string& stem, int k)
{
  char digits[8];
  std::snprintf(digits, sizeof digits, "%02d", k);
  return stem + "_" + digits + ".vtu";
}

// The steps of u(x, t) at t_k = t0 + k dt, k = 0..steps, written as stem_%02d.vtu (with
// TimeValue when `timeValue`) and listed in stem.pvd in reverse order (a .pvd need not be
// sorted), on the grid `grid(f)` for the field f = u(., t_k).
void writeSeries(const std::string& stem, int steps, double t0, double dt, bool timeValue,
  const std::function<vtkSmartPointer<vtkUnstructuredGrid>(double)>& gridAt)
{
  std::ofstream pvd(folder + "/" + stem + ".pvd");
  pvd.precision(17);
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (int k = steps; k >= 0; --k)
  {
    const double t = t0 + k * dt;
    writeGrid(gridAt(t), folder + "/" + numbered(stem, k), timeValue, t);
    pvd << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << numbered(stem, k)
        << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
}

// u = (1 + t) A(x) + t B(x), A and B linear: linear in time and in space.
Point2 linearInTime(const Point2& x, double t)
{
  const Point2 a(-(x.y() - 0.5), x.x() - 0.5);
  const Point2 b(
    0.3 * (x.x() - 0.5) - 0.2 * (x.y() - 0.5), 0.1 * (x.x() - 0.5) - 0.3 * (x.y() - 0.5));
  return (1.0 + t) * a + t * b;
}

// The series of linearInTime on bent quadratic triangles reproduces it exactly: every sample
// and every RK4 trajectory to rounding, whether read from the .pvd, the pattern with
// TimeValue, or the pattern with its times given; outside its times it is refused.
bool testLinearInTimeSeries()
{
  bool ok = true;
  auto gridAt = [](double t)
  {
    return quadraticGrid(
      5, 5, bent, Cells::QuadraticTriangles, [t](const Point2& x) { return linearInTime(x, t); });
  };
  writeSeries("linear", 4, 0.0, 0.25, true, gridAt);
  std::string error;
  auto formula = vtkBezmeshFormulaField::Create("(1+t)*(-(y-0.5)) + t*(0.3*(x-0.5) - 0.2*(y-0.5))",
    "(1+t)*(x-0.5) + t*(0.1*(x-0.5) - 0.3*(y-0.5))", error);
  for (const std::string& source : { "linear.pvd", "linear_%02d.vtu", "linear_%2d.vtu" })
  {
    const std::vector<double> times =
      source == "linear_%2d.vtu" ? std::vector<double>{ 0.0, 0.25 } : std::vector<double>{};
    const std::string name = source == "linear_%2d.vtu" ? "linear_%02d.vtu" : source;
    auto series = vtkBezmeshFlowSeries::FromFile(folder + "/" + name, times, "", error);
    if (!check(series != nullptr, source + ": " + error))
    {
      return false;
    }
    ok &= check(series->GetNumberOfSteps() == 5 && series->GetTime(0) == 0.0 &&
        series->GetTime(4) == 1.0 && series->GetTime(1) == 0.25 && !series->isSteady() &&
        series->isThreadSafe(),
      source + ": 5 steps at 0, 0.25, .., 1");
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k)
    {
      const Point2 x(unit(random), unit(random));
      const double t = k % 10 == 0 ? 0.25 * (k % 5) : unit(random);
      const bezmesh::FieldSample s = series->sample(x, t);
      ok &= check(s.status == bezmesh::SampleStatus::Ok, source + ": inside");
      worst = std::max(worst, (s.velocity - linearInTime(x, t)).norm());
    }
    // RK4 over [0, 1] in 40 steps from points around the centre (radius <= 0.3: they stay
    // in the square), through the series and through the formula.
    double trajectory = 0.0;
    for (int p = 0; p < 8; ++p)
    {
      Point2 a(0.5 + 0.3 * std::cos(p), 0.5 + 0.3 * std::sin(p));
      Point2 b = a;
      for (int n = 0; n < 40 && ok; ++n)
      {
        const bezmesh::PointAdvance ra = bezmesh::rk4Step(*series, a, n / 40.0, 1 / 40.0);
        const bezmesh::PointAdvance rb = bezmesh::rk4Step(*formula, b, n / 40.0, 1 / 40.0);
        ok &= check(ra.status.isOk() && rb.status.isOk(), source + ": RK4 steps");
        a = ra.position;
        b = rb.position;
      }
      trajectory = std::max(trajectory, (a - b).norm());
    }
    std::cout << source << ": linear-in-time field, max sample error " << worst
              << ", max trajectory difference " << trajectory << "\n";
    ok &= check(worst < 1e-13, source + ": the linear-in-time field is reproduced");
    ok &= check(trajectory < 1e-13, source + ": RK4 through the series = RK4 through the formula");

    // Refused, not clamped, outside [0, 1].
    ok &= check(
      series->sample(Point2(0.5, 0.5), 1.0 + 1e-12).status == bezmesh::SampleStatus::OutOfDomain &&
        series->sample(Point2(0.5, 0.5), -1e-12).status == bezmesh::SampleStatus::OutOfDomain &&
        series->sample(Point2(0.5, 0.5), std::nan("")).status == bezmesh::SampleStatus::NonFinite &&
        series->sample(Point2(1.5, 0.5), 0.5).status == bezmesh::SampleStatus::OutOfDomain,
      source + ": outside the times and the grid");
    ok &= check(series->CheckTimes(0.0, 1.0).empty() && series->CheckTimes(0.3, 0.4).empty(),
      source + ": a run within the times");
    const std::string outside = series->CheckTimes(0.5, 1.5);
    ok &= check(outside.find("[0.5, 1.5], outside the time steps [0, 1]") != std::string::npos,
      source + ": a run past the end: " + outside);
  }
  return ok;
}

bool refused(const std::string& name, const std::vector<double>& times, const std::string& expected)
{
  std::string error;
  const bool none = vtkBezmeshFlowSeries::FromFile(name, times, "", error) == nullptr;
  std::cout << "refused: " << error << "\n";
  return check(none && error.find(expected) != std::string::npos,
    "'" + name + "' refused with \"" + expected + "\": " + error);
}

bool testRefusals()
{
  bool ok = true;
  std::string error;
  auto gridAt = [](double t)
  {
    return quadraticGrid(
      2, 2, identity, Cells::QuadraticTriangles, [t](const Point2& x) { return Point2(t, x.x()); });
  };
  writeSeries("plain", 1, 0.0, 1.0, false, gridAt);
  ok &= refused(folder + "/plain_%02d.vtu", {}, "no finite TimeValue field data");
  ok &= refused(folder + "/nothing_%02d.vtu", {}, "no file matches the pattern");
  ok &= refused(folder + "/plain_%02d%d.vtu", {}, "one integer conversion");
  ok &= refused(folder + "/plain_%02d.vtu", { 0.0, -1.0 }, "dt > 0");
  ok &= refused(folder + "/plain.pvd", { 0.0, 1.0 }, "for a file pattern only");
  ok &= refused(folder + "/missing.pvd", {}, "no such file");
  auto single = vtkBezmeshFlowSeries::FromFile(folder + "/plain_01.vtu", {}, "", error);
  ok &= check(single && single->isSteady() && single->GetNumberOfSteps() == 1 &&
      single->CheckTimes(-5.0, 5.0).empty() &&
      single->velocity(Point2(0.25, 0.5), 7.0) == Point2(1.0, 0.25),
    "one dataset: a steady field at every time");
  {
    std::ofstream pvd(folder + "/twoparts.pvd");
    pvd << "<VTKFile type=\"Collection\"><Collection>\n"
           "<DataSet timestep=\"0\" part=\"0\" file=\"plain_00.vtu\"/>\n"
           "<DataSet timestep=\"0\" part=\"1\" file=\"plain_01.vtu\"/>\n"
           "</Collection></VTKFile>\n";
  }
  ok &= refused(folder + "/twoparts.pvd", {}, "several parts");
  {
    std::ofstream pvd(folder + "/gone.pvd");
    pvd << "<VTKFile type=\"Collection\"><Collection>\n"
           "<DataSet timestep=\"0\" file=\"plain_00.vtu\"/>\n"
           "<DataSet timestep=\"1\" file=\"plain_07.vtu\"/>\n"
           "</Collection></VTKFile>\n";
  }
  ok &= refused(folder + "/gone.pvd", {}, "no such file '" + folder + "/plain_07.vtu'");
  {
    std::ofstream junk(folder + "/junk.pvd");
    junk << "not xml\n";
  }
  ok &= refused(folder + "/junk.pvd", {}, "is not a .pvd collection");
  // The steps are named by file and time when one is refused.
  ok &= check(vtkBezmeshFlowSeries::FromFile(
                folder + "/plain_%02d.vtu", { 0.0, 1.0 }, "W", error) == nullptr &&
      error.find(
        "plain_00.vtu' (t = 0): dataset velocity field: the dataset has no point array \"W\"") !=
        std::string::npos,
    "a step without the array is named: " + error);
  return ok;
}

// --- The reversed vortex as a series ----------------------------------------------------
// u(x, t) = g(x) c(t), g = (sin^2(pi x) sin(2 pi y), -sin(2 pi x) sin^2(pi y)), c = cos(pi t):
// the reversed single vortex of period 1.
Point2 g(const Point2& x)
{
  const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y());
  return Point2(sx * sx * std::sin(2 * pi * x.y()), -std::sin(2 * pi * x.x()) * sy * sy);
}

double c(double t)
{
  return std::cos(pi * t);
}

// The logarithmic norm (2-norm) of g's Jacobian [[a, b], [d, -a]]: the largest eigenvalue
// of its (traceless) symmetric part, sqrt(a^2 + ((b + d) / 2)^2).
double logNormOfJacobian(const Point2& x)
{
  const double a = pi * std::sin(2 * pi * x.x()) * std::sin(2 * pi * x.y());
  const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y());
  const double b = 2 * pi * sx * sx * std::cos(2 * pi * x.y());
  const double d = -2 * pi * std::cos(2 * pi * x.x()) * sy * sy;
  return std::sqrt(a * a + 0.25 * (b + d) * (b + d));
}

// The series of the vortex with `intervals` steps over [0, 1] on the straight quadratic
// triangles of 16 x 16 squares, followed by RK4 (dt = 1/256) from 8 points of the disc of
// radius 0.15 at (0.5, 0.75), against the formula flow. Returns the largest distance of the
// two trajectories at t = 1 and at t = 0.5, and checks it against the bound:
//
// Derivation. Let x(t) follow the formula u and y(t) the series v, x(0) = y(0), e = |y - x|.
//   e' <= |v(y, t) - u(y, t)| + |u(y, t) - u(x, t)|
//      <= eps(t) + mu(t) e,
// with mu(t) the largest logarithmic norm of u's Jacobian on the segment [x, y] (Gronwall's
// inequality in its one-sided form, sharper than with the Lipschitz constant: the
// stretching of this flow is what it is), and eps(t) the interpolation error:
//   v(y, t) = (1 - s) I g(y) c(t_k) + s I g(y) c(t_k+1) = cbar(t) I g(y),
// cbar the piecewise linear interpolant of c at the steps, I g the quadratic interpolant in
// space, so
//   v - u = cbar (I g - g) + (cbar - c) g,  eps(t) <= |cbar(t)| eps_g + |cbar(t) - c(t)| |g(y)|,
// eps_g = max |I g - g| the space error (third order: <= (5/18) M3 d^3 from the Taylor
// remainder at the six nodes, Lebesgue constant 5/3, d = the triangles' diameter,
// M3 = (2 pi)^3 (1/2 + sqrt 2) bounding g's third directional derivatives; the bound takes
// the measured maximum over a 321 x 321 grid, doubled for the maxima between grid points,
// and checks it against that a-priori bound), and |cbar - c| <= dt^2 / 8 max |c''| the time
// error (taken exactly at the times sampled). Along the computed formula trajectory x_n,
// with R a radius that contains e (the bound itself, checked afterwards):
//   mu <= |c| (logNorm(x) + L_mu R),  |g(y)| <= |g(x)| + L_g R,
// L_mu = pi^2 sqrt 26 bounding the gradient of the log norm, L_g = pi sqrt 10 bounding
// |Dg|_F. The scalar E' = mu E + eps, E(0) = 0 bounds e; it is integrated over each RK4 step
// with the largest mu and eps of the step's start, middle and end. RK4's own error (dt^4,
// with a lower order where the series' field has kinks across cell edges) is added as twice
// the difference of each trajectory from the same trajectory at dt / 2.
bool testVortexSeries(int intervals, double& worst, double& worstHalf)
{
  bool ok = true;
  const int n = 16;
  const double T = 1.0;
  const std::string stem = "vortex" + std::to_string(intervals);
  writeSeries(stem, intervals, 0.0, T / intervals, true,
    [&](double t)
    {
      return quadraticGrid(n, n, identity, Cells::QuadraticTriangles,
        [t](const Point2& x) -> Point2 { return c(t) * g(x); });
    });
  std::string error;
  auto series = vtkBezmeshFlowSeries::FromFile(folder + "/" + stem + ".pvd", {}, "Velocity", error);
  const std::string p = "3.141592653589793";
  auto formula =
    vtkBezmeshFormulaField::Create("sin(" + p + "*x)^2*sin(2*" + p + "*y)*cos(" + p + "*t)",
      "-sin(2*" + p + "*x)*sin(" + p + "*y)^2*cos(" + p + "*t)", error);
  if (!check(series && formula, "vortex series and formula: " + error))
  {
    return false;
  }
  // The space error of the steps, measured on g itself (a steady one-step series of it).
  auto space = vtkBezmeshDataSetField::Create(
    quadraticGrid(n, n, identity, Cells::QuadraticTriangles, g), "Velocity", error);
  double measured = 0.0;
  for (int i = 0; i <= 320; ++i)
  {
    for (int j = 0; j <= 320; ++j)
    {
      const Point2 x(i / 320.0, j / 320.0);
      measured = std::max(measured, (space->velocity(x, 0.0) - g(x)).norm());
    }
  }
  const double diameter = std::sqrt(2.0) / n;
  const double M3 = std::pow(2 * pi, 3) * (0.5 + std::sqrt(2.0));
  const double aPriori = std::sqrt(2.0) * 5.0 / 18.0 * M3 * std::pow(diameter, 3); // two components
  ok &= check(measured <= aPriori, "the space error is within its a-priori bound");
  const double epsG = 2.0 * measured;
  const double seriesDt = T / intervals;
  auto cbar = [&](double t)
  {
    const int k = std::min(intervals - 1, static_cast<int>(std::floor(t / seriesDt)));
    const double s = (t - k * seriesDt) / seriesDt;
    return (1 - s) * c(k * seriesDt) + s * c((k + 1) * seriesDt);
  };
  const double Lmu = pi * pi * std::sqrt(26.0);
  const double Lg = pi * std::sqrt(10.0);

  const int steps = 256;
  const double dt = T / steps;
  // The RK4 trajectory from x in steps of dt / substeps, at every multiple of dt; it ends
  // early when a step fails.
  auto follow =
    [&](const bezmesh::VelocityField& field, Point2 x, int substeps, std::vector<Point2>* path)
  {
    for (int m = 0; m < steps * substeps; ++m)
    {
      if (m % substeps == 0)
      {
        path->push_back(x);
      }
      const bezmesh::PointAdvance r = bezmesh::rk4Step(field, x, m * dt / substeps, dt / substeps);
      if (!r.status.isOk())
      {
        return;
      }
      x = r.position;
    }
    path->push_back(x);
  };
  double worstRatio = 0.0, boundHalf = 0.0;
  worst = 0.0;
  worstHalf = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    const Point2 start(0.5 + 0.15 * std::cos(k * pi / 4), 0.75 + 0.15 * std::sin(k * pi / 4));
    std::vector<Point2> path, seriesPath, pathHalf, seriesHalf;
    follow(*formula, start, 1, &path);
    follow(*series, start, 1, &seriesPath);
    follow(*formula, start, 2, &pathHalf);
    follow(*series, start, 2, &seriesHalf);
    if (!check(seriesPath.size() == steps + 1u && std::isfinite(seriesPath.back().x()),
          stem + ": the trajectories stay in the series' domain"))
    {
      return false;
    }
    // E' = mu E + eps over the RK4 steps, with R = 0.05 (checked below).
    const double R = 0.05;
    double E = 0.0;
    for (int m = 0; m < steps; ++m)
    {
      double mu = 0.0, eps = 0.0;
      for (int stage = 0; stage < 3; ++stage)
      {
        const double t = (m + 0.5 * stage) * dt;
        const Point2 at = stage == 0 ? path[m]
          : stage == 2               ? path[m + 1]
                                     : Point2(0.5 * (path[m] + path[m + 1]));
        mu = std::max(mu, std::abs(c(t)) * (logNormOfJacobian(at) + Lmu * R));
        eps = std::max(
          eps, std::abs(cbar(t)) * epsG + std::abs(cbar(t) - c(t)) * (g(at).norm() + Lg * R));
      }
      // The exact solution of E' = mu E + eps over dt, mu and eps constant.
      E = E * std::exp(mu * dt) + eps * (mu > 0 ? std::expm1(mu * dt) / mu : dt);
      const double rk4 = 2.0 *
        ((pathHalf[m + 1] - path[m + 1]).norm() + (seriesHalf[m + 1] - seriesPath[m + 1]).norm());
      const double bound = E + rk4;
      const double difference = (seriesPath[m + 1] - path[m + 1]).norm();
      ok &= check(bound < R, "the radius R contains the bound");
      ok &= check(difference <= bound,
        stem + ": trajectory " + std::to_string(k) + " at t = " + std::to_string((m + 1) * dt) +
          " within the bound, " + std::to_string(difference) + " <= " + std::to_string(bound));
      worst = std::max(worst, difference);
      worstRatio = std::max(worstRatio, difference / bound);
      if (m + 1 == steps / 2)
      {
        worstHalf = std::max(worstHalf, difference);
        boundHalf = std::max(boundHalf, bound);
      }
    }
  }
  std::cout << stem << ": " << intervals + 1 << " steps (dt " << seriesDt << ") on 2 x " << n
            << "^2 quadratic triangles: space error " << measured << " (a-priori bound " << aPriori
            << "); trajectories' largest difference from the formula flow's " << worst
            << ", at t = 0.5 " << worstHalf << " (bound " << boundHalf
            << "); largest difference / bound " << worstRatio << "\n";
  return ok;
}

// Several threads sampling one series at once get the values one thread gets, bit for bit;
// sampleBatch gives the values sample gives.
bool testThreads()
{
  std::string error;
  auto series = vtkBezmeshFlowSeries::FromFile(folder + "/linear.pvd", {}, "", error);
  if (!check(series != nullptr, "linear series: " + error))
  {
    return false;
  }
  std::vector<Point2> points;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-0.05, 1.05);
  for (int k = 0; k < 4000; ++k)
  {
    points.emplace_back(unit(random), unit(random));
  }
  const double t = 0.6;
  std::vector<bezmesh::FieldSample> serial(points.size()), batch(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    serial[i] = series->sample(points[i], t);
  }
  series->sampleBatch(points.data(), points.size(), t, batch.data());
  std::vector<std::vector<bezmesh::FieldSample>> threaded(
    4, std::vector<bezmesh::FieldSample>(points.size()));
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
  {
    threads.emplace_back(
      [&, k]()
      {
        for (int round = 0; round < 3; ++round)
        {
          for (std::size_t i = 0; i < points.size(); ++i)
          {
            threaded[k][i] = series->sample(points[(i + 1000 * k) % points.size()], t);
          }
        }
      });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  bool same = true;
  int outside = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    outside += serial[i].status != bezmesh::SampleStatus::Ok;
    auto equal = [](const bezmesh::FieldSample& a, const bezmesh::FieldSample& b)
    {
      return a.status == b.status &&
        (a.status != bezmesh::SampleStatus::Ok || a.velocity == b.velocity);
    };
    same = same && equal(serial[i], batch[i]);
    for (int k = 0; k < 4; ++k)
    {
      same = same && equal(serial[(i + 1000 * k) % points.size()], threaded[k][i]);
    }
  }
  bool ok = check(same, "threads and batches sample as one thread does");
  ok &= check(outside > 0 && outside < 1000, "some points outside the square");
  return ok;
}
} // namespace

int TestBezmeshFlowSeries(int, char*[])
{
  ::mkdir(folder.c_str(), 0777);
  bool ok = testQuadraticCells();
  ok &= testLinearInTimeSeries();
  ok &= testRefusals();
  ok &= testThreads();
  double coarse = 0.0, coarseHalf = 0.0, fine = 0.0, fineHalf = 0.0;
  ok &= testVortexSeries(16, coarse, coarseHalf);
  ok &= testVortexSeries(32, fine, fineHalf);
  // Halving the series' dt divides the time error by about 4; the space error stays.
  std::cout << "vortex: largest trajectory difference with dt 1/16 over that with 1/32: "
            << coarse / fine << "\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// SPDX-License-Identifier: BSD-3-Clause
// vtkBSplineBoundarySource: each shape's loops and points, the knot encoding, exact
// polydata -> Boundary -> polydata, pieces of a grid of cells, and bad settings.
#include "vtkBSplineBoundarySource.h"
#include "vtkBezmeshConversion.h"

#include "Geometry/BoundaryFile.h"
#include "Geometry/Shapes.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

namespace
{
bool check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

std::string sourceDir()
{
  std::string file = __FILE__;
  return file.substr(0, file.rfind("/Testing/Cxx/"));
}

std::set<vtkIdType> loopIds(vtkPolyData* pd)
{
  std::set<vtkIdType> ids;
  vtkDataArray* a = pd->GetCellData()->GetArray("LoopId");
  for (vtkIdType c = 0; a && c < pd->GetNumberOfCells(); ++c)
  {
    ids.insert(static_cast<vtkIdType>(a->GetTuple1(c)));
  }
  return ids;
}

bool sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Points, cells and the five arrays identical bit for bit.
bool identicalPolyData(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3];
    double q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      if (!sameBits(p[k], q[k]))
      {
        return false;
      }
    }
    if (!sameBits(a->GetPointData()->GetArray("Knot")->GetTuple1(i),
          b->GetPointData()->GetArray("Knot")->GetTuple1(i)))
    {
      return false;
    }
  }
  vtkNew<vtkIdList> ia;
  vtkNew<vtkIdList> ib;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, ia);
    b->GetCellPoints(c, ib);
    if (ia->GetNumberOfIds() != ib->GetNumberOfIds())
    {
      return false;
    }
    for (vtkIdType k = 0; k < ia->GetNumberOfIds(); ++k)
    {
      if (ia->GetId(k) != ib->GetId(k))
      {
        return false;
      }
    }
    for (const char* name : { "LoopId", "CurveId", "Closed", "EndKnot" })
    {
      if (!sameBits(a->GetCellData()->GetArray(name)->GetTuple1(c),
            b->GetCellData()->GetArray(name)->GetTuple1(c)))
      {
        return false;
      }
    }
  }
  return true;
}

bool identicalBoundaries(const bezmesh::Boundary& a, const bezmesh::Boundary& b)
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
      const auto& x = a[l].curves[c];
      const auto& y = b[l].curves[c];
      if (x.isClosed() != y.isClosed() || x.deBoorPoints() != y.deBoorPoints() ||
        x.knots() != y.knots())
      {
        return false;
      }
    }
  }
  return true;
}

struct Observed
{
  vtkNew<vtkTest::ErrorObserver> source;
  vtkNew<vtkTest::ErrorObserver> executive;
  explicit Observed(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->source);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->executive);
  }
  void clear()
  {
    this->source->Clear();
    this->executive->Clear();
  }
};

// Runs a source expected to fail: an error naming `text`, and an empty output.
bool failsWith(vtkBSplineBoundarySource* source, Observed& observed, const std::string& text)
{
  observed.clear();
  source->Update();
  vtkPolyData* out = source->GetOutput();
  bool ok = check(observed.source->GetError(), "an error for " + text);
  ok &= check(observed.source->GetErrorMessage().find(text) != std::string::npos,
    "error mentions '" + text + "': " + observed.source->GetErrorMessage());
  ok &= check(out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0,
    "empty output after the error '" + text + "'");
  observed.clear();
  return ok;
}
}

int TestBSplineBoundarySource(int, char*[])
{
  bool ok = true;
  vtkNew<vtkBSplineBoundarySource> source;
  Observed observed(source);

  // Circle: one closed curve of N points; its polyline repeats the first id; knots 0..N.
  source->SetShapeToCircle();
  source->SetRadius(2.0);
  source->SetNumberOfControlPoints(16);
  source->Update();
  vtkPolyData* out = source->GetOutput();
  ok &= check(out->GetNumberOfPoints() == 16, "circle: 16 points");
  ok &= check(out->GetNumberOfCells() == 1 && out->GetNumberOfLines() == 1, "circle: one line");
  ok &= check(out->GetCell(0)->GetNumberOfPoints() == 17, "circle: closed polyline of 17 ids");
  ok &= check(out->GetCell(0)->GetPointId(16) == out->GetCell(0)->GetPointId(0),
    "circle: polyline ends at its first point");
  ok &= check(out->GetCellData()->GetArray("Closed")->GetTuple1(0) == 1, "circle: Closed = 1");
  ok &= check(out->GetPointData()->GetArray("Knot")->GetTuple1(5) == 5.0, "circle: knot 5");
  ok &= check(out->GetCellData()->GetArray("EndKnot")->GetTuple1(0) == 16.0, "circle: end knot");
  double p[3];
  out->GetPoint(0, p);
  // De Boor point 0 lies on the x axis at rho = 4 R / (1 + cos(pi / 16))^2.
  const double c = std::cos(3.14159265358979323846 / 16);
  ok &= check(std::abs(p[0] - 8.0 / ((1 + c) * (1 + c))) < 1e-14 && p[1] == 0 && p[2] == 0,
    "circle: first de Boor point");

  source->SetShapeToEllipse();
  source->SetNumberOfControlPoints(10);
  source->Update();
  ok &= check(out->GetNumberOfPoints() == 10 && out->GetNumberOfCells() == 1, "ellipse: 10 points");

  source->SetShapeToRedBloodCell();
  source->SetNumberOfControlPoints(24);
  source->Update();
  ok &= check(out->GetNumberOfPoints() == 24 && out->GetNumberOfCells() == 1, "cell: 24 points");
  // EqualErrorKnots: the kernel's equal-error fit, point for point.
  source->SetNumberOfControlPoints(18);
  source->EqualErrorKnotsOn();
  source->Update();
  {
    bezmesh::RedBloodCellOptions options;
    options.controlPoints = 18;
    options.knots = bezmesh::RedBloodCellKnots::EqualError;
    const bezmesh::QuadraticBSpline fit = *bezmesh::redBloodCell(options).spline;
    bool same = out->GetNumberOfPoints() == 18;
    for (int i = 0; same && i < 18; ++i)
    {
      double q[3];
      out->GetPoint(i, q);
      same = q[0] == fit.deBoorPoint(i).x() && q[1] == fit.deBoorPoint(i).y();
    }
    ok &= check(same, "cell: equal-error knots give the kernel's fit");
    bezmesh::RedBloodCellOptions uniform;
    uniform.controlPoints = 18;
    double q[3];
    out->GetPoint(1, q);
    ok &= check(q[0] != bezmesh::redBloodCell(uniform).spline->deBoorPoint(1).x(),
      "cell: equal-error knots differ from uniform ones");
  }
  source->EqualErrorKnotsOff();

  // Rectangle: 4 open curves of k + 2 points, numbered 0..3 in loop 0.
  source->SetShapeToRectangle();
  source->SetRectangleSize(6.0, 2.0);
  source->SetPiecesPerSide(3, 2);
  source->SetCenter(1.0, -1.0);
  source->Update();
  ok &= check(out->GetNumberOfCells() == 4, "rectangle: 4 curves");
  ok &= check(out->GetNumberOfPoints() == 5 + 4 + 5 + 4, "rectangle: 18 de Boor points");
  ok &= check(out->GetCell(0)->GetNumberOfPoints() == 5, "rectangle: open polyline of 5");
  ok &= check(out->GetCellData()->GetArray("CurveId")->GetTuple1(3) == 3, "rectangle: CurveId");
  ok &= check(out->GetCellData()->GetArray("Closed")->GetTuple1(2) == 0, "rectangle: open");
  out->GetPoint(0, p);
  ok &= check(p[0] == -2.0 && p[1] == -2.0, "rectangle: lower-left corner at Center - size/2");
  source->SetCenter(0.0, 0.0);

  // File: the channel with two cells (3 loops, 4 + 1 + 1 curves), bit-exact.
  const std::string channel = sourceDir() + "/Data/Boundaries/channel-with-cells.bnd";
  source->SetShapeToFile();
  source->SetFileName(channel.c_str());
  source->Update();
  ok &= check(!observed.source->GetError(), "file: no error");
  ok &= check(loopIds(out).size() == 3 && out->GetNumberOfCells() == 6, "file: 3 loops, 6 curves");
  const bezmesh::BoundaryReadResult read = bezmesh::readBoundaryFile(channel);
  ok &= check(read.status.isOk(), "file: kernel reads it");

  // Round trip polydata -> Boundary -> polydata, exact.
  bezmesh::Boundary boundary;
  std::string error;
  std::vector<vtkIdType> ids;
  ok &= check(vtkBezmeshConversion::BoundaryFromPolyData(out, boundary, error, &ids),
    "polydata to boundary: " + error);
  ok &= check(identicalBoundaries(boundary, read.boundary), "polydata holds the file exactly");
  ok &= check(ids == std::vector<vtkIdType>({ 0, 1, 2 }), "loop ids");
  auto again = vtkBezmeshConversion::PolyDataFromBoundary(boundary, ids);
  ok &= check(identicalPolyData(out, again), "polydata -> boundary -> polydata is exact");

  // FittedPoints: 60 samples of a circle of radius 3 fitted with 12 points.
  vtkNew<vtkPoints> outline;
  for (int k = 0; k < 60; ++k)
  {
    const double t = 2 * 3.14159265358979323846 * k / 60;
    outline->InsertNextPoint(3 * std::cos(t), 3 * std::sin(t), 0.0);
  }
  source->SetShapeToFittedPoints();
  source->SetOutlinePoints(outline);
  source->SetNumberOfControlPoints(12);
  source->Update();
  ok &= check(out->GetNumberOfPoints() == 12 && out->GetNumberOfCells() == 1, "fitted: 12 points");
  // Editing the points in place re-executes the source (its MTime follows theirs; as
  // usual in VTK, SetPoint does not mark the points modified, the editor does).
  outline->SetPoint(0, 3.05, 0.0, 0.0);
  outline->Modified();
  const vtkMTimeType before = out->GetMTime();
  source->Update();
  ok &= check(out->GetMTime() > before, "fitted: re-executed after the points changed");

  // A 3 x 2 grid of cells split in two pieces: loops 0-2 and 3-5.
  vtkNew<vtkBSplineBoundarySource> grid;
  grid->SetShapeToRedBloodCell();
  grid->SetNumberOfCopies(3, 2);
  grid->SetCopySpacing(9.0, 6.0);
  grid->SetCopyRotation(10.0);
  grid->UpdatePiece(0, 2, 0);
  ok &= check(loopIds(grid->GetOutput()) == std::set<vtkIdType>({ 0, 1, 2 }), "piece 0: loops 0-2");
  ok &= check(grid->GetOutput()->GetNumberOfPoints() == 3 * 24, "piece 0: 72 points");
  grid->UpdatePiece(1, 2, 0);
  ok &= check(loopIds(grid->GetOutput()) == std::set<vtkIdType>({ 3, 4, 5 }), "piece 1: loops 3-5");
  grid->UpdatePiece(0, 1, 0);
  ok &= check(loopIds(grid->GetOutput()).size() == 6, "one piece: all 6 loops");
  // Piece 4 of 8 of 6 loops: floor(6*4/8) = 3 to floor(6*5/8) = 3, empty; piece 7: 5.
  grid->UpdatePiece(4, 8, 0);
  ok &= check(grid->GetOutput()->GetNumberOfCells() == 0, "piece 4 of 8 is empty");
  grid->UpdatePiece(7, 8, 0);
  ok &= check(loopIds(grid->GetOutput()) == std::set<vtkIdType>({ 5 }), "piece 7 of 8: loop 5");

  // Bad input: an error naming the problem and an empty output.
  source->SetShapeToFile();
  source->SetFileName("/nonexistent/bezmesh/none.bnd");
  ok &= failsWith(source, observed, "cannot open '/nonexistent/bezmesh/none.bnd'");
  const std::string malformed = "TestBSplineBoundarySource-malformed.bnd";
  {
    std::ofstream f(malformed);
    f << "bezmesh-boundary 1\nloop 1\ncurve closed 3\n0 0\n1 0\n0 1\nknots 0 1 1 2\n";
  }
  source->SetFileName(malformed.c_str());
  ok &= failsWith(source, observed, "line 7: knots must increase strictly");
  std::remove(malformed.c_str());
  source->SetFileName(nullptr);
  ok &= failsWith(source, observed, "FileName is not set");

  source->SetShapeToCircle();
  source->SetRadius(-1.0);
  ok &= failsWith(source, observed, "radius must be finite and > 0");
  source->SetRadius(1.0);
  source->SetScale(0.0);
  ok &= failsWith(source, observed, "scale must be finite and > 0");
  source->SetScale(1.0);
  source->SetNumberOfCopies(2, 1);
  source->SetCopySpacing(1.5, 0.0);
  ok &= failsWith(source, observed, "invalid boundary: checkBoundary: loop 0 and loop 1 cross");
  source->SetNumberOfCopies(0, 1);
  ok &= failsWith(source, observed, "columns and rows must be >= 1");
  source->SetNumberOfCopies(1, 1);
  source->SetShapeToRectangle();
  source->SetPiecesPerSide(0, 1);
  ok &= failsWith(source, observed, "each side needs at least one piece");
  source->SetShapeToFittedPoints();
  source->SetOutlinePoints(nullptr);
  ok &= failsWith(source, observed, "needs OutlinePoints");
  vtkNew<vtkPoints> few;
  few->InsertNextPoint(0, 0, 0);
  few->InsertNextPoint(1, 0, 0);
  few->InsertNextPoint(0, 1, 0);
  source->SetOutlinePoints(few);
  source->SetNumberOfControlPoints(5);
  ok &= failsWith(source, observed, "Shape FittedPoints");
  // And a good setting afterwards works again.
  source->SetShapeToCircle();
  source->Update();
  ok &= check(source->GetOutput()->GetNumberOfPoints() == 5, "recovers after errors");

  // Conversion refuses what is not such polydata.
  vtkNew<vtkPolyData> empty;
  ok &= check(!vtkBezmeshConversion::BoundaryFromPolyData(empty, boundary, error) &&
      error.find("missing") != std::string::npos && boundary.empty(),
    "conversion: missing arrays");
  auto broken = vtkBezmeshConversion::PolyDataFromBoundary(read.boundary);
  broken->GetPointData()->GetArray("Knot")->SetTuple1(1, -5.0);
  ok &= check(!vtkBezmeshConversion::BoundaryFromPolyData(broken, boundary, error) &&
      error.find("cell 0") != std::string::npos,
    "conversion: knots not increasing: " + error);

  std::ostringstream printed;
  source->Print(printed);
  for (const char* name : { "Shape: Circle", "Center", "Rotation", "Scale", "Radius", "SemiAxes",
         "NumberOfControlPoints", "RectangleSize", "PiecesPerSide", "NumberOfCopies",
         "CopySpacing", "CopyRotation", "FileName", "OutlinePoints: 3 points" })
  {
    ok &= check(printed.str().find(name) != std::string::npos, std::string("PrintSelf: ") + name);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

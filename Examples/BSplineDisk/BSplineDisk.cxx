// BSplineDisk: the smallest end-to-end use of Bezmesh, and the main job until the
// red-blood-cell experiment lands.
//
// 1. Sample an ellipse and fit a closed quadratic B-spline to the samples.
// 2. Mesh its inside with curved quadratic triangles: an outer ring whose boundary edges
//    are exactly the spline's Bezier pieces, an inner ring and a fan, interior edges straight.
// 3. Certify every element valid, measure quality, write a .vtu and a PNG picture.
//
// Usage: BSplineDisk [output-folder] [control-points]   (defaults: output, 16)
#include "vtkBezierMeshQuality.h"
#include "vtkBezmeshArrays.h"
#include "vtkBezmeshConversion.h"

#include "Geometry/BezierTriangle.h"
#include "Geometry/OutlineFit.h"
#include "Geometry/QuadraticBSpline.h"
#include "Predicates/TriangleValidity.h"

#include "RenderCurvedMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using bezmesh::Point2;
using bezmesh::QuadraticTriangle;

constexpr double SemiAxisX = 2.0;
constexpr double SemiAxisY = 1.0;
constexpr int OutlineSamples = 400;
// The inner ring sits at this fraction of the way from the centre to the boundary.
constexpr double InnerRingScale = 0.55;

bezmesh::PointList sampleEllipse(int count)
{
  bezmesh::PointList points;
  for (int i = 0; i < count; ++i)
  {
    const double t = 2 * M_PI * i / count;
    points.emplace_back(SemiAxisX * std::cos(t), SemiAxisY * std::sin(t));
  }
  return points;
}

Point2 midpoint(const Point2& a, const Point2& b)
{
  return 0.5 * (a + b);
}

// A straight-sided quadratic triangle: control points at the edge midpoints.
QuadraticTriangle straightTriangle(const Point2& a, const Point2& b, const Point2& c)
{
  return { a, b, c, midpoint(a, b), midpoint(b, c), midpoint(c, a) };
}

// Outer ring, inner ring and fan around the centroid of the knot points. Each boundary
// edge is piece i of the spline: corners q_i, q_{i+1} and control point d_i.
std::vector<QuadraticTriangle> meshInside(const bezmesh::QuadraticBSpline& loop)
{
  const bezmesh::PointList q = loop.knotPoints();
  const int n = static_cast<int>(q.size());
  Point2 centre = Point2::Zero();
  for (const Point2& p : q)
  {
    centre += p / n;
  }
  bezmesh::PointList inner;
  for (const Point2& p : q)
  {
    inner.push_back(centre + InnerRingScale * (p - centre));
  }

  std::vector<QuadraticTriangle> triangles;
  for (int i = 0; i < n; ++i)
  {
    const int j = (i + 1) % n;
    const Point2& d = loop.deBoorPoint(loop.middlePointIndex(i));
    triangles.push_back({ q[i], q[j], inner[i], d, midpoint(q[j], inner[i]), midpoint(inner[i], q[i]) });
    triangles.push_back(straightTriangle(q[j], inner[j], inner[i]));
    triangles.push_back(straightTriangle(centre, inner[i], inner[j]));
  }
  return triangles;
}

vtkNew<vtkPolyData> controlPolygon(const bezmesh::QuadraticBSpline& loop)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  const int n = loop.deBoorPointCount();
  cells->InsertNextCell(n + 1);
  for (int i = 0; i <= n; ++i)
  {
    const Point2& d = loop.deBoorPoint(i % n);
    if (i < n)
    {
      points->InsertNextPoint(d.x(), d.y(), 0.0);
    }
    cells->InsertCellPoint(i % n);
  }
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < n; ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  vtkNew<vtkPolyData> polygon;
  polygon->SetPoints(points);
  polygon->SetLines(cells);
  polygon->SetVerts(vertices);
  return polygon;
}

double rangeOf(vtkUnstructuredGrid* grid, const char* name, int end)
{
  return grid->GetCellData()->GetArray(name)->GetRange(0)[end];
}
}

int main(int argc, char* argv[])
{
  const std::filesystem::path out = argc > 1 ? argv[1] : "output";
  const int controlPoints = argc > 2 ? std::atoi(argv[2]) : 16;
  if (controlPoints < 3)
  {
    std::cerr << "BSplineDisk: need at least 3 control points, got '" << (argc > 2 ? argv[2] : "")
              << "'\n";
    return EXIT_FAILURE;
  }
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(out);

  bezmesh::OutlineFitResult fit;
  try
  {
    fit = bezmesh::fitClosedOutline(sampleEllipse(OutlineSamples), controlPoints);
  }
  catch (const bezmesh::InputError& e)
  {
    std::cerr << "BSplineDisk: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  if (!fit.status.isOk())
  {
    std::cerr << "BSplineDisk: the outline fit failed: " << fit.status.message() << "\n";
    return EXIT_FAILURE;
  }
  const bezmesh::QuadraticBSpline& loop = *fit.spline;
  std::cout << std::setprecision(6);
  std::cout << "Fitted a closed quadratic B-spline with " << loop.deBoorPointCount()
            << " control points to " << OutlineSamples << " samples of the ellipse x^2/"
            << SemiAxisX * SemiAxisX << " + y^2 = 1: max fit error " << fit.maxError
            << ", rms " << fit.rmsError << "\n";

  const std::vector<QuadraticTriangle> triangles = meshInside(loop);
  double meshArea = 0.0;
  int valid = 0;
  for (const QuadraticTriangle& t : triangles)
  {
    meshArea += bezmesh::signedArea(t);
    valid += bezmesh::certifyValidity(t).validity == bezmesh::Validity::Valid;
  }
  std::cout << "Meshed the inside with " << triangles.size() << " curved quadratic triangles ("
            << loop.pieceCount() << " boundary edges, each one B-spline piece); " << valid
            << " of " << triangles.size() << " certified valid\n";
  std::cout << "Area: mesh " << std::setprecision(12) << meshArea << ", B-spline "
            << loop.signedArea() << ", ellipse pi*a*b " << M_PI * SemiAxisX * SemiAxisY
            << std::setprecision(6) << "\n";

  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkBezmeshConversion::GridFromTriangles(triangles);
  vtkNew<vtkBezierMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  vtkUnstructuredGrid* measured = quality->GetOutput();
  std::cout << "Quality: certified min det J " << rangeOf(measured, vtkBezmeshArrays::MinJacobian, 0)
            << ", det J / 2A in [" << rangeOf(measured, vtkBezmeshArrays::MinJacobianRatio, 0)
            << ", " << rangeOf(measured, vtkBezmeshArrays::MaxJacobianRatio, 1)
            << "], min logical angle " << rangeOf(measured, vtkBezmeshArrays::MinAngleDegrees, 0)
            << " deg, " << measured->GetNumberOfPoints() << " points\n";

  const std::string vtu = (out / "bspline-disk.vtu").string();
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(vtu.c_str());
  writer->SetInputData(measured);
  if (writer->Write() == 0)
  {
    std::cerr << "BSplineDisk: could not write " << vtu << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << vtu << "\n";

  const std::string png = (out / "bspline-disk.png").string();
  bezmesh_examples::PictureOptions picture;
  picture.colorArray = vtkBezmeshArrays::MinJacobianRatio;
  picture.title = "BSplineDisk: " + std::to_string(triangles.size()) +
    " curved triangles, B-spline control polygon in red";
  vtkNew<vtkPolyData> polygon = controlPolygon(loop);
  bezmesh_examples::Overlay overlay;
  overlay.lines = polygon;
  overlay.pointSize = 8.0;
  if (!bezmesh_examples::writeMeshPicture(measured, { overlay }, picture, png))
  {
    return EXIT_FAILURE;
  }
  std::cout << "Wrote " << png << "\n";

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Done in " << seconds << " s\n";
  return valid == static_cast<int>(triangles.size()) ? EXIT_SUCCESS : EXIT_FAILURE;
}

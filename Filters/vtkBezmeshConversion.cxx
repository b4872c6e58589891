// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshConversion.h"

#include "vtkBezmeshArrays.h"

#include "Operations/FieldTransfer.h"
#include "Predicates/ExactPredicates.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>

namespace
{
template <typename ArrayT>
vtkSmartPointer<ArrayT> newArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

template <typename ArrayT>
ArrayT* arrayOf(vtkFieldData* data, const char* name, int components)
{
  ArrayT* array = ArrayT::SafeDownCast(data->GetAbstractArray(name));
  return array && array->GetNumberOfComponents() == components ? array : nullptr;
}

// The mesh's vertices, where grid points are cell corners: grid point id -> vertex id.
std::map<vtkIdType, bezmesh::VertexId> cornerPoints(vtkUnstructuredGrid* grid)
{
  std::map<vtkIdType, bezmesh::VertexId> vertices;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (int i = 0; i < 3; ++i)
    {
      vertices.emplace(ids->GetId(i), 0);
    }
  }
  bezmesh::VertexId next = 0;
  for (auto& entry : vertices)
  {
    entry.second = next++;
  }
  return vertices;
}

bezmesh::VertexBoundaryTag vertexTag(vtkIntArray* loops, vtkIntArray* curves,
  vtkDoubleArray* knots, vtkIdType point)
{
  bezmesh::VertexBoundaryTag tag;
  if (!loops || loops->GetValue(point) < 0 || !curves || !knots)
  {
    return tag;
  }
  tag.loop = loops->GetValue(point);
  tag.curve = curves->GetTypedComponent(point, 0);
  tag.endingCurve = curves->GetTypedComponent(point, 1);
  tag.parameter = knots->GetTypedComponent(point, 0);
  tag.endingParameter = knots->GetTypedComponent(point, 1);
  return tag;
}

// Vertices, triangles, control points, tags and object ids of a grid of quadratic triangles.
bezmesh::MeshInput MeshInputFromGrid(vtkUnstructuredGrid* grid,
  const std::map<vtkIdType, bezmesh::VertexId>& vertexOfPoint, vtkDoubleArray* controls,
  vtkIntArray* loops, vtkIntArray* curves, vtkDoubleArray* knots,
  vtkUnsignedCharArray* corners, vtkIntArray* objects)
{
  bezmesh::MeshInput input;
  for (const auto& entry : vertexOfPoint)
  {
    double x[3];
    grid->GetPoint(entry.first, x);
    input.vertices.emplace_back(x[0], x[1]);
    if (loops)
    {
      input.vertexBoundary.push_back(vertexTag(loops, curves, knots, entry.first));
    }
    if (corners)
    {
      input.corners.push_back(static_cast<char>(corners->GetValue(entry.first) != 0));
    }
  }

  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    std::array<bezmesh::VertexId, 3> triangle;
    for (int i = 0; i < 3; ++i)
    {
      triangle[i] = vertexOfPoint.at(ids->GetId(i));
    }
    // An inverted cell is named by its cell id (fromTriangles refuses it too, by triangle
    // number); NaN corners are left to fromTriangles.
    const bezmesh::Point2& a = input.vertices[triangle[0]];
    const bezmesh::Point2& b = input.vertices[triangle[1]];
    const bezmesh::Point2& d = input.vertices[triangle[2]];
    if (bezmesh::isFinite(a) && bezmesh::isFinite(b) && bezmesh::isFinite(d) &&
      bezmesh::orient2d(a, b, d) != bezmesh::Sign::Positive)
    {
      throw bezmesh::InputError("cell " + std::to_string(c) +
        " is inverted: its corners (points " + std::to_string(ids->GetId(0)) + ", " +
        std::to_string(ids->GetId(1)) + ", " + std::to_string(ids->GetId(2)) +
        ") are clockwise or collinear");
    }
    bezmesh::QuadraticTriangle controlPoints;
    if (controls)
    {
      for (int i = 3; i < 6; ++i)
      {
        double x[3];
        controls->GetTuple(ids->GetId(i), x);
        controlPoints[i] = bezmesh::Point2(x[0], x[1]);
      }
    }
    else
    {
      vtkBezmeshConversion::GetCellControlPoints(grid, c, controlPoints);
    }
    input.triangles.push_back(triangle);
    input.edgeControlPoints.push_back({ controlPoints[3], controlPoints[4], controlPoints[5] });
    if (objects)
    {
      input.objectIds.push_back(objects->GetValue(c));
    }
  }

  return input;
}
}

bool vtkBezmeshConversion::GetCellControlPoints(
  vtkUnstructuredGrid* grid, vtkIdType cellId, bezmesh::QuadraticTriangle& controlPoints)
{
  if (grid->GetCellType(cellId) != VTK_QUADRATIC_TRIANGLE)
  {
    return false;
  }
  vtkNew<vtkIdList> ids;
  grid->GetCellPoints(cellId, ids);
  bezmesh::QuadraticTriangle nodes;
  for (int i = 0; i < 6; ++i)
  {
    double x[3];
    grid->GetPoint(ids->GetId(i), x);
    nodes[i] = bezmesh::Point2(x[0], x[1]);
  }
  controlPoints = bezmesh::bezierFromLagrange(nodes);
  return true;
}

vtkSmartPointer<vtkUnstructuredGrid> vtkBezmeshConversion::GridFromTriangles(
  const std::vector<bezmesh::QuadraticTriangle>& controlPoints)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::map<std::pair<double, double>, vtkIdType> pointIds;
  auto idOf = [&](const bezmesh::Point2& p) {
    auto inserted = pointIds.emplace(std::make_pair(p.x(), p.y()), points->GetNumberOfPoints());
    if (inserted.second)
    {
      points->InsertNextPoint(p.x(), p.y(), 0.0);
    }
    return inserted.first->second;
  };

  grid->AllocateExact(static_cast<vtkIdType>(controlPoints.size()), 6);
  for (const auto& triangle : controlPoints)
  {
    const bezmesh::QuadraticTriangle nodes = bezmesh::lagrangeFromBezier(triangle);
    vtkIdType ids[6];
    for (int i = 0; i < 6; ++i)
    {
      ids[i] = idOf(nodes[i]);
    }
    grid->InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, ids);
  }
  grid->SetPoints(points);
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> vtkBezmeshConversion::GridFromMesh(const bezmesh::CurvedMesh& mesh)
{
  const std::vector<bezmesh::VertexId> vertexIds = mesh.vertexIds();
  const std::vector<bezmesh::EdgeId> edgeIds = mesh.edgeIds();
  const std::vector<bezmesh::TriangleId> triangleIds = mesh.triangleIds();
  const vtkIdType pointCount = static_cast<vtkIdType>(vertexIds.size() + edgeIds.size());

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  auto loops = newArray<vtkIntArray>(vtkBezmeshArrays::BoundaryLoopId, 1, pointCount);
  auto corners = newArray<vtkUnsignedCharArray>(vtkBezmeshArrays::CornerFlag, 1, pointCount);
  auto curves = newArray<vtkIntArray>(vtkBezmeshArrays::BoundaryCurveId, 2, pointCount);
  auto knots = newArray<vtkDoubleArray>(vtkBezmeshArrays::BoundaryKnot, 2, pointCount);
  auto controls = newArray<vtkDoubleArray>(vtkBezmeshArrays::BezierControlPoint, 3, pointCount);

  std::vector<vtkIdType> pointOfVertex(mesh.vertexIdEnd(), -1);
  vtkIdType next = 0;
  for (bezmesh::VertexId v : vertexIds)
  {
    const bezmesh::MeshVertex& record = mesh.vertex(v);
    const bezmesh::VertexBoundaryTag& tag = record.boundary;
    points->SetPoint(next, record.position.x(), record.position.y(), 0.0);
    controls->SetTuple3(next, record.position.x(), record.position.y(), 0.0);
    loops->SetValue(next, tag.loop);
    corners->SetValue(next, record.corner ? 1 : 0);
    curves->SetTypedComponent(next, 0, tag.curve);
    curves->SetTypedComponent(next, 1, tag.endingCurve);
    knots->SetTypedComponent(next, 0, tag.parameter);
    knots->SetTypedComponent(next, 1, tag.endingParameter);
    pointOfVertex[v] = next++;
  }
  std::vector<vtkIdType> pointOfEdge(mesh.edgeIdEnd(), -1);
  const double nan = std::nan("");
  for (bezmesh::EdgeId e : edgeIds)
  {
    const bezmesh::MeshEdge& record = mesh.edge(e);
    const bezmesh::Point2& a = mesh.position(record.vertices[0]);
    const bezmesh::Point2& b = mesh.position(record.vertices[1]);
    // The same symmetric formula as lagrangeFromBezier, so it matches the kernel's nodes.
    const bezmesh::Point2 node = 0.25 * (a + b) + 0.5 * record.controlPoint;
    points->SetPoint(next, node.x(), node.y(), 0.0);
    controls->SetTuple3(next, record.controlPoint.x(), record.controlPoint.y(), 0.0);
    loops->SetValue(next, -1);
    corners->SetValue(next, 0);
    curves->SetTypedComponent(next, 0, -1);
    curves->SetTypedComponent(next, 1, -1);
    knots->SetTypedComponent(next, 0, nan);
    knots->SetTypedComponent(next, 1, nan);
    pointOfEdge[e] = next++;
  }

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->AllocateExact(static_cast<vtkIdType>(triangleIds.size()), 6);
  auto objects = newArray<vtkIntArray>(vtkBezmeshArrays::ObjectId, 1, 0);
  for (bezmesh::TriangleId t : triangleIds)
  {
    const bezmesh::MeshTriangle& record = mesh.triangle(t);
    vtkIdType ids[6];
    for (int i = 0; i < 3; ++i)
    {
      ids[i] = pointOfVertex[record.v[i]];
      ids[3 + i] = pointOfEdge[record.e[i]];
    }
    grid->InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, ids);
    objects->InsertNextValue(record.objectId);
  }
  grid->GetCellData()->AddArray(objects);
  for (vtkAbstractArray* array : { static_cast<vtkAbstractArray*>(loops),
         static_cast<vtkAbstractArray*>(corners), static_cast<vtkAbstractArray*>(curves),
         static_cast<vtkAbstractArray*>(knots), static_cast<vtkAbstractArray*>(controls) })
  {
    grid->GetPointData()->AddArray(array);
  }
  return grid;
}

bool vtkBezmeshConversion::MeshFromGrid(
  vtkUnstructuredGrid* grid, bezmesh::CurvedMesh& mesh, std::string& error)
{
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    error = "the grid has no cells";
    return false;
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    if (grid->GetCellType(c) != VTK_QUADRATIC_TRIANGLE)
    {
      std::ostringstream message;
      message << "cell " << c << " is of VTK cell type " << grid->GetCellType(c)
              << ", not VTK_QUADRATIC_TRIANGLE (" << VTK_QUADRATIC_TRIANGLE << ")";
      error = message.str();
      return false;
    }
    // Every later read of a cell's points trusts its six ids.
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, count, ids);
    if (count != 6)
    {
      std::ostringstream message;
      message << "cell " << c << " has " << count << " points, not the 6 of a quadratic triangle";
      error = message.str();
      return false;
    }
    for (vtkIdType i = 0; i < count; ++i)
    {
      if (ids[i] < 0 || ids[i] >= grid->GetNumberOfPoints())
      {
        std::ostringstream message;
        message << "cell " << c << " refers to point " << ids[i] << ", not one of the grid's "
                << grid->GetNumberOfPoints() << " points";
        error = message.str();
        return false;
      }
    }
  }

  vtkPointData* pd = grid->GetPointData();
  auto* controls = arrayOf<vtkDoubleArray>(pd, vtkBezmeshArrays::BezierControlPoint, 3);
  auto* loops = arrayOf<vtkIntArray>(pd, vtkBezmeshArrays::BoundaryLoopId, 1);
  auto* curves = arrayOf<vtkIntArray>(pd, vtkBezmeshArrays::BoundaryCurveId, 2);
  auto* knots = arrayOf<vtkDoubleArray>(pd, vtkBezmeshArrays::BoundaryKnot, 2);
  auto* corners = arrayOf<vtkUnsignedCharArray>(pd, vtkBezmeshArrays::CornerFlag, 1);
  auto* objects = arrayOf<vtkIntArray>(grid->GetCellData(), vtkBezmeshArrays::ObjectId, 1);

  const std::map<vtkIdType, bezmesh::VertexId> vertexOfPoint = cornerPoints(grid);
  try
  {
    mesh = bezmesh::CurvedMesh::fromTriangles(
      MeshInputFromGrid(grid, vertexOfPoint, controls, loops, curves, knots, corners, objects));
  }
  catch (const bezmesh::InputError& e)
  {
    error = e.what();
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// B-spline loops <-> vtkPolyData (encoding in the header).
namespace
{
const char* const LoopIdName = "LoopId";
const char* const CurveIdName = "CurveId";
const char* const ClosedName = "Closed";
const char* const EndKnotName = "EndKnot";
const char* const KnotName = "Knot";
}

vtkSmartPointer<vtkPolyData> vtkBezmeshConversion::PolyDataFromBoundary(
  const bezmesh::Boundary& boundary, const std::vector<vtkIdType>& loopIds)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> knot;
  knot->SetName(KnotName);
  vtkNew<vtkIdTypeArray> loopId;
  loopId->SetName(LoopIdName);
  vtkNew<vtkIdTypeArray> curveId;
  curveId->SetName(CurveIdName);
  vtkNew<vtkUnsignedCharArray> closed;
  closed->SetName(ClosedName);
  vtkNew<vtkDoubleArray> endKnot;
  endKnot->SetName(EndKnotName);
  for (std::size_t l = 0; l < boundary.size(); ++l)
  {
    const vtkIdType id = loopIds.empty() ? static_cast<vtkIdType>(l) : loopIds[l];
    for (std::size_t c = 0; c < boundary[l].curves.size(); ++c)
    {
      const bezmesh::QuadraticBSpline& curve = boundary[l].curves[c];
      const int n = curve.deBoorPointCount();
      const vtkIdType first = points->GetNumberOfPoints();
      std::vector<vtkIdType> ids;
      for (int i = 0; i < n; ++i)
      {
        ids.push_back(points->InsertNextPoint(curve.deBoorPoint(i).x(), curve.deBoorPoint(i).y(), 0.0));
        knot->InsertNextValue(curve.knot(std::min(i, curve.pieceCount())));
      }
      if (curve.isClosed())
      {
        ids.push_back(first);
      }
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      loopId->InsertNextValue(id);
      curveId->InsertNextValue(static_cast<vtkIdType>(c));
      closed->InsertNextValue(curve.isClosed() ? 1 : 0);
      endKnot->InsertNextValue(curve.lastParameter());
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(knot);
  output->GetCellData()->AddArray(loopId);
  output->GetCellData()->AddArray(curveId);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->AddArray(endKnot);
  return output;
}

bool vtkBezmeshConversion::BoundaryFromPolyData(vtkPolyData* input, bezmesh::Boundary& boundary,
  std::string& error, std::vector<vtkIdType>* loopIds)
{
  boundary.clear();
  if (loopIds)
  {
    loopIds->clear();
  }
  auto fail = [&](const std::string& message) {
    error = "BoundaryFromPolyData: " + message;
    boundary.clear();
    if (loopIds)
    {
      loopIds->clear();
    }
    return false;
  };
  if (!input)
  {
    return fail("no input");
  }
  if (input->GetNumberOfVerts() + input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0)
  {
    return fail("only line cells (one polyline per curve) are allowed");
  }
  vtkDataArray* knot = input->GetPointData()->GetArray(KnotName);
  vtkDataArray* loopId = input->GetCellData()->GetArray(LoopIdName);
  vtkDataArray* curveId = input->GetCellData()->GetArray(CurveIdName);
  vtkDataArray* closed = input->GetCellData()->GetArray(ClosedName);
  vtkDataArray* endKnot = input->GetCellData()->GetArray(EndKnotName);
  if (!knot || !loopId || !curveId || !closed || !endKnot)
  {
    return fail("missing one of the arrays Knot (point data), LoopId, CurveId, Closed, "
                "EndKnot (cell data)");
  }
  std::map<vtkIdType, std::map<vtkIdType, bezmesh::QuadraticBSpline>> loops;
  vtkNew<vtkIdList> ids;
  const vtkIdType cells = input->GetNumberOfCells();
  for (vtkIdType cell = 0; cell < cells; ++cell)
  {
    input->GetCellPoints(cell, ids);
    const bool isClosed = closed->GetTuple1(cell) != 0.0;
    vtkIdType n = ids->GetNumberOfIds();
    const std::string name = "cell " + std::to_string(cell);
    if (isClosed)
    {
      if (n < 2 || ids->GetId(0) != ids->GetId(n - 1))
      {
        return fail(name + ": a closed curve's polyline must end at its first point");
      }
      --n;
    }
    bezmesh::PointList points;
    std::vector<double> knots;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      input->GetPoint(ids->GetId(i), x);
      points.emplace_back(x[0], x[1]);
      if (isClosed || i < n - 1)
      {
        knots.push_back(knot->GetTuple1(ids->GetId(i)));
      }
    }
    if (isClosed)
    {
      knots.push_back(endKnot->GetTuple1(cell));
    }
    const vtkIdType loop = static_cast<vtkIdType>(loopId->GetTuple1(cell));
    const vtkIdType curve = static_cast<vtkIdType>(curveId->GetTuple1(cell));
    try
    {
      bezmesh::QuadraticBSpline spline(std::move(points), std::move(knots), isClosed);
      if (!loops[loop].emplace(curve, std::move(spline)).second)
      {
        return fail(name + ": loop " + std::to_string(loop) + " has curve " +
          std::to_string(curve) + " twice");
      }
    }
    catch (const bezmesh::InputError& e)
    {
      return fail(name + ": " + e.what());
    }
  }
  for (auto& [id, curves] : loops)
  {
    bezmesh::BoundaryLoop loop;
    for (auto& [index, curve] : curves)
    {
      if (index != static_cast<vtkIdType>(loop.curves.size()))
      {
        return fail("loop " + std::to_string(id) + ": curve ids must be 0.." +
          std::to_string(curves.size() - 1));
      }
      loop.curves.push_back(std::move(curve));
    }
    boundary.push_back(std::move(loop));
    if (loopIds)
    {
      loopIds->push_back(id);
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Point fields <-> NodeFields.
namespace
{
bool isBezmeshPointArray(const char* name)
{
  for (const char* bezmeshName : { vtkBezmeshArrays::BoundaryLoopId, vtkBezmeshArrays::CornerFlag,
         vtkBezmeshArrays::BoundaryCurveId, vtkBezmeshArrays::BoundaryKnot,
         vtkBezmeshArrays::BezierControlPoint, vtkBezmeshArrays::BoundaryRefitResidual })
  {
    if (std::string(name) == bezmeshName)
    {
      return true;
    }
  }
  return false;
}
}

bool vtkBezmeshConversion::MeshFromGrid(vtkUnstructuredGrid* grid, bezmesh::CurvedMesh& mesh,
  bezmesh::NodeFields& fields, std::string& error)
{
  bezmesh::CurvedMesh converted;
  if (!MeshFromGrid(grid, converted, error))
  {
    return false;
  }
  // fromTriangles numbers the vertices as MeshInputFromGrid lists them.
  const std::map<vtkIdType, bezmesh::VertexId> vertexOfPoint = cornerPoints(grid);
  bezmesh::NodeFields read;
  vtkPointData* pd = grid->GetPointData();
  vtkNew<vtkIdList> ids;
  try
  {
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      auto* array = vtkDoubleArray::SafeDownCast(pd->GetAbstractArray(a));
      if (!array || !array->GetName() || isBezmeshPointArray(array->GetName()))
      {
        continue;
      }
      const int components = array->GetNumberOfComponents();
      const int field = read.addField(array->GetName(), components);
      for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        grid->GetCellPoints(c, ids);
        bezmesh::VertexId v[3];
        for (int i = 0; i < 3; ++i)
        {
          v[i] = vertexOfPoint.at(ids->GetId(i));
          std::copy_n(array->GetPointer(ids->GetId(i) * components), components,
            read.vertexValues(field, v[i]));
        }
        for (int i = 0; i < 3; ++i)
        {
          const bezmesh::EdgeId e = converted.edgeBetween(v[i], v[(i + 1) % 3]);
          std::copy_n(array->GetPointer(ids->GetId(3 + i) * components), components,
            read.edgeValues(field, e));
        }
      }
    }
  }
  catch (const bezmesh::InputError& e)
  {
    error = std::string("point fields: ") + e.what();
    return false;
  }
  mesh = std::move(converted);
  fields = std::move(read);
  return true;
}

vtkSmartPointer<vtkUnstructuredGrid> vtkBezmeshConversion::GridFromMesh(
  const bezmesh::CurvedMesh& mesh, const bezmesh::NodeFields& fields)
{
  vtkSmartPointer<vtkUnstructuredGrid> grid = GridFromMesh(mesh);
  const std::vector<bezmesh::VertexId> vertexIds = mesh.vertexIds();
  const std::vector<bezmesh::EdgeId> edgeIds = mesh.edgeIds();
  for (int f = 0; f < fields.fieldCount(); ++f)
  {
    const int components = fields.components(f);
    auto array = newArray<vtkDoubleArray>(fields.name(f).c_str(), components, grid->GetNumberOfPoints());
    // GridFromMesh's points: the vertices in id order, then the edges' mid nodes.
    vtkIdType next = 0;
    for (bezmesh::VertexId v : vertexIds)
    {
      std::copy_n(fields.vertexValues(f, v), components, array->GetPointer(next++ * components));
    }
    for (bezmesh::EdgeId e : edgeIds)
    {
      std::copy_n(fields.edgeValues(f, e), components, array->GetPointer(next++ * components));
    }
    grid->GetPointData()->AddArray(array);
  }
  return grid;
}

void vtkBezmeshConversion::AddBoundaryRefitResiduals(vtkUnstructuredGrid* grid,
  const bezmesh::CurvedMesh& mesh, const std::vector<bezmesh::PieceResidual>& residuals)
{
  auto array = newArray<vtkDoubleArray>(
    vtkBezmeshArrays::BoundaryRefitResidual, 1, grid->GetNumberOfPoints());
  array->Fill(std::nan(""));
  // GridFromMesh's points: the vertices in id order, then the edges' mid nodes.
  std::vector<vtkIdType> pointOfEdge(mesh.edgeIdEnd(), -1);
  vtkIdType next = static_cast<vtkIdType>(mesh.vertexIds().size());
  for (bezmesh::EdgeId e : mesh.edgeIds())
  {
    pointOfEdge[e] = next++;
  }
  for (const bezmesh::PieceResidual& piece : residuals)
  {
    array->SetValue(pointOfEdge.at(piece.edge), piece.residualPerDisplacement);
  }
  grid->GetPointData()->AddArray(array);
}

bool vtkBezmeshConversion::BoundaryRefitResidualsFromGrid(vtkUnstructuredGrid* grid,
  const bezmesh::CurvedMesh& mesh, std::vector<bezmesh::PieceResidual>& residuals,
  std::string& error)
{
  residuals.clear();
  vtkAbstractArray* found =
    grid->GetPointData()->GetAbstractArray(vtkBezmeshArrays::BoundaryRefitResidual);
  if (!found)
  {
    return true;
  }
  auto* array = vtkDoubleArray::SafeDownCast(found);
  if (!array || array->GetNumberOfComponents() != 1 ||
    array->GetNumberOfTuples() != grid->GetNumberOfPoints())
  {
    error = std::string(vtkBezmeshArrays::BoundaryRefitResidual) +
      " is not a vtkDoubleArray of one component per point";
    return false;
  }
  const std::map<vtkIdType, bezmesh::VertexId> vertexOfPoint = cornerPoints(grid);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (int i = 0; i < 3; ++i)
    {
      const double value = array->GetValue(ids->GetId(3 + i));
      const bezmesh::EdgeId e = mesh.edgeBetween(
        vertexOfPoint.at(ids->GetId(i)), vertexOfPoint.at(ids->GetId((i + 1) % 3)));
      if (std::isfinite(value) && e != bezmesh::NoId && mesh.edge(e).boundary.isTagged())
      {
        residuals.push_back({ e, value, mesh.edge(e).vertices });
      }
    }
  }
  std::sort(residuals.begin(), residuals.end(),
    [](const bezmesh::PieceResidual& a, const bezmesh::PieceResidual& b) { return a.edge < b.edge; });
  residuals.erase(std::unique(residuals.begin(), residuals.end(),
                    [](const bezmesh::PieceResidual& a, const bezmesh::PieceResidual& b)
                    { return a.edge == b.edge; }),
    residuals.end());
  return true;
}

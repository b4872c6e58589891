#include "vtkBezmeshConversion.h"

#include "vtkBezmeshArrays.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <map>
#include <sstream>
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

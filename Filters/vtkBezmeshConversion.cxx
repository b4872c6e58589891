#include "vtkBezmeshConversion.h"

#include "vtkCellType.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <map>
#include <utility>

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

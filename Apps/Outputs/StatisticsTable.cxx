// SPDX-License-Identifier: BSD-3-Clause
#include "StatisticsTable.h"

#include "ExactText.h"

#include "vtkBezmeshArrays.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"

#include <cmath>
#include <sstream>

namespace bezmesh_outputs
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Component `component` of the field data array `name` (its tuples one after the other),
// or `missing`.
double fieldValue(vtkFieldData* data, const char* name, double missing, vtkIdType component = 0)
{
  vtkDataArray* array = data ? data->GetArray(name) : nullptr;
  const int components = array ? array->GetNumberOfComponents() : 1;
  if (!array || component >= array->GetNumberOfTuples() * components)
  {
    return missing;
  }
  return array->GetComponent(component / components, static_cast<int>(component % components));
}

long fieldCount(vtkFieldData* data, const char* name)
{
  return static_cast<long>(fieldValue(data, name, 0.0));
}

vtkIdType fieldSize(vtkFieldData* data, const char* name)
{
  vtkDataArray* array = data ? data->GetArray(name) : nullptr;
  return array ? array->GetNumberOfTuples() * array->GetNumberOfComponents() : 0;
}
} // namespace

StatisticsRow statisticsRow(long step, double time, const bezmesh::MeshStatistics& statistics,
  const bezmesh::StepReport* report)
{
  StatisticsRow row;
  row.step = step;
  row.time = time;
  row.triangles = statistics.triangles;
  row.vertices = statistics.vertices;
  row.minAngleDegrees = statistics.minAngle * 180.0 / Pi;
  row.minJacobian = statistics.minJacobian;
  row.objectAreas = statistics.objectAreas;
  row.objectMarkers.assign(statistics.objectMarkers.begin(), statistics.objectMarkers.end());
  if (report)
  {
    const bezmesh::MaintenanceReport& m = report->maintenance;
    row.flips = m.flips;
    row.insertions = m.circumcentres + m.boundarySplits;
    row.deletions = m.deletions + m.boundaryDeletions;
    row.smoothings = m.smoothings;
    row.subSteps = report->advection.subSteps;
    row.refusedFlips = m.refusedFlips;
    row.refusedInsertions = m.refusedInsertions;
    row.boundaryResidual = report->advection.maxRefitResidual;
  }
  return row;
}

StatisticsRow statisticsRow(vtkFieldData* data)
{
  namespace A = vtkBezmeshArrays;
  const double nan = std::nan("");
  StatisticsRow row;
  row.step = fieldCount(data, A::Step);
  row.time = fieldValue(data, A::Time, nan);
  row.triangles = fieldCount(data, A::NumberOfTriangles);
  row.vertices = fieldCount(data, A::NumberOfVertices);
  row.minAngleDegrees = fieldValue(data, A::MinimumAngle, nan) * 180.0 / Pi;
  row.minJacobian = fieldValue(data, A::MinimumJacobian, nan);
  for (vtkIdType k = 0; k < fieldSize(data, A::ObjectAreas); ++k)
  {
    row.objectAreas.push_back(fieldValue(data, A::ObjectAreas, nan, k));
  }
  for (vtkIdType k = 0; k < fieldSize(data, A::ObjectMarkers); ++k)
  {
    row.objectMarkers.push_back(static_cast<long>(fieldValue(data, A::ObjectMarkers, 0.0, k)));
  }
  row.flips = fieldCount(data, A::Flips);
  row.insertions = fieldCount(data, A::Circumcentres) + fieldCount(data, A::BoundarySplits);
  row.deletions = fieldCount(data, A::Deletions) + fieldCount(data, A::BoundaryDeletions);
  row.smoothings = fieldCount(data, A::Smoothings);
  row.subSteps = fieldCount(data, A::SubSteps);
  row.refusedFlips = fieldCount(data, A::RefusedFlips);
  row.refusedInsertions = fieldCount(data, A::RefusedInsertions);
  row.boundaryResidual = fieldValue(data, A::BoundaryResidual, nan);
  return row;
}

std::string statisticsHeader(int objects)
{
  std::ostringstream csv;
  csv << "step,time,triangles,vertices,min_angle_deg,min_jacobian";
  for (int k = 0; k < objects; ++k)
  {
    csv << ",area_" << k;
  }
  csv << ",flips,insertions,deletions,smoothings,sub_steps,refused_flips,refused_insertions,"
         "boundary_residual";
  for (int k = 0; k < objects; ++k)
  {
    csv << ",markers_" << k;
  }
  csv << "\n";
  return csv.str();
}

std::string statisticsLine(const StatisticsRow& row, int objects)
{
  std::ostringstream csv;
  csv << row.step << "," << exactText(row.time) << "," << row.triangles << "," << row.vertices
      << "," << exactText(row.minAngleDegrees) << "," << exactText(row.minJacobian);
  for (int k = 0; k < objects; ++k)
  {
    const bool known = k < static_cast<int>(row.objectAreas.size());
    csv << "," << exactText(known ? row.objectAreas[k] : std::nan(""));
  }
  csv << "," << row.flips << "," << row.insertions << "," << row.deletions << "," << row.smoothings
      << "," << row.subSteps << "," << row.refusedFlips << "," << row.refusedInsertions << ","
      << exactText(row.boundaryResidual);
  for (int k = 0; k < objects; ++k)
  {
    const bool known = k < static_cast<int>(row.objectMarkers.size());
    csv << "," << (known ? row.objectMarkers[k] : 0);
  }
  csv << "\n";
  return csv.str();
}

} // namespace bezmesh_outputs

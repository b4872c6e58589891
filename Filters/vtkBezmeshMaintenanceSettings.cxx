// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshMaintenanceSettings.h"

#include "vtkBezmeshArrays.h"

#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace
{
void addCount(vtkFieldData* data, const char* name, long value)
{
  vtkNew<vtkIdTypeArray> array;
  array->SetName(name);
  array->InsertNextValue(static_cast<vtkIdType>(value));
  data->AddArray(array);
}
}

void vtkBezmeshMaintenanceSettings::Print(
  const bezmesh::MaintenanceSettings& s, std::ostream& os, vtkIndent indent)
{
  os << indent << "MinimumAngle: " << s.minAngle << "\n";
  os << indent << "MaximumSize: " << s.maxSize << "\n";
  os << indent << "BoundaryTolerance: " << s.boundaryTolerance << "\n";
  os << indent << "MaximumBoundaryTurn: " << s.maxBoundaryTurn << "\n";
  os << indent << "Flip: " << (s.flip ? "On" : "Off") << "\n";
  os << indent << "Smooth: " << (s.smooth ? "On" : "Off") << "\n";
  os << indent << "Refine: " << (s.refine ? "On" : "Off") << "\n";
  os << indent << "SmoothingThreshold: " << s.smoothing.curvatureThreshold << "\n";
  os << indent << "SmoothingImprove: " << (s.smoothing.improve ? "On" : "Off") << "\n";
  os << indent << "SmoothingMaximumEvaluations: " << s.smoothing.maxEvaluations << "\n";
  os << indent << "SmoothingTolerance: " << s.smoothing.positionTolerance << "\n";
  os << indent << "SmoothingMaximumBacktracks: " << s.smoothing.maxBacktracks << "\n";
  os << indent << "SubdivisionBudget: " << s.smoothing.validity.maxSubTriangles << "\n";
  os << indent << "MaximumFlips: " << s.maxFlips << "\n";
  os << indent << "MaximumInsertions: " << s.maxInsertions << "\n";
  os << indent << "CoarseningScale: " << s.coarsening.spacingScale << "\n";
  os << indent << "CoarseningGrading: " << s.coarsening.grading << "\n";
  os << indent << "MaximumDeletions: " << s.coarsening.maxDeletions << "\n";
}

void vtkBezmeshMaintenanceSettings::AddReport(
  vtkFieldData* data, const bezmesh::MaintenanceReport& report)
{
  addCount(data, vtkBezmeshArrays::Flips, report.flips);
  addCount(data, vtkBezmeshArrays::RefusedFlips, report.refusedFlips);
  addCount(data, vtkBezmeshArrays::Smoothings, report.smoothings);
  addCount(data, vtkBezmeshArrays::Circumcentres, report.circumcentres);
  addCount(data, vtkBezmeshArrays::BoundarySplits, report.boundarySplits);
  addCount(data, vtkBezmeshArrays::RefusedInsertions, report.refusedInsertions);
  addCount(data, vtkBezmeshArrays::SkippedInputAngle, report.skippedInputAngle);
  addCount(data, vtkBezmeshArrays::KnotSlides, report.knotSlides);
  addCount(data, vtkBezmeshArrays::Deletions, report.deletions);
  addCount(data, vtkBezmeshArrays::BoundaryDeletions, report.boundaryDeletions);
  addCount(data, vtkBezmeshArrays::FieldNodesInterpolated, report.fieldNodesInterpolated);
  vtkNew<vtkStringArray> status;
  status->SetName(vtkBezmeshArrays::MaintenanceStatus);
  status->InsertNextValue(report.status.isOk() ? std::string("Ok") : report.status.message());
  data->AddArray(status);
}

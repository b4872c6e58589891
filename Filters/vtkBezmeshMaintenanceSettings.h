// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshMaintenanceSettings
 * @brief   The maintenance settings shared by vtkBezierMeshMaintenance and
 *          vtkBezierMeshSimulation, and their reports as field data.
 *
 * Private to the module (it speaks the kernel's types). The filters keep the properties as
 * members (ParaView's proxies see them); SettingsOf gathers them into the kernel's
 * bezmesh::MaintenanceSettings, written once here.
 */
#ifndef vtkBezmeshMaintenanceSettings_h
#define vtkBezmeshMaintenanceSettings_h

#include "Operations/Maintenance.h"

#include "vtkIndent.h"

#include <ostream>

class vtkFieldData;

class vtkBezmeshMaintenanceSettings
{
public:
  /**
   * The settings of a filter that has the maintenance properties (same names and getters
   * as vtkBezierMeshMaintenance's). Not validated: see bezmesh::validateMaintenanceSettings.
   */
  template <typename Filter>
  static bezmesh::MaintenanceSettings SettingsOf(Filter* f)
  {
    bezmesh::MaintenanceSettings s;
    s.minAngle = f->GetMinimumAngle();
    s.maxSize = f->GetMaximumSize();
    s.maxBoundaryTurn = f->GetMaximumBoundaryTurn();
    s.boundaryTolerance = f->GetBoundaryTolerance();
    s.flip = f->GetFlip();
    s.smooth = f->GetSmooth();
    s.refine = f->GetRefine();
    s.smoothing.curvatureThreshold = f->GetSmoothingThreshold();
    s.smoothing.improve = f->GetSmoothingImprove();
    s.smoothing.maxEvaluations = f->GetSmoothingMaximumEvaluations();
    s.smoothing.positionTolerance = f->GetSmoothingTolerance();
    s.smoothing.maxBacktracks = f->GetSmoothingMaximumBacktracks();
    s.smoothing.validity.maxSubTriangles = f->GetSubdivisionBudget();
    s.maxFlips = static_cast<long>(f->GetMaximumFlips());
    s.maxInsertions = static_cast<long>(f->GetMaximumInsertions());
    s.coarsening.spacingScale = f->GetCoarseningScale();
    s.coarsening.grading = f->GetCoarseningGrading();
    s.coarsening.maxDeletions = f->GetMaximumDeletions();
    return s;
  }

  // Prints every setting under the property names, one per line, as PrintSelf does.
  static void Print(const bezmesh::MaintenanceSettings& settings, std::ostream& os, vtkIndent indent);

  // The report's counts and status as the field data arrays of vtkBezmeshArrays.h.
  static void AddReport(vtkFieldData* data, const bezmesh::MaintenanceReport& report);
};

#endif

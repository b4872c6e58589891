// SPDX-License-Identifier: BSD-3-Clause
// Regression tests of the triangulator, one per fixed bug.
#include "Geometry/Shapes.h"
#include "Operations/Triangulate.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bezmesh;

// A size bound splits pieces after the regions are classified. Splitting a piece that
// bulges into the domain (a red blood cell's dimple) left the triangle between the old
// chord and the curve in the mesh, so a boundary edge skipped a knot and the conversion
// to CurvedMesh threw ("boundary edge ... is not a piece of any of its curves").
TEST(TriangulateRegressions, SizeBoundOnAConcaveCellKeepsTheBoundaryOnTheCurve)
{
  const RedBloodCellFit fit = redBloodCell();
  ASSERT_TRUE(fit.status.isOk());
  const Boundary cell{ BoundaryLoop{ { *fit.spline } } };
  const double area = fit.spline->signedArea();
  for (double maxSize : { 1.0, 0.5, 0.25 })
  {
    TriangulationSettings settings;
    settings.refinement.maxSize = maxSize;
    TriangulationResult result;
    ASSERT_NO_THROW(result = triangulate(cell, settings)) << "maxSize " << maxSize;
    ASSERT_TRUE(result.status.isOk()) << result.status.message();
    EXPECT_TRUE(result.mesh.isValid(true)) << "maxSize " << maxSize;
    // The mesh fills the curved cell exactly: nothing between a chord and the curve is left.
    EXPECT_NEAR(result.mesh.totalArea(), area, 1e-12 * area) << "maxSize " << maxSize;
  }
}

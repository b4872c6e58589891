// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkBezmeshArrays.h
 * @brief  Names of the arrays a Bezmesh grid carries; every filter uses these.
 *
 * A Bezmesh mesh travels between filters as a vtkUnstructuredGrid of
 * VTK_QUADRATIC_TRIANGLE cells (corners 0, 1, 2; mid-edge nodes 3 on (0,1), 4 on (1,2),
 * 5 on (2,0)). Mid-edge nodes lie on the curved edge: M = (P0 + 2 P1 + P2) / 4, so the
 * Bezier control point is P1 = 2 M - (P0 + P2) / 2. Shared edges share their mid-edge
 * node. The grid plus the arrays below is the whole state of a simulation.
 *
 * The names are const char arrays, which VTK's Python wrapping exposes (it skips
 * constexpr and pointer constants): vtkBezmeshArrays.MinJacobian in the package bezmesh.
 */
#ifndef vtkBezmeshArrays_h
#define vtkBezmeshArrays_h

namespace vtkBezmeshArrays
{
// Cell data, vtkIntArray: the object (region inside a boundary loop) a cell belongs to.
const char ObjectId[] = "ObjectId";
// Point data, vtkIntArray: boundary loop of a point on a boundary, -1 for other points.
const char BoundaryLoopId[] = "BoundaryLoopId";
// Point data, vtkUnsignedCharArray: 1 where two open curves of a boundary loop meet.
const char CornerFlag[] = "CornerFlag";
// Point data, vtkIntArray with 2 components, on boundary points: the curve of the loop
// that contains or starts at the point, and the curve that ends there (-1 unless the
// point is a corner or the seam of a closed curve). -1 for other points.
const char BoundaryCurveId[] = "BoundaryCurveId";
// Point data, vtkDoubleArray with 2 components, on boundary points: the point's knot in
// those two curves (NaN where there is none). With these the boundary B-splines are
// rebuilt exactly: de Boor points are the boundary edges' control points.
const char BoundaryKnot[] = "BoundaryKnot";
// Point data, vtkDoubleArray with 3 components: the Bezier control point of a mid-edge
// node's edge (for corner points, the point itself). It makes grid -> mesh -> grid exact;
// without it the control points are recomputed from the nodes, P1 = 2 M - (P0 + P2) / 2.
const char BezierControlPoint[] = "BezierControlPoint";
// Point data, vtkDoubleArray, written by vtkBezierFlowAdvector: on the mid-edge node of each
// boundary piece, the advection's refit residual of that piece per distance travelled by
// its curve's fastest point (NaN on other points). vtkBezierMeshMaintenance splits the
// pieces where it exceeds BoundaryTolerance and keeps their knots in coarsening; it drops
// the array from its output (the maintained mesh has other pieces).
const char BoundaryRefitResidual[] = "BoundaryRefitResidual";
// Field data, vtkDoubleArray with one tuple: simulation time.
const char Time[] = "Time";
// Field data, vtkIdTypeArray with one tuple: simulation step.
const char Step[] = "Step";

// Quality arrays (cell data, vtkDoubleArray unless noted), written on request.
// Certified lower bound of min det J over the cell (det J = 2 * area for a straight cell).
const char MinJacobian[] = "MinJacobian";
// Where the smallest det J found lies (3 components, z = 0).
const char MinJacobianLocation[] = "MinJacobianLocation";
// Certified bounds of the curvature quality det J / (2 A): exactly 1 for a straight cell.
const char MinJacobianRatio[] = "MinJacobianRatio";
const char MaxJacobianRatio[] = "MaxJacobianRatio";
// Shape quality tau = 4 sqrt(3) A / (l1^2 + l2^2 + l3^2) of the logical (straight) cell.
const char LogicalTau[] = "LogicalTau";
// Smallest tau over the four straight triangles of the cell's control net.
const char ControlNetTau[] = "ControlNetTau";
// Smallest angle of the logical cell, in degrees.
const char MinAngleDegrees[] = "MinAngleDegrees";
// vtkSignedCharArray: 1 certified valid, 0 certified invalid, -1 undecided within the budget.
const char Valid[] = "Valid";

// Reports of vtkBezierMeshMaintenance and vtkBezierMeshSimulation: field data arrays of one
// tuple (vtkIdTypeArray unless noted), the counts of the last maintenance (of the last step
// for the simulation: between sub-steps, after the move and the coarsening).
const char Flips[] = "Flips";
const char RefusedFlips[] = "RefusedFlips";     // non-Delaunay, flip not certified
const char Smoothings[] = "Smoothings";         // control points moved
const char Circumcentres[] = "Circumcentres";   // vertices inserted inside
const char BoundarySplits[] = "BoundarySplits"; // knot insertions
const char RefusedInsertions[] = "RefusedInsertions";
const char SkippedInputAngle[] = "SkippedInputAngle";
const char KnotSlides[] = "KnotSlides"; // secant-length snaps at corners
const char Deletions[] = "Deletions";   // vertices removed by coarsening
const char BoundaryDeletions[] = "BoundaryDeletions";
const char FieldNodesInterpolated[] = "FieldNodesInterpolated";
// vtkStringArray: "Ok", or the kernel's message when a budget stopped the maintenance.
const char MaintenanceStatus[] = "MaintenanceStatus";

// Statistics of the mesh (vtkBezierMeshSimulation), field data arrays of one tuple.
const char NumberOfTriangles[] = "NumberOfTriangles"; // vtkIdTypeArray
const char NumberOfVertices[] = "NumberOfVertices";   // vtkIdTypeArray
const char MinimumAngle[] = "MinimumAngle";           // vtkDoubleArray, logical, radians
const char MinimumJacobian[] = "MinimumJacobian";     // vtkDoubleArray, certified bound
const char MeshArea[] = "MeshArea";                   // vtkDoubleArray
// vtkDoubleArray, one tuple per boundary loop: the area it encloses.
const char ObjectAreas[] = "ObjectAreas";
// vtkIdTypeArray, one tuple per boundary loop: its boundary markers (tagged boundary edges
// and corners; the points the boundary's refit interpolates).
const char ObjectMarkers[] = "ObjectMarkers";
// vtkDoubleArray: the step's largest boundary refit residual at a check point, relative to
// its curve's size (what the step added to the boundary's error).
const char BoundaryResidual[] = "BoundaryResidual";
const char SubSteps[] = "SubSteps";   // vtkIdTypeArray: accepted advection sub-steps
const char Coarsened[] = "Coarsened"; // vtkIdTypeArray: 1 when the step coarsened
}

#endif

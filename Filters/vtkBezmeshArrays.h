/**
 * @file   vtkBezmeshArrays.h
 * @brief  Names of the arrays a Bezmesh grid carries; every filter uses these.
 *
 * A Bezmesh mesh travels between filters as a vtkUnstructuredGrid of
 * VTK_QUADRATIC_TRIANGLE cells (corners 0, 1, 2; mid-edge nodes 3 on (0,1), 4 on (1,2),
 * 5 on (2,0)). Mid-edge nodes lie on the curved edge: M = (P0 + 2 P1 + P2) / 4, so the
 * Bezier control point is P1 = 2 M - (P0 + P2) / 2. Shared edges share their mid-edge
 * node. The grid plus the arrays below is the whole state of a simulation.
 */
#ifndef vtkBezmeshArrays_h
#define vtkBezmeshArrays_h

namespace vtkBezmeshArrays
{
// Cell data, vtkIdTypeArray: the object (closed boundary loop's interior) a cell belongs to.
constexpr const char* ObjectId = "ObjectId";
// Point data, vtkIdTypeArray: boundary loop of a point on a boundary, -1 for interior points.
constexpr const char* BoundaryLoopId = "BoundaryLoopId";
// Point data, vtkUnsignedCharArray: 1 for a corner of an input boundary (a small angle kept).
constexpr const char* CornerFlag = "CornerFlag";
// Field data, vtkDoubleArray with one tuple: simulation time.
constexpr const char* Time = "Time";
// Field data, vtkIdTypeArray with one tuple: simulation step.
constexpr const char* Step = "Step";

// Quality arrays (cell data, vtkDoubleArray unless noted), written on request.
// Certified lower bound of min det J over the cell (det J = 2 * area for a straight cell).
constexpr const char* MinJacobian = "MinJacobian";
// Where the smallest det J found lies (3 components, z = 0).
constexpr const char* MinJacobianLocation = "MinJacobianLocation";
// Certified bounds of the curvature quality det J / (2 A): exactly 1 for a straight cell.
constexpr const char* MinJacobianRatio = "MinJacobianRatio";
constexpr const char* MaxJacobianRatio = "MaxJacobianRatio";
// Shape quality tau = 4 sqrt(3) A / (l1^2 + l2^2 + l3^2) of the logical (straight) cell.
constexpr const char* LogicalTau = "LogicalTau";
// Smallest tau over the four straight triangles of the cell's control net.
constexpr const char* ControlNetTau = "ControlNetTau";
// Smallest angle of the logical cell, in degrees.
constexpr const char* MinAngleDegrees = "MinAngleDegrees";
// vtkSignedCharArray: 1 certified valid, 0 certified invalid, -1 undecided within the budget.
constexpr const char* Valid = "Valid";
}

#endif

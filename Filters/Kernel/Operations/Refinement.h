// SPDX-License-Identifier: BSD-3-Clause
// Delaunay refinement with curved boundaries (paper sections 5.2.1 and 7) of the logical
// triangulation of a mesh under construction (Mesh/LogicalTriangulation.h).
//
// Refinement (Ruppert): encroached segments (a vertex in the lens,
// Predicates/ProtectiveLens.h), segments turning more than maxBoundaryTurn and segments
// longer than the size bound are split first; then a triangle whose smallest logical angle
// is below minAngle, or whose longest edge exceeds the size bound at its centroid, gets its
// logical circumcentre, unless that point lies beyond a segment (seen by a straight walk
// from the triangle) or in a segment's lens: that segment is split instead. Small input
// angles (section 7): segments at a corner are split on concentric shells
// (LogicalTriangulation::splitSegment); a triangle whose small angle lies between two
// segments, or whose shortest edge joins two segments ending at a common corner, is not
// refined (its angle is the input's).
#ifndef bezmesh_Refinement_h
#define bezmesh_Refinement_h

#include "Geometry/Point.h"
#include "Mesh/LogicalTriangulation.h"
#include "Status.h"

#include <functional>

namespace bezmesh
{

struct RefinementSettings
{
  // Smallest logical angle (radians) wanted. Must be in (0, maxTerminatingMinAngle].
  double minAngle = 0.45;
  // Longest logical edge allowed (0: no bound). sizing, when set, overrides it: the bound at
  // a triangle's centroid (or a segment's chord midpoint); it must return a finite value,
  // <= 0 meaning no bound there.
  double maxSize = 0.0;
  std::function<double(const Point2&)> sizing;
  // Largest angle (radians) between a boundary piece's chord and its end tangents; pieces
  // turning more are split, so curved edges stay flat relative to their triangles.
  // Must be in (0, pi/4].
  double maxBoundaryTurn = 0.25;
  // Budgets: vertices inserted (circumcentres and segment splits together) and refinement
  // iterations. Hitting one ends the loop with BudgetExhausted; the mesh stays consistent.
  // An iteration visits one queued triangle or segment: every triangle of the starting
  // triangulation, and the about 8 that each insertion changes, so iterations get 10 per
  // insertion (an iteration budget equal to the insertion budget would end large meshes
  // early). setInsertionBudget sets both.
  static constexpr long IterationsPerInsertion = 10;
  long maxInsertions = 1000000;
  long maxIterations = IterationsPerInsertion * 1000000;

  // maxInsertions = insertions, maxIterations IterationsPerInsertion times it (at most the
  // largest long).
  void setInsertionBudget(long insertions);
};

// Above about 34 degrees Ruppert-type refinement is not known to terminate.
constexpr double maxTerminatingMinAngle = 0.6;

struct RefinementReport
{
  Status status;
  long circumcentres = 0;   // vertices inserted inside the domain
  long boundarySplits = 0;  // knot insertions
  long iterations = 0;
  // Triangles left below the angle bound at the end because their small angle is the
  // input's (see inputAngleTriangles).
  long skippedInputAngle = 0;
  bool budgetHit = false;
};

// Conforming recovery: splits segments whose chord is not an edge, whose lens holds a
// vertex, or that turn more than the settings allow, until none does; then marks them
// (the size bound is left to refine()). BudgetExhausted when the insertion budget runs out.
Status recoverBoundary(
  LogicalTriangulation& triangulation, const RefinementSettings& settings, long& insertions, long& splits);

// Ruppert refinement of the meshed triangles (after LogicalTriangulation::classifyRegions).
RefinementReport refine(LogicalTriangulation& triangulation, const RefinementSettings& settings);

// Alive triangles below settings.minAngle that refinement leaves alone because the small
// angle is the input's: it lies between two segments (at a small corner of a loop), or
// it faces the shortest edge of a lopped corner's triangle (two curves ending at the
// corner). A triangle over the size bound is not counted (refinement splits it).
long inputAngleTriangles(
  const LogicalTriangulation& triangulation, const RefinementSettings& settings);

} // namespace bezmesh

#endif

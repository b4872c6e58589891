// SPDX-License-Identifier: BSD-3-Clause
// The figures of a mesh that a simulation reports after every step (the columns of the
// experiment's statistics).
#ifndef bezmesh_MeshStatistics_h
#define bezmesh_MeshStatistics_h

#include "Mesh/CurvedMesh.h"

#include <vector>

namespace bezmesh
{

// Figures of a mesh, the columns of the experiment's statistics.
struct MeshStatistics
{
  int triangles = 0;
  int vertices = 0;
  int edges = 0;
  double minAngle = 0.0;           // smallest logical angle, radians
  double minJacobian = 0.0;        // certified lower bound of min det J over the triangles
  double area = 0.0;               // of all curved triangles
  std::vector<double> objectAreas; // area enclosed by each boundary loop (by loop index)
  // Boundary markers of each loop (Geometry/BoundaryMarkers.h): its tagged boundary edges
  // and its corners.
  std::vector<int> objectMarkers;
};
MeshStatistics meshStatistics(const CurvedMesh& mesh);
// The same with minJacobian given (a check of the same triangles has certified them: the
// certificates of the canonical mesh are those of the mesh it renumbers, bit for bit).
MeshStatistics meshStatistics(const CurvedMesh& mesh, double minJacobian);

} // namespace bezmesh

#endif

// SPDX-License-Identifier: BSD-3-Clause
// CurvedMeshBuilder (Mesh/CurvedMeshBuilder.h): the building blocks made of other
// building blocks.
#include "Mesh/CurvedMeshBuilder.h"

namespace bezmesh
{

CurvedMeshBuilder::EdgeData CurvedMeshBuilder::saveEdge(VertexId a, VertexId b) const
{
  const MeshEdge& record = this->Mesh.edge(this->Mesh.edgeBetween(a, b));
  return EdgeData{ record.vertices[0], record.vertices[1], record.controlPoint, record.boundary,
    record.constraint };
}

void CurvedMeshBuilder::restoreEdge(const EdgeData& saved)
{
  const EdgeId e = this->Mesh.edgeBetween(saved.from, saved.to);
  this->Mesh.setEdgeControlPoint(e, saved.controlPoint);
  if (saved.tag.isTagged())
  {
    this->Mesh.setEdgeBoundary(e, saved.tag, saved.from);
  }
  this->Mesh.setConstraint(e, saved.constraint);
}

} // namespace bezmesh

// SPDX-License-Identifier: BSD-3-Clause
#include "Operations/VertexDeletion.h"

#include "Geometry/Constants.h"
#include "Geometry/TriangleGeometry.h"
#include "Mesh/CurvedMeshBuilder.h"
#include "Operations/EarClipping.h"
#include "Predicates/ExactPredicates.h"
#include "Predicates/TriangleValidity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace bezmesh
{

namespace
{

struct Ear
{
  int index = 0;        // position of the ear's tip v_i in the link
  bool delaunay = false;
  double power = 0.0;   // of v with respect to the ear's circumcircle (ordering only)
};

// Power of p with respect to the circle through a, b, c (counter-clockwise, not flat).
// Used only to order the candidate ears as Devillers does; the decisions are exact.
double powerOfPoint(const Point2& a, const Point2& b, const Point2& c, const Point2& p)
{
  const Point2 centre = circumcentre(a, b, c);
  const double power = (p - centre).squaredNorm() - (a - centre).squaredNorm();
  return std::isfinite(power) ? power : std::numeric_limits<double>::infinity();
}

// The ears of v's link whose flip exists logically, Delaunay ears first, each group by
// increasing power of v.
std::vector<Ear> flippableEars(const CurvedMesh& mesh, VertexId v, const std::vector<VertexId>& link)
{
  const int k = static_cast<int>(link.size());
  const Point2& pv = mesh.position(v);
  std::vector<Ear> ears;
  for (int i = 0; i < k; ++i)
  {
    const Point2& pa = mesh.position(link[(i + k - 1) % k]);
    const Point2& pb = mesh.position(link[i]);
    const Point2& pc = mesh.position(link[(i + 1) % k]);
    if (orient2d(pa, pb, pc) != Sign::Positive || orient2d(pv, pa, pc) != Sign::Positive)
    {
      continue;
    }
    Ear ear;
    ear.index = i;
    ear.delaunay = true;
    for (int j = 0; j < k && ear.delaunay; ++j)
    {
      if (j != i && j != (i + k - 1) % k && j != (i + 1) % k &&
        incircle(pa, pb, pc, mesh.position(link[j])) == Sign::Positive)
      {
        ear.delaunay = false;
      }
    }
    ear.power = powerOfPoint(pa, pb, pc, pv);
    ears.push_back(ear);
  }
  std::stable_sort(ears.begin(), ears.end(),
    [](const Ear& x, const Ear& y)
    {
      if (x.delaunay != y.delaunay)
      {
        return x.delaunay;
      }
      return x.power < y.power;
    });
  return ears;
}

FlipPolicy otherPolicy(FlipPolicy policy)
{
  return policy == FlipPolicy::Straighten ? FlipPolicy::KeepControlPoint : FlipPolicy::Straighten;
}

using SavedEdge = CurvedMeshBuilder::EdgeData;

using Triple = std::array<VertexId, 3>;

// The control point a hole triangle's edge (a, b) will have: the link edge's, or the
// chord midpoint for a new diagonal.
Point2 holeControlPoint(const CurvedMesh& mesh, VertexId a, VertexId b,
  const std::vector<SavedEdge>& outer)
{
  for (const SavedEdge& saved : outer)
  {
    if ((saved.from == a && saved.to == b) || (saved.from == b && saved.to == a))
    {
      return saved.controlPoint;
    }
  }
  return 0.5 * (mesh.position(a) + mesh.position(b));
}

bool certifiedFill(const CurvedMesh& mesh, const Triple& t, const std::vector<SavedEdge>& outer)
{
  const QuadraticTriangle q{ mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]),
    holeControlPoint(mesh, t[0], t[1], outer), holeControlPoint(mesh, t[1], t[2], outer),
    holeControlPoint(mesh, t[2], t[0], outer) };
  return orient2d(q[0], q[1], q[2]) == Sign::Positive &&
    isCertifiedValid(q, mesh.validityOptions());
}

// Lawson flips seeded by the edges among the old link's vertices (the hole's
// triangulation, and its outer edges); returns the flips done.
int restoreHole(CurvedMesh& mesh, const std::vector<VertexId>& link, FlipPolicy policy)
{
  DelaunayOptions delaunay;
  delaunay.policy = policy;
  for (std::size_t i = 0; i < link.size(); ++i)
  {
    for (std::size_t j = i + 1; j < link.size(); ++j)
    {
      const EdgeId e = mesh.edgeBetween(link[i], link[j]);
      if (e != NoId)
      {
        delaunay.seeds.push_back(e);
      }
    }
  }
  return mesh.restoreDelaunay(delaunay).flips;
}

VertexDeletionResult refuse(VertexDeletionResult result, DeletionRefusal refusal, StatusCode code,
  const std::string& why)
{
  result.refusal = refusal;
  result.status = Status::error(code, std::string("deleteVertex: ") + why);
  return result;
}

double smallestAngleOf(const CurvedMesh& mesh, const Triple& t)
{
  return smallestAngle(mesh.position(t[0]), mesh.position(t[1]), mesh.position(t[2]));
}

} // namespace

double smallestLogicalAngle(const CurvedMesh& mesh, const std::vector<TriangleId>& triangles)
{
  double smallest = Pi;
  for (const TriangleId t : triangles)
  {
    const std::array<Point2, 3> p = mesh.logicalTriangle(t);
    smallest = std::min(smallest, smallestAngle(p[0], p[1], p[2]));
  }
  return smallest;
}

const char* deletionRefusalName(DeletionRefusal refusal)
{
  switch (refusal)
  {
    case DeletionRefusal::None:
      return "None";
    case DeletionRefusal::BoundaryVertex:
      return "BoundaryVertex";
    case DeletionRefusal::ConstraintEdge:
      return "ConstraintEdge";
    case DeletionRefusal::Blocked:
      return "Blocked";
    case DeletionRefusal::InvalidElement:
      return "InvalidElement";
    case DeletionRefusal::AngleBound:
      return "AngleBound";
  }
  return "Unknown";
}

bool isBoundaryVertex(const CurvedMesh& mesh, VertexId v)
{
  const MeshVertex& record = mesh.vertex(v);
  if (record.boundary.isBoundary())
  {
    return true;
  }
  if (record.triangle == NoId)
  {
    return false;
  }
  for (const EdgeId e : mesh.edgesAround(v))
  {
    if (mesh.isBoundaryEdge(e))
    {
      return true;
    }
  }
  return false;
}

VertexDeletionResult deleteVertex(CurvedMesh& mesh, VertexId v, const VertexDeletionOptions& options)
{
  if (v < 0 || v >= mesh.vertexIdEnd() || !mesh.isVertexAlive(v))
  {
    throw InputError("deleteVertex: vertex " + std::to_string(v) + " is dead or out of range");
  }
  if (!(options.minAngle >= 0.0 && options.minAngle <= Pi / 3.0))
  {
    throw InputError("deleteVertex: minAngle " + std::to_string(options.minAngle) +
      " is not in [0, pi / 3]");
  }
  VertexDeletionResult result;
  if (mesh.vertex(v).triangle == NoId)
  {
    CurvedMeshBuilder(mesh).removeIsolatedVertex(v);
    return result;
  }
  if (isBoundaryVertex(mesh, v))
  {
    return refuse(result, DeletionRefusal::BoundaryVertex, StatusCode::InvalidInput,
      "vertex " + std::to_string(v) +
        " is on the boundary (knot removal is not supported)");
  }
  for (const EdgeId e : mesh.edgesAround(v))
  {
    if (mesh.isConstraint(e))
    {
      return refuse(result, DeletionRefusal::ConstraintEdge, StatusCode::Degenerate,
        "edge " + std::to_string(e) + " at vertex " + std::to_string(v) + " is a constraint");
    }
  }
  result.degree = static_cast<int>(mesh.verticesAround(v).size());
  // The smallest angle the hole's triangles may have; holeAngle is theirs so far.
  const double angleFloor = options.minAngle > 0.0
    ? std::min(options.minAngle, smallestLogicalAngle(mesh, mesh.trianglesAround(v)))
    : 0.0;
  double holeAngle = Pi;

  // Until the hole is filled only flips of v's spokes change the mesh: a refusal rolls
  // them back (a copy of the whole mesh would cost what the mesh costs).
  CurvedMeshBuilder build(mesh);
  const CurvedMesh::Checkpoint before = build.checkpointStar(v);
  auto refuseAndRestore = [&](DeletionRefusal refusal, StatusCode code, const std::string& why)
  {
    build.rollBack(before);
    return refuse(result, refusal, code, why);
  };
  std::vector<VertexId> link = mesh.verticesAround(v);
  const std::vector<VertexId> originalLink = link;
  while (link.size() > 3)
  {
    bool flipped = false;
    for (const Ear& ear : flippableEars(mesh, v, link))
    {
      const std::size_t n = link.size();
      const Triple earTriangle{ { link[(ear.index + n - 1) % n], link[ear.index],
        link[(ear.index + 1) % n] } };
      const EdgeId spoke = mesh.edgeBetween(v, link[ear.index]);
      FlipResult flip = mesh.flipEdge(spoke, options.policy);
      if (!flip.done())
      {
        flip = mesh.flipEdge(spoke, otherPolicy(options.policy));
      }
      if (!flip.done())
      {
        ++result.refusedFlips;
        continue;
      }
      ++result.flips;
      result.delaunay = result.delaunay && ear.delaunay;
      if (angleFloor > 0.0)
      {
        holeAngle = std::min(holeAngle, smallestAngleOf(mesh, earTriangle));
      }
      flipped = true;
      break;
    }
    if (!flipped)
    {
      break; // degenerate star (v on a diagonal, refused curved flips): clip ears instead
    }
    link = mesh.verticesAround(v);
  }

  std::vector<Triple> triangles;
  if (link.size() == 3)
  {
    triangles.push_back({ { link[0], link[1], link[2] } });
  }
  else
  {
    result.clipped = true;
    bool allDelaunay = true;
    if (!clipEars(mesh, link, triangles, &allDelaunay))
    {
      return refuseAndRestore(DeletionRefusal::Blocked, StatusCode::Degenerate,
        "the link of vertex " + std::to_string(v) + " (degree " + std::to_string(link.size()) +
          ") could not be triangulated");
    }
    result.delaunay = result.delaunay && allDelaunay;
  }
  for (const Triple& triple : triangles)
  {
    if (angleFloor > 0.0)
    {
      holeAngle = std::min(holeAngle, smallestAngleOf(mesh, triple));
    }
  }
  if (holeAngle < angleFloor)
  {
    return refuseAndRestore(DeletionRefusal::AngleBound, StatusCode::Degenerate,
      "the hole left by vertex " + std::to_string(v) + " would have an angle of " +
        std::to_string(holeAngle) + " rad, below " + std::to_string(angleFloor));
  }
  std::vector<SavedEdge> outer;
  for (std::size_t i = 0; i < link.size(); ++i)
  {
    outer.push_back(build.saveEdge(link[i], link[(i + 1) % link.size()]));
  }
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    if (!certifiedFill(mesh, triangles[i], outer))
    {
      return refuseAndRestore(DeletionRefusal::InvalidElement, StatusCode::Degenerate,
        "a triangle of the hole left by vertex " + std::to_string(v) +
          " is not certified valid");
    }
  }
  const int objectId = mesh.triangle(mesh.trianglesAround(v).front()).objectId;
  build.removeTrianglesAround(v);
  build.removeIsolatedVertex(v);
  for (const Triple& triple : triangles)
  {
    result.triangle = build.addTriangle(triple[0], triple[1], triple[2], objectId);
  }
  for (const SavedEdge& saved : outer)
  {
    build.restoreEdge(saved);
  }
  if (!result.delaunay)
  {
    result.delaunayFlips = restoreHole(mesh, originalLink, options.policy);
  }
  return result;
}

} // namespace bezmesh

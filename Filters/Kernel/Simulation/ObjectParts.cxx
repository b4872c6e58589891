// SPDX-License-Identifier: BSD-3-Clause
#include "Simulation/SimulationInternal.h"

#include "Mesh/CanonicalMesh.h"
#include "Mesh/CurvedMeshBuilder.h"

#include <algorithm>
#include <array>

namespace bezmesh
{
using detail::JoinedIds;

namespace
{
// A NodeFields with the fields of `like` and no values.
NodeFields emptyFieldsLike(const NodeFields& like)
{
  NodeFields fields;
  for (int f = 0; f < like.fieldCount(); ++f)
  {
    fields.addField(like.name(f), like.components(f));
  }
  return fields;
}

void copyVertexValues(const NodeFields& from, VertexId a, NodeFields& to, VertexId b)
{
  for (int f = 0; f < from.fieldCount(); ++f)
  {
    std::copy_n(from.vertexValues(f, a), from.components(f), to.vertexValues(f, b));
  }
}

void copyEdgeValues(const NodeFields& from, EdgeId a, NodeFields& to, EdgeId b)
{
  for (int f = 0; f < from.fieldCount(); ++f)
  {
    std::copy_n(from.edgeValues(f, a), from.components(f), to.edgeValues(f, b));
  }
}

// The edges' values of triangle `from` of one mesh to triangle `to` of another with the
// same vertices in the same order (so slot i holds the same edge in both).
void copyTriangleEdgeValues(const CurvedMesh& fromMesh, TriangleId from,
  const NodeFields& fromFields, const CurvedMesh& toMesh, TriangleId to, NodeFields& toFields)
{
  for (int i = 0; i < 3; ++i)
  {
    copyEdgeValues(fromFields, fromMesh.triangle(from).e[i], toFields, toMesh.triangle(to).e[i]);
  }
}

// The values of the vertices and edges of `part`, from `from` at ids from `fromFirst` on
// to `to` at ids from `toFirst` on (a part's share of the joined mesh, or back).
void copyFieldRanges(const CurvedMesh& part, const NodeFields& from, const JoinedIds& fromFirst,
  NodeFields& to, const JoinedIds& toFirst)
{
  if (from.fieldCount() == 0)
  {
    return;
  }
  for (VertexId v = 0; v < part.vertexIdEnd(); ++v)
  {
    copyVertexValues(from, fromFirst.vertex + v, to, toFirst.vertex + v);
  }
  for (EdgeId e = 0; e < part.edgeIdEnd(); ++e)
  {
    copyEdgeValues(from, fromFirst.edge + e, to, toFirst.edge + e);
  }
}
} // namespace

namespace detail
{
std::vector<int> partOfTriangles(const CurvedMesh& mesh, int& parts)
{
  std::vector<VertexId> root(mesh.vertexIdEnd());
  for (std::size_t v = 0; v < root.size(); ++v)
  {
    root[v] = static_cast<VertexId>(v);
  }
  auto find = [&root](VertexId v)
  {
    while (root[v] != v)
    {
      root[v] = root[root[v]];
      v = root[v];
    }
    return v;
  };
  const std::vector<TriangleId> triangles = mesh.triangleIds();
  for (const TriangleId t : triangles)
  {
    const std::array<VertexId, 3>& v = mesh.triangle(t).v;
    root[find(v[1])] = find(v[0]);
    root[find(v[2])] = find(v[0]);
  }
  std::vector<int> partOfRoot(root.size(), -1);
  std::vector<int> part(triangles.size());
  parts = 0;
  for (std::size_t j = 0; j < part.size(); ++j)
  {
    int& p = partOfRoot[find(mesh.triangle(triangles[j]).v[0])];
    if (p < 0)
    {
      p = parts++;
    }
    part[j] = p;
  }
  return part;
}

std::vector<ObjectPart> splitIntoParts(
  const CurvedMesh& mesh, const std::vector<int>& partOf, int parts, std::vector<VertexId>& local)
{
  std::vector<ObjectPart> result(parts);
  const std::vector<TriangleId> ids = mesh.triangleIds(); // partOf[j] is triangle ids[j]'s
  std::vector<int> partOfVertex(mesh.vertexIdEnd(), -1);
  for (std::size_t j = 0; j < ids.size(); ++j)
  {
    result[partOf[j]].triangles.push_back(ids[j]);
    for (const VertexId v : mesh.triangle(ids[j]).v)
    {
      partOfVertex[v] = partOf[j];
    }
  }
  // Vertices numbered in each part in ascending order, as canonicalMeshInput numbers them:
  // an object is then stepped the same whether it is alone in its mesh or not.
  local.assign(mesh.vertexIdEnd(), NoId);
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    const int p = partOfVertex[v];
    if (p >= 0)
    {
      local[v] = static_cast<VertexId>(result[p].vertices.size());
      result[p].vertices.push_back(v);
    }
  }
  return result;
}

void partInput(ObjectPart& part, const CurvedMesh& whole, const std::vector<VertexId>& local)
{
  part.input = meshInputOf(whole, part.vertices, part.triangles, local);
  for (VertexBoundaryTag& tag : part.input.vertexBoundary)
  {
    if (tag.isBoundary())
    {
      const auto known = std::find(part.loops.begin(), part.loops.end(), tag.loop);
      const int loop = static_cast<int>(known - part.loops.begin());
      if (known == part.loops.end())
      {
        part.loops.push_back(tag.loop);
      }
      tag.loop = loop;
    }
  }
}

void buildPart(ObjectPart& part, const CurvedMesh& whole, const NodeFields& fields)
{
  part.mesh = CurvedMesh::fromTriangles(part.input);
  part.mesh.setValidityOptions(whole.validityOptions());
  part.input = MeshInput();
  if (fields.fieldCount() == 0)
  {
    return;
  }
  part.fields = emptyFieldsLike(fields);
  for (std::size_t k = 0; k < part.triangles.size(); ++k)
  {
    const TriangleId from = part.triangles[k];
    const TriangleId t = static_cast<TriangleId>(k); // fromTriangles numbers in order
    for (int i = 0; i < 3; ++i)
    {
      copyVertexValues(fields, whole.triangle(from).v[i], part.fields, part.mesh.triangle(t).v[i]);
    }
    copyTriangleEdgeValues(whole, from, fields, part.mesh, t, part.fields);
  }
}

void joinParts(std::vector<ObjectPart>& parts, CurvedMesh& mesh, NodeFields& fields,
  const ParallelFor& parallelFor)
{
  std::vector<const CurvedMesh*> meshes;
  std::vector<std::vector<int>> loops;
  for (ObjectPart& part : parts)
  {
    if (!part.status.isOk()) // a failed part stops before its canonical numbering
    {
      canonicalize(part.mesh, part.fields);
    }
    meshes.push_back(&part.mesh);
    loops.push_back(part.loops);
  }
  CurvedMeshBuilder(mesh).sideBySideFrom(meshes, loops, parallelFor);
  fields = emptyFieldsLike(parts.empty() ? NodeFields() : parts.front().fields);
  if (fields.fieldCount() == 0)
  {
    return;
  }
  JoinedIds first;
  for (const ObjectPart& part : parts)
  {
    copyFieldRanges(part.mesh, part.fields, JoinedIds(), fields, first);
    first = first.after(part.mesh);
  }
}

void prepareKeptPart(ObjectPart& part, const NodeFields& fields, const JoinedIds& first)
{
  part.report = StepReport();
  part.status = Status::ok();
  part.boxes.clear();
  part.ownLoops = Status::ok();
  part.failingLoop = -1;
  part.keepable = false;
  part.fields = emptyFieldsLike(fields);
  copyFieldRanges(part.mesh, fields, first, part.fields, JoinedIds());
}

bool loopsInVertexOrder(const CurvedMesh& mesh)
{
  int next = 0;
  for (VertexId v = 0; v < mesh.vertexIdEnd(); ++v)
  {
    const VertexBoundaryTag& tag = mesh.vertex(v).boundary;
    if (tag.isBoundary() && tag.loop >= next)
    {
      if (tag.loop != next)
      {
        return false;
      }
      ++next;
    }
  }
  return true;
}

int loopCountOfParts(const std::vector<ObjectPart>& parts)
{
  int count = 0;
  for (const ObjectPart& part : parts)
  {
    for (const int loop : part.loops)
    {
      count = std::max(count, loop + 1);
    }
  }
  return count;
}

} // namespace detail
} // namespace bezmesh

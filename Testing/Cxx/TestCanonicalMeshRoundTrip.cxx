// SPDX-License-Identifier: BSD-3-Clause
// canonicalMesh(m) is what a frame gives back: MeshFromGrid(GridFromMesh(m)), in memory and
// through a .vtu file, has the same records bit for bit, for a triangulated mesh and for
// the compacted mesh after a simulation step (whose numbering differs from fromTriangles').
#include "vtkBezmeshConversion.h"

#include "Geometry/Shapes.h"
#include "Mesh/CanonicalMesh.h"
#include "Operations/Triangulate.h"
#include "Simulation/Simulation.h"

#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
bool check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
  }
  return condition;
}

bezmesh::CurvedMesh twoObjects()
{
  bezmesh::Boundary boundary{
    bezmesh::BoundaryLoop{ { bezmesh::circleSpline(bezmesh::Point2(0.0, 0.0), 1.0, 12) } },
    bezmesh::rectangleLoop(bezmesh::Point2(2.0, -1.0), bezmesh::Point2(4.0, 1.0), 3, 2) };
  bezmesh::TriangulationSettings settings;
  settings.refinement.maxSize = 0.4;
  return bezmesh::triangulate(boundary, settings).mesh;
}

bezmesh::CurvedMesh afterSteps(int steps)
{
  bezmesh::SimulationSettings settings;
  settings.dt = 0.2;
  settings.coarsenEvery = 2;
  bezmesh::MeshSimulation simulation(twoObjects(), settings);
  const bezmesh::ShearField shear(1.0);
  for (int s = 0; s < steps; ++s)
  {
    if (!simulation.advance(shear).status.isOk())
    {
      return bezmesh::CurvedMesh();
    }
  }
  return simulation.mesh();
}

// The mesh with its first flippable edge flipped (a flip keeps ids and turns the edge, so
// the numbering is no longer the one a frame gives back).
bezmesh::CurvedMesh flippedOnce(bezmesh::CurvedMesh mesh)
{
  for (const bezmesh::EdgeId e : mesh.edgeIds())
  {
    if (mesh.flipEdge(e).done())
    {
      break;
    }
  }
  return mesh;
}

bool sameAsFrame(const bezmesh::CurvedMesh& mesh, const std::string& name, const std::string& file)
{
  bool ok = check(mesh.triangleCount() > 0, name + ": a mesh");
  const bezmesh::CurvedMesh canonical = bezmesh::canonicalMesh(mesh);
  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkBezmeshConversion::GridFromMesh(mesh);
  bezmesh::CurvedMesh converted;
  std::string error;
  ok &= check(vtkBezmeshConversion::MeshFromGrid(grid, converted, error), name + ": " + error);
  std::string why;
  ok &= check(bezmesh::identicalRecords(canonical, converted, &why), name + " in memory: " + why);

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(grid);
  ok &= check(writer->Write() == 1, name + ": write " + file);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  bezmesh::CurvedMesh read;
  ok &= check(vtkBezmeshConversion::MeshFromGrid(reader->GetOutput(), read, error), name + ": " + error);
  ok &= check(bezmesh::identicalRecords(canonical, read, &why), name + " through a file: " + why);
  // And a canonical mesh is its own frame.
  bezmesh::CurvedMesh again;
  vtkBezmeshConversion::MeshFromGrid(vtkBezmeshConversion::GridFromMesh(canonical), again, error);
  ok &= check(bezmesh::identicalRecords(canonical, again, &why), name + " canonical: " + why);
  return ok;
}
}

int TestCanonicalMeshRoundTrip(int argc, char* argv[])
{
  std::string directory = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      directory = argv[i + 1];
    }
  }
  bool ok = sameAsFrame(twoObjects(), "triangulated", directory + "/TestCanonicalMesh0.vtu");
  const bezmesh::CurvedMesh stepped = afterSteps(3);
  std::string why;
  ok &= check(bezmesh::identicalRecords(stepped, bezmesh::canonicalMesh(stepped), &why),
    "a simulation step ends with a canonical mesh: " + why);
  ok &= sameAsFrame(stepped, "after 3 steps", directory + "/TestCanonicalMesh3.vtu");
  const bezmesh::CurvedMesh flipped = flippedOnce(stepped);
  ok &= check(!bezmesh::identicalRecords(flipped, bezmesh::canonicalMesh(flipped), &why),
    "a flipped mesh is not canonical by itself (else this test proves little)");
  ok &= sameAsFrame(flipped, "after a flip", directory + "/TestCanonicalMesh4.vtu");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBezmeshInputValidity.h"

#include "vtkBezmeshConversion.h"

#include "Operations/FieldTransfer.h"
#include "Predicates/TriangleValidity.h"

#include <sstream>
#include <string>

bool vtkBezmeshInputValidity::CertifyEveryCell(const bezmesh::CurvedMesh& mesh, std::string& error)
{
  const std::vector<bezmesh::TriangleId> triangles = mesh.triangleIds();
  for (std::size_t cell = 0; cell < triangles.size(); ++cell)
  {
    // The fast decision first; the whole certificate only for the message.
    bezmesh::ValidityCertificate certificate;
    try
    {
      if (mesh.isCertifiedValid(triangles[cell]))
      {
        continue;
      }
      certificate = mesh.certify(triangles[cell]);
    }
    catch (const bezmesh::InputError& e)
    {
      error = "cell " + std::to_string(cell) + " cannot be certified: " + e.what();
      return false;
    }
    std::ostringstream message;
    message.precision(6);
    message << "cell " << cell;
    if (certificate.validity == bezmesh::Validity::Invalid)
    {
      message << " is invalid: det J <= " << certificate.upperBound << " at ("
              << certificate.minimumPoint.x() << ", " << certificate.minimumPoint.y()
              << "), certified";
    }
    else
    {
      message << " is undecided: det J lies between " << certificate.lowerBound << " and "
              << certificate.upperBound << " after " << certificate.subTrianglesExamined
              << " sub-triangles, the certificate's budget";
    }
    error = message.str();
    return false;
  }
  return true;
}

bool vtkBezmeshInputValidity::ReadCertifiedMesh(vtkUnstructuredGrid* input,
  const char* treatment, bezmesh::CurvedMesh& mesh, bezmesh::NodeFields* fields,
  std::string& error)
{
  bezmesh::CurvedMesh read;
  bezmesh::NodeFields readFields;
  std::string why;
  const bool converted = fields ? vtkBezmeshConversion::MeshFromGrid(input, read, readFields, why)
                                : vtkBezmeshConversion::MeshFromGrid(input, read, why);
  if (converted)
  {
    // What MeshFromGrid leaves to the mesh's own check: each vertex's star one fan, the
    // tagged edges C1 B-splines (its validity check is CertifyEveryCell's, below).
    bezmesh::MeshCheckOptions consistency;
    consistency.checkValidity = false;
    consistency.checkDelaunay = false;
    const bezmesh::MeshCheckReport report = read.check(consistency);
    if (!report.valid)
    {
      why = report.messages.empty() ? std::string("CurvedMesh::check fails") : report.messages[0];
    }
  }
  if (!converted || !why.empty())
  {
    error = "not a Bezmesh mesh: " + why;
    return false;
  }
  if (!CertifyEveryCell(read, why))
  {
    error = "refused: " + why + " (only a mesh of certified valid cells is " + treatment + ")";
    return false;
  }
  mesh = std::move(read);
  if (fields)
  {
    *fields = std::move(readFields);
  }
  return true;
}

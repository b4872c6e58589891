#include "vtkBezmeshInputValidity.h"

#include "Predicates/TriangleValidity.h"

#include <sstream>

bool vtkBezmeshInputValidity::CertifyEveryCell(const bezmesh::CurvedMesh& mesh, std::string& error)
{
  const std::vector<bezmesh::TriangleId> triangles = mesh.triangleIds();
  for (std::size_t cell = 0; cell < triangles.size(); ++cell)
  {
    // The fast decision first; the whole certificate only for the message.
    if (mesh.isCertifiedValid(triangles[cell]))
    {
      continue;
    }
    const bezmesh::ValidityCertificate certificate = mesh.certify(triangles[cell]);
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

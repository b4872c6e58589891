/**
 * @class   vtkBezmeshInputValidity
 * @brief   The certified validity of a mesh a filter is given, checked before it works on it.
 *
 * Private to the module. The filters that change a mesh (vtkBezierFlowAdvector,
 * vtkBezierMeshMaintenance) keep every element certified valid; they can do so only from
 * a mesh whose elements are all certified valid, so they refuse any other, naming the
 * first cell at fault.
 */
#ifndef vtkBezmeshInputValidity_h
#define vtkBezmeshInputValidity_h

#include "Mesh/CurvedMesh.h"

#include <string>

class vtkBezmeshInputValidity
{
public:
  /**
   * True when every triangle of `mesh` is certified valid (det J > 0 on the whole element,
   * proved within the mesh's validity options). Otherwise false, with `error` naming the
   * first triangle in id order that is not, as the cell it came from (triangle c is cell c
   * of the grid vtkBezmeshConversion::MeshFromGrid read), and why: certified invalid (the
   * value of det J at a point where it is <= 0) or undecided (the certificate's bounds when
   * its budget ran out).
   */
  static bool CertifyEveryCell(const bezmesh::CurvedMesh& mesh, std::string& error);
};

#endif

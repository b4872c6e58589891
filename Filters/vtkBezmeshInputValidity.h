// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBezmeshInputValidity
 * @brief   The certified validity of a mesh a filter is given, checked before it works on it.
 *
 * Private to the module. The filters that change a mesh (vtkBezierFlowAdvector,
 * vtkBezierMeshMaintenance, vtkBezierMeshSimulation) and bezmesh's restart keep every
 * element certified valid; they can do so only from a mesh whose elements are all
 * certified valid, so they refuse any other, naming the first cell at fault.
 */
#ifndef vtkBezmeshInputValidity_h
#define vtkBezmeshInputValidity_h

#include "Mesh/CurvedMesh.h"

#include <string>

namespace bezmesh
{
class NodeFields;
}
class vtkUnstructuredGrid;

class vtkBezmeshInputValidity
{
public:
  /**
   * The mesh of `input` (vtkBezmeshConversion::MeshFromGrid, with its point fields when
   * `fields` is given), consistent (CurvedMesh::check: topology and boundary tags) and every
   * cell certified valid (CertifyEveryCell). Otherwise false,
   * `mesh` and `fields` untouched, and `error` completes "The input is ": "not a Bezmesh
   * mesh: <why>", or "refused: <CertifyEveryCell's message> (only a mesh of certified valid
   * cells is <treatment>)", `treatment` naming what the caller does (e.g. "advected").
   */
  static bool ReadCertifiedMesh(vtkUnstructuredGrid* input, const char* treatment,
    bezmesh::CurvedMesh& mesh, bezmesh::NodeFields* fields, std::string& error);

  /**
   * True when every triangle of `mesh` is certified valid (det J > 0 on the whole element,
   * proved within the mesh's validity options). Otherwise false, with `error` naming the
   * first triangle in id order that is not, as the cell it came from (triangle c is cell c
   * of the grid vtkBezmeshConversion::MeshFromGrid read), and why: certified invalid (the
   * value of det J at a point where it is <= 0), undecided (the certificate's bounds when
   * its budget ran out) or not certifiable (det J overflows).
   */
  static bool CertifyEveryCell(const bezmesh::CurvedMesh& mesh, std::string& error);
};

#endif

# SPDX-License-Identifier: BSD-3-Clause
"""The README's Python pipeline, CellsPipeline.cxx's in Python: six red blood cells in a
3 x 2 grid, meshed with certified curved quadratic triangles and written to a .vtu file.
Runs in any Python that imports the VTK Bezmesh was built against (on Debian, python3 or
pvpython) with the package bezmesh on PYTHONPATH (<prefix>/lib/python3.X/site-packages
of an install, or the same folder of the build tree).

Usage: python3 cells_pipeline.py [FILE]   (default cells.vtu)
Prints the file name, the number of triangles and the smallest certified det J of the
mesh; raises when the mesh is empty or cannot be written.
"""

import sys

from bezmesh import vtkBezmeshArrays, vtkBSplineBoundarySource, vtkQuadraticBezierTriangulator
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

file_name = sys.argv[1] if len(sys.argv) > 1 else "cells.vtu"

cells = vtkBSplineBoundarySource()
cells.SetShapeToRedBloodCell()
cells.SetNumberOfCopies(3, 2)
mesh = vtkQuadraticBezierTriangulator()
mesh.SetInputConnection(cells.GetOutputPort())
mesh.ComputeQualityOn()  # adds vtkBezierMeshQuality's arrays
writer = vtkXMLUnstructuredGridWriter()
writer.SetInputConnection(mesh.GetOutputPort())
writer.SetFileName(file_name)
if not writer.Write():
    raise RuntimeError(f"cells_pipeline: cannot write {file_name}")

grid = mesh.GetOutput()
min_jacobian = grid.GetCellData().GetArray(vtkBezmeshArrays.MinJacobian)
if grid.GetNumberOfCells() == 0 or min_jacobian is None:
    raise RuntimeError("cells_pipeline: the mesh is empty or has no quality arrays")
print(f"{file_name}: {grid.GetNumberOfCells()} quadratic triangles, "
      f"certified min det J {min_jacobian.GetRange()[0]:g}")

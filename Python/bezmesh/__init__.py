# SPDX-License-Identifier: BSD-3-Clause
"""Bezmesh's VTK filters in Python: curved (quadratic Bezier) moving meshes bounded by
quadratic B-splines.

    from bezmesh import vtkBSplineBoundarySource, vtkQuadraticBezierTriangulator

The classes are VTK classes of the VTK this Python imports as vtkmodules (the one Bezmesh
was built against): vtkBSplineBoundarySource, vtkQuadraticBezierTriangulator,
vtkBezierMeshQuality, vtkBezierFlowAdvector, vtkBezierMeshMaintenance and
vtkBezierMeshSimulation, with the array names of vtkBezmeshArrays and the flow and
integrator values of vtkBezmeshFlowTypes.
"""

from .BezmeshFilters import *  # noqa: F401,F403

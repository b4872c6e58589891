# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the installed plugin: loads it from the install prefix, meshes one cell
(Source -> Triangulator with the plugin's defaults), and checks that the module's library
this process loaded is the one in the prefix (the plugin's RPATH), not the build's.
A failing check raises: pvbatch 5.11 crashes on sys.exit.

  pvbatch TestInstalledPlugin.py <installed plugin> <prefix> <module library file name>
"""
import os
import sys

from paraview import simple


class TestFailure(Exception):
    pass


plugin, prefix, module_library = sys.argv[1:4]
simple.LoadPlugin(plugin)
source = simple.BSplineBoundarySource()
mesh = simple.QuadraticBezierTriangulator(Input=source)
mesh.UpdatePipeline()
triangles = mesh.GetDataInformation().GetNumberOfCells()
if triangles <= 0:
    raise TestFailure("the installed plugin's triangulator gave %d cells" % triangles)

with open("/proc/self/maps") as maps:
    loaded = sorted({line.split()[-1] for line in maps if module_library in line})
inside = os.path.realpath(prefix) + os.sep
if not loaded or any(not os.path.realpath(path).startswith(inside) for path in loaded):
    raise TestFailure("%s loaded from %s, not from %s" % (module_library, loaded, prefix))
print("installed plugin: %d triangles; %s from %s" % (triangles, module_library, loaded[0]))

# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of collisions across processes: two objects split over the processes by the
source's pieces (one each), Source -> Triangulator -> Simulation.

  pvbatch TestBezmeshPluginCollisions.py <plugin> <reference.json> write
      one process: writes its outcomes to reference.json
  mpirun -np 2 pvbatch --symmetric TestBezmeshPluginCollisions.py <plugin> <reference.json> check
      every process runs the script on its own piece and checks its outcomes against the
      reference: the same failure, with the same message, on every process

Cases: two circles driven into each other by a formula flow fail the step at which they
meet (t = 0.2); two ellipses whose control boxes overlap but whose curves stay apart,
carried by a uniform flow, do not fail.
"""
import os
import sys

from paraview.simple import LoadPlugin
from paraview import servermanager

plugin, referencePath, mode = sys.argv[1:4]
LoadPlugin(plugin)
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from BezmeshPluginTestSupport import TestFailure, build_pipeline, require, serial_reference
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

module = servermanager.vtkProcessModule.GetProcessModule()
processes = module.GetNumberOfLocalPartitions()
rank = module.GetPartitionId()
require((mode == "write" and processes == 1) or (mode == "check" and processes == 2),
        "mode %s with %d processes" % (mode, processes))

source, triangulator, simulation, quality = build_pipeline(copies=(2, 1))
source.Shape = "Circle"
source.Radius = 1.0
source.NumberOfControlPoints = 12
simulation.TimeStep = 0.02
simulation.EndTime = 1.0
simulation.NumberOfTimeSteps = 50

errors = []


@calldata_type(VTK_STRING)
def on_error(caller, event, text):
    errors.append(text or "")


simulation.GetClientSideObject().AddObserver(vtkCommand.ErrorEvent, on_error)


def outcome(t):
    """The simulation's error at time t (the text after vtkErrorMacro's prefix), or None,
    with the cells of this process's output."""
    del errors[:]
    simulation.UpdatePipeline(t)
    cells = simulation.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
    if not errors:
        return None, cells
    text = errors[-1]
    return text[text.find("The step from"):].strip(), cells


results = {}
# Centres 2.4 apart, 0.4 between the curves; objects left of x = 0 move right, the others
# left, at speed 1.
source.Center = [-1.2, 0.0]
source.CopySpacing = [2.4, 0.0]
simulation.FlowType = "Formula"
simulation.UFormula = "-x/abs(x)"
simulation.VFormula = "0"
message, cells = outcome(0.5)
require(message is not None and "collide" in message, "process %d: no collision: %r" % (rank, message))
require(cells == 0, "process %d: %d cells after a failed step" % (rank, cells))
results["collision"] = message
print("process %d: %s" % (rank, message))
# The cache stays at the last valid step: t = 0.18 is served without a failure, with this
# process's objects (both for one process, one each for two).
message, cells = outcome(0.18)
require(message is None and cells > 0, "process %d at t = 0.18: %r, %d cells" % (rank, message, cells))
objects = simulation.GetClientSideObject().GetOutputDataObject(0).GetFieldData().GetArray(
    "ObjectAreas").GetNumberOfTuples()
require(objects == 2 // processes, "process %d holds %d objects" % (rank, objects))

# Parallel ellipses (semi-axes 2 and 0.5, at 45 degrees) 2 apart along x: 0.41 between the
# curves, while their control boxes overlap by 0.9.
source.Shape = "Ellipse"
source.SemiAxes = [2.0, 0.5]
source.Rotation = 45.0
source.Center = [0.0, 0.0]
source.CopySpacing = [2.0, 0.0]
simulation.FlowType = "Uniform"
simulation.Velocity = [1.0, 0.5]
message, cells = outcome(0.3)
require(message is None and cells > 0, "process %d: the near miss failed: %r" % (rank, message))
results["near miss"] = message

reference = serial_reference(mode, referencePath, results, "TestBezmeshPluginCollisions")
if reference is not None:
    for case, expected in reference.items():
        require(results[case] == expected, "process %d, %s: %r\nthe single process's: %r" %
                (rank, case, results[case], expected))
    print("TestBezmeshPluginCollisions: process %d agrees with the single process" % rank)

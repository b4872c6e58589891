# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Bezmesh plugin: loads it, builds Source -> Triangulator -> Simulation
with the plugin's defaults, plays a few time steps, checks every cell valid and the time
honored, and compares a screenshot with the baseline.

  pvbatch TestBezmeshPlugin.py <plugin> <baseline dir> <output dir>
"""
import os
import sys

from paraview.simple import (CreateRenderView, GetAnimationScene, LoadPlugin, SaveScreenshot, Show)

plugin, baselineDir, outputDir = sys.argv[1:4]
LoadPlugin(plugin)
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from BezmeshPluginTestSupport import (TestFailure, build_pipeline, check_every_cell_valid,
                                      check_time_honored, fetch, require)

source, triangulator, simulation, quality = build_pipeline()

# The advertised times: the defaults StartTime 0, EndTime 1, 100 intervals.
times = list(simulation.TimestepValues)
require(len(times) == 101 and times[0] == 0.0 and times[-1] == 1.0,
        "TimestepValues: %d values from %s to %s" % (len(times), times[:1], times[-1:]))

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
require(scene.EndTime == 1.0, "animation end time %s" % scene.EndTime)

# Play the first steps, as ParaView's Play does: the scene's time drives the pipeline.
initial = None
for t in times[:4]:
    scene.AnimationTime = t
    quality.UpdatePipeline(t)
    data = fetch(quality, t)
    check_every_cell_valid(data)
    check_time_honored(simulation, data, t)
    if initial is None:
        initial = data.GetBounds()
    print("t = %.2f: %d cells, x in [%.4f, %.4f]" % (t, data.GetNumberOfCells(), *data.GetBounds()[:2]))

# A later, off-grid time: the simulation steps on from its cache and takes a partial step.
t = 0.305
quality.UpdatePipeline(t)
data = fetch(quality, t)
check_every_cell_valid(data)
check_time_honored(simulation, data, t)
# The default Shear u = (y, 0) maps the unit circle to an ellipse whose x extent is
# sqrt(1 + t^2) (the maximum of cos s + t sin s); the mesh's control points bound it.
b = data.GetBounds()
require(abs(b[1] - (1 + t * t) ** 0.5) < 2e-3 and abs(b[0] + (1 + t * t) ** 0.5) < 2e-3,
        "sheared x extent [%r, %r], expected +-%r" % (b[0], b[1], (1 + t * t) ** 0.5))
require(b[1] - initial[1] > 0.04, "the default flow did not move the shape visibly")

# The other filters' proxies: one Uniform step of the Advector (u = (1, 0), dt = 0.5: the
# mesh shifts by exactly 0.5, RK4 being exact for a constant field), the Maintenance and the
# Quality; and the Data Set flow from the optional Flow Data input (u = (1, 0) on a plane).
from paraview import simple
advector = simple.BezierFlowAdvector(Input=triangulator, FlowType="Uniform", TimeStep=0.5)
maintenance = simple.BezierMeshMaintenance(Input=advector)
checked = simple.BezierMeshQuality(Input=maintenance)
checked.UpdatePipeline()
moved = fetch(checked, 0.0)
check_every_cell_valid(moved)
start = fetch(triangulator, 0.0).GetBounds()
require(abs(moved.GetBounds()[0] - start[0] - 0.5) < 1e-12 and abs(moved.GetBounds()[1] - start[1] - 0.5) < 1e-12,
        "uniform step: x bounds %s, from %s" % (moved.GetBounds()[:2], start[:2]))
require(moved.GetFieldData().GetArray("Time").GetValue(0) == 0.5, "advector Time")
plane = simple.Plane(Origin=[-3, -3, 0], Point1=[3, -3, 0], Point2=[-3, 3, 0], XResolution=6, YResolution=6)
field = simple.Calculator(Input=plane, ResultArrayName="u", Function="iHat")
datasetAdvector = simple.BezierFlowAdvector(Input=triangulator, FlowData=field, FlowType="Data Set",
                                            VectorArrayName="u", TimeStep=0.25)
datasetAdvector.UpdatePipeline()
shifted = fetch(datasetAdvector, 0.0).GetBounds()
require(abs(shifted[0] - start[0] - 0.25) < 1e-12, "data set flow: x bounds %s" % (shifted[:2],))

# Curved cells drawn curved: the filters' Representation hint picks the plugin's
# representation, whose Nonlinear Subdivision Level defaults to 3.
view = CreateRenderView()
view.ViewSize = [400, 400]
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
view.UseColorPaletteForBackground = 0
view.ViewTime = t
display = Show(simulation, view)
require(display.GetXMLName() == "BezmeshCurvedRepresentation",
        "default representation %s" % display.GetXMLName())
require(display.NonlinearSubdivisionLevel == 3,
        "NonlinearSubdivisionLevel %d" % display.NonlinearSubdivisionLevel)
display.Representation = "Surface With Edges"
display.DiffuseColor = [0.85, 0.55, 0.45]
display.AmbientColor = [0.85, 0.55, 0.45]
display.EdgeColor = [0.1, 0.1, 0.3]
display.ColorArrayName = ["POINTS", ""]
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting


def compare_screenshot(name, focalPoint, parallelScale):
    """Saves the view to <output dir>/<name>-screenshot.png and compares it with the baseline
    <name>.png (vtkTesting writes its own <name>.png and <name>.diff.png to the output dir)."""
    view.CameraPosition = [focalPoint[0], focalPoint[1], 10.0]
    view.CameraFocalPoint = [focalPoint[0], focalPoint[1], 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = parallelScale
    image = os.path.join(outputDir, name + "-screenshot.png")
    SaveScreenshot(image, view, ImageResolution=[400, 400])
    reader = vtkPNGReader()
    reader.SetFileName(image)
    testing = vtkTesting()
    for arg in ("-V", os.path.join(baselineDir, name + ".png"), "-T", outputDir):
        testing.AddArgument(arg)
    # VTK's usual threshold for its image difference: anti-aliasing and driver noise pass;
    # a shape that moved does not, nor (in the close-up) a curved edge drawn straight or
    # as two segments (Nonlinear Subdivision Level 0 or 1).
    if testing.RegressionTest(reader, 10.0) != vtkTesting.PASSED:
        raise TestFailure("the screenshot %s differs from its baseline in %s" % (image, baselineDir))


# The whole sheared circle, and a close-up of its curved boundary near the rightmost point.
compare_screenshot("TestBezmeshPlugin", (0.0, 0.0), 1.15)
compare_screenshot("TestBezmeshPlugin-Boundary", (1.02, 0.3), 0.06)
print("TestBezmeshPlugin: passed")

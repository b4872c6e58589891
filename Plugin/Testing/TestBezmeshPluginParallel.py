# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch test of the Bezmesh plugin split across ranks by pieces: four circles (the
source's 2 x 2 copies) through Source -> Triangulator -> Simulation, played to a few times.

  pvbatch TestBezmeshPluginParallel.py <plugin> <reference.json> write
      serial run: writes the per-object results to reference.json
  mpirun -np 2 pvbatch TestBezmeshPluginParallel.py <plugin> <reference.json> check
      each rank meshes and moves whole objects (piece p of n gets loops [p L / n, (p + 1) L / n));
      the gathered result is checked against the serial one
"""
import os
import sys

from paraview.simple import GetAnimationScene, LoadPlugin
from paraview import servermanager

plugin, referencePath, mode = sys.argv[1:4]
LoadPlugin(plugin)
sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from BezmeshPluginTestSupport import (TestFailure, build_pipeline, check_every_cell_valid,
                                      check_time_honored, fetch, object_summary, require,
                                      serial_reference)

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
require((mode == "write" and ranks == 1) or (mode == "check" and ranks == 2),
        "mode %s with %d ranks" % (mode, ranks))
LOOPS = 4
# Whole loops per rank, as vtkBSplineBoundarySource splits them.
loopsOf = [list(range(LOOPS * r // ranks, LOOPS * (r + 1) // ranks)) for r in range(ranks)]

source, triangulator, simulation, quality = build_pipeline(copies=(2, 2))
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()

results = {}
for t in (0.0, 0.01, 0.02, 0.05):
    scene.AnimationTime = t
    quality.UpdatePipeline(t)
    gathered = fetch(quality, t)
    check_every_cell_valid(gathered)
    counts = [None] * LOOPS
    areas = [None] * LOOPS
    for rank in range(ranks):
        piece = fetch(quality, t, rank) if ranks > 1 else gathered
        check_time_honored(simulation, piece, t)
        localCounts, localAreas = object_summary(piece)
        require(len(localCounts) == len(loopsOf[rank]) and len(localAreas) == len(loopsOf[rank]),
                "rank %d has %d objects (%d areas), expected loops %s" %
                (rank, len(localCounts), len(localAreas), loopsOf[rank]))
        for k, loop in enumerate(loopsOf[rank]):
            counts[loop] = localCounts[k]
            areas[loop] = localAreas[k]
    require(sum(counts) == gathered.GetNumberOfCells(),
            "pieces hold %d cells, the gathered grid %d" % (sum(counts), gathered.GetNumberOfCells()))
    results["%g" % t] = {"cells": counts, "areas": areas}
    print("t = %g: cells per object %s, areas %s" % (t, counts, ["%.15f" % a for a in areas]))

reference = serial_reference(mode, referencePath, results, "TestBezmeshPluginParallel")
if reference is not None:
    for key, expected in reference.items():
        got = results[key]
        require(got["cells"] == expected["cells"],
                "t = %s: cells per object %s, serial %s" % (key, got["cells"], expected["cells"]))
        for loop, (a, b) in enumerate(zip(got["areas"], expected["areas"])):
            # The source gives both runs each loop bit for bit, and each object gets the same
            # cells; its nodes differ only in the last bits (1-2 ulp, measured: the
            # triangulator's arithmetic depends on the other loops it meshes with), so the
            # areas agree to ~1e-15 relative. 1e-12 leaves room for that rounding and fails
            # on any real difference (a cell more or less changes an area by ~1e-3).
            require(abs(a - b) <= 1e-12 * abs(b),
                    "t = %s, object %d: area %.17g, serial %.17g" % (key, loop, a, b))
    print("TestBezmeshPluginParallel: %d ranks agree with the serial run" % ranks)

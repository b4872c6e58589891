# SPDX-License-Identifier: BSD-3-Clause
"""Shared by the plugin's pvbatch tests: the pipeline Source -> Triangulator -> Simulation
with the plugin's defaults, and checks that raise (pvbatch 5.11 crashes on sys.exit)."""
import json

from paraview import servermanager, simple


class TestFailure(Exception):
    pass


def require(condition, message):
    if not condition:
        raise TestFailure(message)


def build_pipeline(copies=(1, 1)):
    # The plugin's proxies, which LoadPlugin added to paraview.simple.
    source = simple.BSplineBoundarySource()
    source.NumberOfCopies = list(copies)
    triangulator = simple.QuadraticBezierTriangulator(Input=source)
    simulation = simple.BezierMeshSimulation(Input=triangulator)
    quality = simple.BezierMeshQuality(Input=simulation)
    return source, triangulator, simulation, quality


def serial_reference(mode, path, results, test):
    """The reference of a parallel test: in mode "write" (one process) `results` are written
    to path and None is returned; in mode "check", the results the serial run wrote."""
    if mode == "write":
        with open(path, "w") as f:
            json.dump(results, f, indent=1)
        print("%s: reference written" % test)
        return None
    with open(path) as f:
        return json.load(f)


def field_value(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    require(array is not None, "field data %s is missing" % name)
    return array


def check_time_honored(proxy, data, t):
    """DATA_TIME_STEP, the data information's time and the Time field data all equal t."""
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    proxy.UpdatePipeline(t)  # up to date already; refreshes the proxy's data information
    info = proxy.GetDataInformation().DataInformation
    require(info.GetHasTime() and info.GetTime() == t,
            "data information time %s (has time %d) != requested %r" % (info.GetTime(), info.GetHasTime(), t))
    # Exact: the simulation reports the requested time itself, and a step lands on its grid time.
    time = field_value(data, "Time").GetValue(0)
    require(abs(time - t) <= 1e-12 * max(1.0, abs(t)), "field data Time %r != requested %r" % (time, t))
    local = proxy.GetClientSideObject().GetOutputDataObject(0)
    if local.GetInformation().Has(vtkDataObject.DATA_TIME_STEP()):
        dataTime = local.GetInformation().Get(vtkDataObject.DATA_TIME_STEP())
        require(dataTime == t, "DATA_TIME_STEP %r != requested %r" % (dataTime, t))


def check_every_cell_valid(data):
    """Every cell a quadratic triangle certified valid (the Quality filter's Valid == 1)."""
    require(data.GetNumberOfCells() > 0, "no cells")
    valid = data.GetCellData().GetArray("Valid")
    require(valid is not None, "cell data Valid is missing")
    # GetTuple1: gathered across ranks, the vtkSignedCharArray arrives as a vtkCharArray.
    bad = [c for c in range(data.GetNumberOfCells()) if valid.GetTuple1(c) != 1]
    require(not bad, "%d of %d cells not certified valid (first: cell %d, Valid %r, a %s)" %
            (len(bad), data.GetNumberOfCells(), bad[0] if bad else -1,
             valid.GetTuple1(bad[0]) if bad else None, valid.GetClassName()))
    types = set(data.GetCellType(c) for c in range(data.GetNumberOfCells()))
    require(types == {22}, "cell types %s, expected only VTK_QUADRATIC_TRIANGLE (22)" % types)


def object_summary(data):
    """Per ObjectId: number of cells; with the ObjectAreas field data (one area per loop)."""
    ids = data.GetCellData().GetArray("ObjectId")
    require(ids is not None, "cell data ObjectId is missing")
    counts = {}
    for c in range(data.GetNumberOfCells()):
        counts[ids.GetValue(c)] = counts.get(ids.GetValue(c), 0) + 1
    areas = field_value(data, "ObjectAreas")
    return [counts.get(k, 0) for k in range(max(counts) + 1)], \
        [areas.GetValue(k) for k in range(areas.GetNumberOfTuples())]


def fetch(proxy, t, rank=None):
    """The output at time t gathered on rank 0 (all ranks appended, or only `rank`'s piece).
    servermanager.Fetch updates without a time, which would ask the simulation for its
    StartTime; this is the same reduction, updated at t."""
    reducer = servermanager.filters.ReductionFilter(Input=proxy)
    if rank is None:
        reducer.PostGatherHelperName = "vtkAppendFilter"
    else:
        reducer.PassThrough = rank
    reducer.UpdatePipeline(t)
    info = reducer.GetDataInformation(0)
    fetcher = servermanager.filters.ClientServerMoveData(Input=reducer)
    fetcher.OutputDataType = info.GetDataSetType()
    fetcher.WholeExtent = info.GetExtent()[:]
    fetcher.UpdatePipeline(t)
    output = fetcher.GetClientSideObject().GetOutputDataObject(0)
    copy = output.NewInstance()
    copy.ShallowCopy(output)
    copy.UnRegister(None)
    simple.Delete(fetcher)
    simple.Delete(reducer)
    return copy

# SPDX-License-Identifier: BSD-3-Clause
"""Runs the README's Python pipeline (Examples/Installed/cells_pipeline.py) in this Python
and checks the mesh file it writes against what holds for six Evans-Fung red blood cells
in a 3 x 2 grid, whatever the triangulation's counts:

- the package bezmesh and the module's library come from FROM (the build tree, or an
  install prefix);
- six objects, each a disc: V - E + F = 1, every interior edge in two triangles, the
  boundary edges one closed loop;
- every boundary node within the fit's maximum error (6.1e-3 um for the default 24
  control points, vtkBSplineBoundarySource.h) of the exact outline around one of the six
  copy centres (10 i, 10 j);
- each object's area, the integral of det J over its triangles, equals the area its
  boundary edges enclose (Green's theorem on the quadratic pieces), is the same for the
  six copies, and is within 2 x error x perimeter of the exact area
  R0 pi (C0 / 2 + C2 / 8 + C4 / 16);
- every cell certified valid, its certified min det J positive and no larger than det J
  at its nodes and centroid; every logical angle at least the default bound 0.45 rad;
  the MinAngleDegrees array the logical cell's smallest angle;
- the pipeline printed the file's triangle count.
A failing check raises (pvpython 5.11 crashes on sys.exit).

Usage: TestCellsPipeline.py PIPELINE_SCRIPT OUTPUT_FOLDER FROM
"""

import contextlib
import io
import math
import os
import re
import runpy
import sys

# Evans-Fung constants and the triangulator's default angle bound (Filters/Kernel/Geometry
# /Shapes.h, vtkQuadraticBezierTriangulator.h), the fit's documented maximum error.
R0, C0, C2, C4 = 3.91, 0.81, 7.83, -4.39
FIT_ERROR = 6.1e-3
MINIMUM_ANGLE = 0.45
CENTRES = [(10.0 * i, 10.0 * j) for j in range(2) for i in range(3)]
# Nodes of a quadratic triangle: corners 0, 1, 2; mid-edge nodes 3 on (0, 1), 4 on (1, 2),
# 5 on (2, 0).
EDGES = ((0, 1, 3), (1, 2, 4), (2, 0, 5))


class TestFailure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise TestFailure(message)


def outline_point(phi):
    c = math.cos(phi)
    return R0 * c, 0.5 * math.sin(phi) * (C0 + C2 * c * c + C4 * c**4)


OUTLINE_SAMPLES = 4000
OUTLINE = [outline_point(2.0 * math.pi * k / OUTLINE_SAMPLES) for k in range(OUTLINE_SAMPLES)]


def distance_to_outline(x, y):
    """Distance from (x, y) to the exact outline about the origin: the nearest sample, then
    a golden-section search of the parameter between its neighbours."""
    k = min(range(OUTLINE_SAMPLES),
            key=lambda i: (OUTLINE[i][0] - x)**2 + (OUTLINE[i][1] - y)**2)
    step = 2.0 * math.pi / OUTLINE_SAMPLES

    def squared(phi):
        px, py = outline_point(phi)
        return (px - x)**2 + (py - y)**2

    low, high = (k - 1) * step, (k + 1) * step
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(60):
        a, b = high - ratio * (high - low), low + ratio * (high - low)
        if squared(a) < squared(b):
            high = b
        else:
            low = a
    return math.sqrt(squared(0.5 * (low + high)))


def outline_length():
    return sum(math.dist(OUTLINE[k - 1], OUTLINE[k]) for k in range(OUTLINE_SAMPLES))


def jacobian(nodes, u, v):
    """det J of the quadratic triangle through nodes at reference point (u, v) (2 A for a
    straight cell)."""
    w = 1.0 - u - v
    du = (1.0 - 4.0 * w, 4.0 * u - 1.0, 0.0, 4.0 * (w - u), 4.0 * v, -4.0 * v)
    dv = (1.0 - 4.0 * w, 0.0, 4.0 * v - 1.0, -4.0 * u, 4.0 * u, 4.0 * (w - v))
    xu = sum(d * p[0] for d, p in zip(du, nodes))
    yu = sum(d * p[1] for d, p in zip(du, nodes))
    xv = sum(d * p[0] for d, p in zip(dv, nodes))
    yv = sum(d * p[1] for d, p in zip(dv, nodes))
    return xu * yv - xv * yu


def cell_area(nodes):
    """The integral of det J over the reference triangle: det J is quadratic, so the
    edge-midpoint rule is exact."""
    return sum(jacobian(nodes, u, v) for u, v in ((0.5, 0.0), (0.5, 0.5), (0.0, 0.5))) / 6.0


def edge_green_integral(p0, mid, p2):
    """The integral of x dy - y dx along the quadratic edge p0 -> p2 through its mid-edge
    node mid (the curve's point at 1/2): for Bezier control points a, b, c it is
    2/3 (a x b + b x c) + 1/3 a x c."""
    b = (2.0 * mid[0] - 0.5 * (p0[0] + p2[0]), 2.0 * mid[1] - 0.5 * (p0[1] + p2[1]))

    def cross(p, q):
        return p[0] * q[1] - p[1] * q[0]

    return 2.0 / 3.0 * (cross(p0, b) + cross(b, p2)) + 1.0 / 3.0 * cross(p0, p2)


def logical_min_angle(a, b, c):
    angles = []
    for p, q, r in ((a, b, c), (b, c, a), (c, a, b)):
        u = (q[0] - p[0], q[1] - p[1])
        v = (r[0] - p[0], r[1] - p[1])
        angles.append(abs(math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1])))
    return min(angles)


def check_loaded_from(bezmesh, root):
    """The package and every library of the module this process loaded are under root."""
    inside = os.path.realpath(root) + os.sep
    check(os.path.realpath(bezmesh.__file__).startswith(inside),
          f"bezmesh imported from {bezmesh.__file__}, not from {root}")
    with open("/proc/self/maps") as maps:
        loaded = sorted({line.split()[-1] for line in maps if "BezmeshFilters" in line})
    check(len(loaded) == 2, f"expected the wrapped module and its library, loaded {loaded}")
    outside = [path for path in loaded if not os.path.realpath(path).startswith(inside)]
    check(not outside, f"{outside} loaded, not from {root}")
    return loaded


def read_grid(file_name):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(file_name)
    reader.Update()
    return reader.GetOutput()


def check_object(name, cells, points):
    """One object (its cells' node lists): a disc, its boundary on the outline about a copy
    centre; returns (its centre, its area, its boundary's largest distance from the outline)."""
    corners, mids = set(), {}
    for nodes in cells:
        corners.update(nodes[:3])
        for a, b, m in EDGES:
            ends, _ = mids.setdefault(nodes[m], [frozenset((nodes[a], nodes[b])), 0])
            check(ends == frozenset((nodes[a], nodes[b])),
                  f"{name}: mid-edge node {nodes[m]} on two different edges")
            mids[nodes[m]][1] += 1
    check(all(uses <= 2 for _, uses in mids.values()), f"{name}: an edge in three triangles")
    euler = len(corners) - len(mids) + len(cells)
    check(euler == 1, f"{name}: V - E + F = {euler}, not 1 (a disc)")

    # Boundary edges, oriented as their triangle (counter-clockwise) walks them.
    boundary = {}
    for nodes in cells:
        for a, b, m in EDGES:
            if mids[nodes[m]][1] == 1:
                check(nodes[a] not in boundary, f"{name}: the boundary branches at {nodes[a]}")
                boundary[nodes[a]] = (nodes[b], nodes[m])
    start = next(iter(boundary))
    loop, vertex = [], start
    while vertex in boundary and len(loop) < len(boundary):
        following, mid = boundary[vertex]
        loop.append((vertex, mid, following))
        vertex = following
        if vertex == start:
            break
    check(vertex == start and len(loop) == len(boundary),
          f"{name}: {len(boundary)} boundary edges, not one closed loop")

    boundary_nodes = {n for edge in loop for n in edge}
    cx = sum(points[n][0] for n in boundary_nodes) / len(boundary_nodes)
    cy = sum(points[n][1] for n in boundary_nodes) / len(boundary_nodes)
    centre = min(CENTRES, key=lambda c: math.dist(c, (cx, cy)))
    worst = max(distance_to_outline(points[n][0] - centre[0], points[n][1] - centre[1])
                for n in boundary_nodes)
    check(worst <= FIT_ERROR, f"{name}: a boundary node {worst:.3g} from the outline")

    area = sum(cell_area([points[n] for n in nodes]) for nodes in cells)
    enclosed = 0.5 * sum(edge_green_integral(points[a], points[m], points[b]) for a, m, b in loop)
    check(abs(area - enclosed) <= 1e-12 * abs(enclosed),
          f"{name}: triangles' area {area!r}, area inside the boundary {enclosed!r}")
    return centre, area, worst


def check_grid(grid):
    from bezmesh import vtkBezmeshArrays

    points = [grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())]
    cell_data = grid.GetCellData()
    objects = cell_data.GetArray(vtkBezmeshArrays.ObjectId)
    valid = cell_data.GetArray(vtkBezmeshArrays.Valid)
    min_jacobian = cell_data.GetArray(vtkBezmeshArrays.MinJacobian)
    min_angle = cell_data.GetArray(vtkBezmeshArrays.MinAngleDegrees)
    check(None not in (objects, valid, min_jacobian, min_angle), "quality arrays missing")

    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkCommonDataModel import VTK_QUADRATIC_TRIANGLE

    ids = vtkIdList()
    by_object = {}
    smallest_angle = math.inf
    for i in range(grid.GetNumberOfCells()):
        check(grid.GetCellType(i) == VTK_QUADRATIC_TRIANGLE, f"cell {i}: not a quadratic triangle")
        grid.GetCellPoints(i, ids)
        nodes = [ids.GetId(k) for k in range(6)]
        by_object.setdefault(int(objects.GetValue(i)), []).append(nodes)
        xy = [points[n] for n in nodes]
        sampled = [jacobian(xy, u, v) for u, v in
                   ((0, 0), (1, 0), (0, 1), (0.5, 0), (0.5, 0.5), (0, 0.5), (1 / 3, 1 / 3))]
        bound = min_jacobian.GetValue(i)
        check(valid.GetValue(i) == 1, f"cell {i} not certified valid")
        check(0.0 < bound <= min(sampled) * (1.0 + 1e-12),
              f"cell {i}: certified min det J {bound!r}, det J at its nodes {min(sampled)!r}")
        angle = logical_min_angle(*xy[:3])
        check(abs(math.degrees(angle) - min_angle.GetValue(i)) <= 1e-9,
              f"cell {i}: MinAngleDegrees {min_angle.GetValue(i)}, logical {math.degrees(angle)}")
        smallest_angle = min(smallest_angle, angle)
    check(smallest_angle >= MINIMUM_ANGLE - 1e-12,
          f"smallest logical angle {smallest_angle:.6f} rad, below {MINIMUM_ANGLE}")
    check(sorted(by_object) == list(range(6)), f"objects {sorted(by_object)}, not 0-5")

    exact = R0 * math.pi * (C0 / 2.0 + C2 / 8.0 + C4 / 16.0)
    tolerance = 2.0 * FIT_ERROR * outline_length()
    results = [check_object(f"object {k}", by_object[k], points) for k in range(6)]
    centres = sorted(centre for centre, _, _ in results)
    check(centres == sorted(CENTRES), f"objects about {centres}, not one about each copy centre")
    areas = [area for _, area, _ in results]
    check(max(areas) - min(areas) <= 1e-9 * exact, f"the six copies' areas differ: {areas}")
    check(all(abs(area - exact) <= tolerance for area in areas),
          f"areas {areas}, exact {exact} within {tolerance}")
    return areas[0], exact, max(worst for _, _, worst in results), smallest_angle


def main(argv):
    if len(argv) != 4:
        raise TestFailure(__doc__.strip())
    script, folder, root = argv[1:4]
    os.makedirs(folder, exist_ok=True)
    file_name = os.path.join(folder, "cells.vtu")
    if os.path.exists(file_name):
        os.remove(file_name)

    printed = io.StringIO()
    saved_argv = sys.argv
    sys.argv = [script, file_name]
    try:
        with contextlib.redirect_stdout(printed):
            runpy.run_path(script, run_name="__main__")
    finally:
        sys.argv = saved_argv

    import bezmesh

    loaded = check_loaded_from(bezmesh, root)
    grid = read_grid(file_name)
    triangles = grid.GetNumberOfCells()
    match = re.search(r"(\d+) quadratic triangles, certified min det J (\S+)", printed.getvalue())
    check(match and int(match.group(1)) == triangles,
          f"the pipeline printed {printed.getvalue()!r}; the file has {triangles} cells")
    area, exact, worst, angle = check_grid(grid)
    print(f"{os.path.basename(sys.executable)}: {triangles} triangles in 6 cells, valid; "
          f"area {area:.6f} (exact {exact:.6f}); boundary within {worst:.2e} of the outline; "
          f"min angle {angle:.4f} rad; bezmesh from {loaded}")


main(sys.argv)

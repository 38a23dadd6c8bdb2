#!/usr/bin/env python3
"""Reads an `fvpm run` output folder back with VTK's own XML reader and checks what
docs/paraview.md promises of it.

Usage: read_back.py OUT_DIR

python3-vtk9 (VTK 9.1) has no reader for .pvd collections (vtkPVDReader and
vtkXMLCollectionReader are ParaView's), so run.pvd, a small index, is read with xml.etree and
every .vtp it lists with vtkXMLPolyDataReader. Checked, for every dataset: the file reads without
a VTK error; TIME and TimeValue (which the reader reports as the file's one time step) equal the
.pvd timestep; CYCLE is a step number rising with time. Particles (part 0): as many points and
vertex cells as the run has particles (summary.json), each array with its component count, one
tuple per particle, finite values, id = 0..n-1, free_surface 0 or 1, positive support radius, mass,
volume and density, velocity z = 0. Body (part 1) and walls (part 2): present exactly when the
run's scene.toml has a [body] or [[wall]]; the body a closed polyline at its radius from its
centre; one segment per wall, perpendicular to its normal (a wall far outside the region drawn
has none, docs/paraview.md: not so in the scenes this is run on). And every snapshot file in the folder is
listed in run.pvd: no file of an earlier run is left beside this run's. Exit 0 when all pass.
"""
import json
import math
import os
import re
import sys
import tomllib
import xml.etree.ElementTree as ET

import vtk

# name: (components, integer) of each part's arrays (docs/paraview.md).
PARTICLE_ARRAYS = {
    "id": (1, True), "support_radius": (1, False), "mass": (1, False), "volume": (1, False),
    "density": (1, False), "pressure": (1, False), "velocity": (3, False), "free_surface": (1, True),
}
BODY_ARRAYS = {"body": (1, True), "radius": (1, False), "theta_e": (1, False), "centre": (3, False),
               "velocity": (3, False)}
WALL_ARRAYS = {"wall": (1, True), "normal": (3, False), "theta_e": (1, False), "free_slip": (1, True)}
PARTS = {0: "particles", 1: "body", 2: "walls"}
SNAPSHOT = re.compile(r"^snap_[0-9]{5,}(_body|_walls)?\.vtp$")

failures = []


def fail(where, what):
    failures.append(f"{where}: {what}")


def read_polydata(path):
    """The file's vtkPolyData and its reader, or None (with the failure noted) when VTK refuses it."""
    errors = []
    reader = vtk.vtkXMLPolyDataReader()
    reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    reader.SetFileName(path)
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        fail(path, f"VTK reader error (code {reader.GetErrorCode()})")
        return None, reader
    return reader.GetOutput(), reader


def is_integer(array):
    return array.GetDataType() not in (vtk.VTK_FLOAT, vtk.VTK_DOUBLE)


def values(array):
    return [array.GetValue(k) for k in range(array.GetNumberOfValues())]


def check_arrays(where, data, expected, tuples):
    """Each expected array present in `data` (point or cell data) with its components, tuples,
    integer or real type and finite values; returns them by name as flat lists."""
    out = {}
    for name, (components, integer) in expected.items():
        a = data.GetArray(name)
        if a is None:
            fail(where, f"array '{name}' missing")
            continue
        if a.GetNumberOfComponents() != components:
            fail(where, f"'{name}' has {a.GetNumberOfComponents()} components, want {components}")
        if a.GetNumberOfTuples() != tuples:
            fail(where, f"'{name}' has {a.GetNumberOfTuples()} tuples, want {tuples}")
        if is_integer(a) != integer:
            fail(where, f"'{name}' is of type {a.GetDataTypeAsString()}, want {'an integer' if integer else 'a real'} type")
        v = values(a)
        bad = [x for x in v if not math.isfinite(x)]
        if bad:
            fail(where, f"'{name}' has {len(bad)} non-finite values")
        out[name] = v
    return out


def field_value(where, pd, name):
    a = pd.GetFieldData().GetArray(name)
    if a is None or a.GetNumberOfTuples() != 1 or a.GetNumberOfComponents() != 1:
        fail(where, f"field data '{name}' missing or not one value")
        return None
    return a.GetValue(0)


def check_time(where, pd, reader, t):
    """TIME and TimeValue equal the .pvd timestep; returns CYCLE."""
    for name in ("TIME", "TimeValue"):
        v = field_value(where, pd, name)
        if v is not None and v != t:
            fail(where, f"field data {name} = {v!r}, run.pvd timestep = {t!r}")
    key = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    info = reader.GetOutputInformation(0)
    steps = info.Get(key) if info.Has(key) else None
    if steps is None or tuple(steps) != (t,):
        fail(where, f"VTK reads the time steps {steps} from TimeValue, want ({t!r},)")
    cycle = field_value(where, pd, "CYCLE")
    if cycle is not None and (not is_integer(pd.GetFieldData().GetArray("CYCLE")) or cycle < 0):
        fail(where, f"CYCLE = {cycle!r} is not a step number")
    return cycle


def check_particles(where, pd, n):
    if pd.GetNumberOfPoints() != n:
        fail(where, f"{pd.GetNumberOfPoints()} points, the run has {n} particles")
    if pd.GetNumberOfVerts() != n:
        fail(where, f"{pd.GetNumberOfVerts()} vertex cells, want one per particle ({n})")
    a = check_arrays(where, pd.GetPointData(), PARTICLE_ARRAYS, pd.GetNumberOfPoints())
    if "id" in a and a["id"] != list(range(len(a["id"]))):
        fail(where, "id is not 0, 1, ..., n-1")
    if "free_surface" in a and set(a["free_surface"]) - {0, 1}:
        fail(where, "free_surface holds values other than 0 and 1")
    for name in ("support_radius", "mass", "volume", "density"):
        if name in a and not all(x > 0 for x in a[name]):
            fail(where, f"{name} is not positive everywhere")
    if "velocity" in a and any(z != 0 for z in a["velocity"][2::3]):
        fail(where, "velocity has a non-zero z component")
    points = pd.GetPoints()
    if points is not None and any(points.GetPoint(i)[2] != 0 for i in range(pd.GetNumberOfPoints())):
        fail(where, "a particle is off the z = 0 plane")


def polylines(pd):
    """Each line cell's point ids."""
    out, ids = [], vtk.vtkIdList()
    lines = pd.GetLines()
    lines.InitTraversal()
    while lines.GetNextCell(ids):
        out.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return out


def check_body(where, pd, discs):
    cells = polylines(pd)
    if len(cells) != discs:
        fail(where, f"{len(cells)} outlines, the scene has {discs} body")
    a = check_arrays(where, pd.GetCellData(), BODY_ARRAYS, pd.GetNumberOfCells())
    if "radius" not in a or "centre" not in a:
        return
    for k, ids in enumerate(cells):
        if len(ids) < 4 or ids[0] != ids[-1]:
            fail(where, f"outline {k} is not a closed polyline")
            continue
        r, cx, cy = a["radius"][k], a["centre"][3 * k], a["centre"][3 * k + 1]
        worst = max(abs(math.hypot(p[0] - cx, p[1] - cy) - r) for p in map(pd.GetPoint, ids))
        if not r > 0 or worst > 1e-9 * r:
            fail(where, f"outline {k} is not a circle of radius {r} about ({cx}, {cy}) (off by {worst})")


def check_walls(where, pd, walls):
    cells = polylines(pd)
    if len(cells) != walls:
        fail(where, f"{len(cells)} wall segments, the scene has {walls} walls")
    a = check_arrays(where, pd.GetCellData(), WALL_ARRAYS, pd.GetNumberOfCells())
    if "normal" not in a:
        return
    for k, ids in enumerate(cells):
        if len(ids) != 2:
            fail(where, f"wall cell {k} has {len(ids)} points, want a segment")
            continue
        (x0, y0, _), (x1, y1, _) = pd.GetPoint(ids[0]), pd.GetPoint(ids[1])
        length = math.hypot(x1 - x0, y1 - y0)
        nx, ny = a["normal"][3 * k], a["normal"][3 * k + 1]
        if not length > 0 or abs(nx * (x1 - x0) + ny * (y1 - y0)) > 1e-9 * length:
            fail(where, f"wall cell {k} is not a segment across its normal ({nx}, {ny})")


def main(out):
    with open(os.path.join(out, "scene.toml"), "rb") as f:
        scene = tomllib.load(f)
    with open(os.path.join(out, "summary.json")) as f:
        n = json.load(f)["particles"]
    discs = 1 if scene.get("body", {}).get("radius", 0) > 0 else 0
    walls = len(scene.get("wall", []))
    expected_parts = {0} | ({1} if discs else set()) | ({2} if walls else set())

    by_time = {}
    for ds in ET.parse(os.path.join(out, "run.pvd")).getroot().iter("DataSet"):
        by_time.setdefault(ds.get("timestep"), []).append(ds)
    if not by_time:
        fail("run.pvd", "lists no dataset")
    listed, last_time, last_cycle = set(), None, None
    for stamp, entries in by_time.items():
        t = float(stamp)
        where_t = f"run.pvd timestep {stamp}"
        parts = [int(e.get("part")) for e in entries]
        if sorted(parts) != sorted(expected_parts):
            fail(where_t, f"parts {sorted(parts)}, want {sorted(expected_parts)}")
        if last_time is not None and not t > last_time:
            fail(where_t, f"not after the timestep before it ({last_time})")
        for e in entries:
            part, file = int(e.get("part")), e.get("file")
            listed.add(file)
            where = os.path.join(out, file)
            if e.get("name") != PARTS.get(part):
                fail(where, f"block name {e.get('name')!r}, want {PARTS.get(part)!r}")
            if not os.path.isfile(where):
                fail(where, "listed in run.pvd but missing")
                continue
            pd, reader = read_polydata(where)
            if pd is None:
                continue
            cycle = check_time(where, pd, reader, t)
            if part == 0:
                check_particles(where, pd, n)
                if cycle is not None and last_cycle is not None and not cycle > last_cycle:
                    fail(where, f"CYCLE {cycle} does not rise from {last_cycle}")
                last_cycle = cycle
            elif part == 1:
                check_body(where, pd, discs)
            elif part == 2:
                check_walls(where, pd, walls)
        last_time = t
    stray = sorted(f for f in os.listdir(out) if SNAPSHOT.match(f) and f not in listed)
    if stray:
        fail(out, f"snapshot files not in run.pvd (left by another run?): {' '.join(stray)}")
    datasets = sum(len(e) for e in by_time.values())
    print(f"read_back {out}: {len(by_time)} timesteps, {datasets} datasets, {n} particles, "
          f"body {'yes' if discs else 'no'}, walls {walls}: {len(failures)} failures")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: read_back.py OUT_DIR")
    try:
        main(sys.argv[1])
    except (OSError, ValueError, KeyError, ET.ParseError, tomllib.TOMLDecodeError) as e:
        fail(sys.argv[1], f"{type(e).__name__}: {e}")
    for line in failures:
        print("FAIL", line)
    sys.exit(1 if failures else 0)

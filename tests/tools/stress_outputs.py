#!/usr/bin/python3
"""Synthetic run output in Pontoon's layouts (docs/output.md) for the stress-sweep tests:
glstat blocks, and d3plot states as VTK XML with appended raw zlib-compressed data and UInt64
headers (the form src/io/vtk_series.cpp writes), made with the standard library only."""

import array
import os
import struct
import zlib

GLSTAT_HEAD = " Synthetic\n                         ls-dyna pontoon 0.1.0          date 12/13/2026\n"


def write_glstat(path, rows):
    """rows: [(time, kinetic, internal)]; a value may be float('nan')."""
    with open(path, "w") as fh:
        fh.write(GLSTAT_HEAD)
        for t, ke, ie in rows:
            fh.write("\n\n dt of cycle      10 is controlled by sph          1 of part         2\n")
            fh.write(" time...........................  %12.5E\n" % t)
            fh.write(" kinetic energy.................  %12.5E\n" % ke)
            fh.write(" internal energy................  %12.5E\n" % ie)
            fh.write(" total energy...................  %12.5E\n" % (ke + ie))


def _blob(typecode, values):
    raw = array.array(typecode, values).tobytes()
    if not raw:
        return struct.pack("<QQQ", 0, 32768, 0)
    comp = zlib.compress(raw)
    return struct.pack("<QQQQ", 1, len(raw), len(raw), len(comp)) + comp


_VTK_TYPE = {"d": "Float64", "i": "Int32", "q": "Int64", "B": "UInt8"}


def write_vtp(path, points, point_data, time):
    """An SPH state (vtkPolyData): points [(x, y, z)], point_data {name: (typecode, values,
    ncomp)}."""
    blobs, offset = [], 0
    n = len(points)
    xml = ['<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
           'header_type="UInt64" compressor="vtkZLibDataCompressor">', "<PolyData>",
           "<FieldData>"]

    def add(el_head, typecode, values, ncomp=1):
        nonlocal offset
        b = _blob(typecode, values)
        xml.append('%s type="%s" NumberOfComponents="%d" format="appended" offset="%d"/>'
                   % (el_head, _VTK_TYPE[typecode], ncomp, offset))
        blobs.append(b)
        offset += len(b)

    add('<DataArray Name="TimeValue" NumberOfTuples="1"', "d", [time])
    xml.append("</FieldData>")
    xml.append('<Piece NumberOfPoints="%d" NumberOfVerts="%d">' % (n, n))
    xml.append("<PointData>")
    for name, (tc, vals, nc) in point_data.items():
        add('<DataArray Name="%s"' % name, tc, vals, nc)
    xml.append("</PointData><Points>")
    add('<DataArray Name="Points"', "d", [c for p in points for c in p], 3)
    xml.append("</Points><Verts>")
    add('<DataArray Name="connectivity"', "q", list(range(n)))
    add('<DataArray Name="offsets"', "q", list(range(1, n + 1)))
    xml.append("</Verts></Piece></PolyData>")
    xml.append('<AppendedData encoding="raw">\n   _')
    with open(path, "wb") as fh:
        fh.write("\n".join(xml).encode())
        for b in blobs:
            fh.write(b)
        fh.write(b"\n  </AppendedData>\n</VTKFile>\n")


def write_series(run_dir, states):
    """states: [(time, points, point_data)] as d3plot_<n>.vtm (one "sph" block each) and
    d3plot.pvd."""
    lines = ['<?xml version="1.0"?>',
             '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
             "  <Collection>"]
    for n, (t, pts, pd) in enumerate(states):
        stem = "d3plot_%04d" % n
        os.makedirs(os.path.join(run_dir, stem), exist_ok=True)
        write_vtp(os.path.join(run_dir, stem, stem + "_0.vtp"), pts, pd, t)
        with open(os.path.join(run_dir, stem + ".vtm"), "w") as fh:
            fh.write('<VTKFile type="vtkMultiBlockDataSet" version="1.0" byte_order="LittleEndian" '
                     'header_type="UInt64" compressor="vtkZLibDataCompressor">\n'
                     '  <vtkMultiBlockDataSet>\n'
                     '    <DataSet index="0" name="sph" file="%s/%s_0.vtp"/>\n'
                     '  </vtkMultiBlockDataSet>\n</VTKFile>\n' % (stem, stem))
        lines.append('    <DataSet timestep="%r" group="" part="0" file="%s.vtm"/>' % (t, stem))
    lines += ["  </Collection>", "</VTKFile>"]
    with open(os.path.join(run_dir, "d3plot.pvd"), "w") as fh:
        fh.write("\n".join(lines) + "\n")


def particles(n=20, dx=0.005):
    """A row of n particles 1.5 dx above the bottom of a (0, 0.2) x (0, 0.2) 2-D tank."""
    return [((i + 0.5) * dx, 1.5 * dx, 0.0) for i in range(n)]


def write_run(run_dir, nan_glstat=False, nan_state=False, leak=False, leak_inactive=False):
    """A two-state synthetic 2-D SPH run in the (0, 0.2) x (0, 0.2) tank."""
    os.makedirs(run_dir, exist_ok=True)
    write_glstat(os.path.join(run_dir, "glstat"),
                 [(0.0, 1.0, 0.0), (5e-4, float("nan") if nan_glstat else 0.9, 0.1),
                  (1e-3, 0.8, 0.2)])
    states = []
    for t in (0.0, 1e-3):
        pts = particles()
        active = [1] * len(pts)
        pressure = [100.0] * len(pts)
        if t > 0 and nan_state:
            pressure[3] = float("nan")
        if t > 0 and (leak or leak_inactive):
            pts[5] = (pts[5][0], -0.004, 0.0)        # below the bottom
            if leak_inactive:
                active[5] = 0
        pd = {"velocity": ("d", [0.0] * (3 * len(pts)), 3), "pressure": ("d", pressure, 1),
              "part_id": ("i", [2] * len(pts), 1), "active": ("i", active, 1)}
        states.append((t, pts, pd))
    write_series(run_dir, states)


TANK = {"x": (0.0, 0.2), "y": (0.0, 0.2)}

#!/usr/bin/python3
"""A synthetic wedge run directory, in the layouts src/io/ascii_history.cpp and src/io/d3hsp.cpp
write (rcforc, rbdout, glstat, d3hsp), made from the analytic Sydow curve plus noise.

Used by the tests of tools/compare_wedge and, as a stand-in solver, of tools/wedge_study:

    synthetic_run.py run DECK -o RUN_DIR      behaves like `pontoon run` (fails for a hybrid
                                              bath, as an unsupported feature would)
"""

import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from pontoon_tools import water_entry as we  # noqa: E402
from pontoon_tools import wedge  # noqa: E402


def unsign_zeros(text):
    """printf writes -0.0 as -0.0000E+00; the solver writes such zeros unsigned."""
    out = list(text)
    i = text.find("-0.")
    while i != -1:
        j = i + 3
        while j < len(text) and text[j] == "0":
            j += 1
        if text.startswith("E+00", j):
            out[i] = " "
        i = text.find("-0.", i + 1)
    return "".join(out)


def header(title):
    return (" %-72.72s\n" % title[:72]
            + "                         ls-dyna %-22s date %s\n" % ("pontoon 0.1.0", "12/13/2026"))


def sydow_history(p, end_time, dt, model="sydow"):
    dim = int(p["dim"])
    mass, length = (p["mass"] / p["length"], 1.0) if dim == 2 else (p["mass"], p["length"])
    w = we.Wedge(p["deadrise"], mass, length, p["velocity"], p.get("density", 1000.0),
                 p.get("gravity", 0.0))
    return w.integrate(model, end_time, dt)


def write_run(run_dir, p, end_time=0.05, dt=1.0e-5, noise=0.05, bias=0.0, seed=1,
              split=(0.7, 0.3), run_time=12.5, title="synthetic wedge run", model="sydow"):
    """Write rcforc, rbdout, glstat and d3hsp for deck parameters p into run_dir.

    The force is (1 + bias) times the Sydow force with gaussian noise of `noise` times the
    Sydow peak, split over the interfaces in proportions `split`; the motion is Sydow's.
    `model` picks another wetting model of water_entry for both."""
    os.makedirs(run_dir, exist_ok=True)
    ts, zs, vs, fs = sydow_history(p, end_time, dt, model)
    rng = random.Random(seed)
    fpeak = max(fs)
    dim = int(p["dim"])
    axis = 2 if dim == 3 else 1
    scale = p["force_scale"]
    contacts = p.get("wedge_contacts") or [1, 2]
    split = list(split)[:len(contacts)] + [0.0] * max(0, len(contacts) - len(split))

    rc = [header(title), "\n\n"]
    for t, f in zip(ts, fs):
        whole = (1.0 + bias) * f + rng.gauss(0.0, noise * fpeak)
        for cid, share in zip(contacts, split):
            fm = [0.0, 0.0, 0.0]
            fm[axis] = share * whole / scale
            fm[0] = 1e-3 * share * whole / scale   # a small horizontal part
            rc.append("  slave %11d time" % cid)
            rc.append("%12.5E  x %12.5E  y %12.5E  z %12.5E mass %12.5E\n"
                      % (t, -fm[0], -fm[1], -fm[2], 0.0))
            rc.append("  master%11d time" % cid)
            rc.append("%12.5E  x %12.5E  y %12.5E  z %12.5E mass %12.5E\n"
                      % (t, fm[0], fm[1], fm[2], 0.0))
    with open(os.path.join(run_dir, "rcforc"), "w") as fh:
        fh.write(unsign_zeros("".join(rc)))

    rb = [header(title)]
    pid = p.get("wedge_part", 1)
    hb = p.get("half_breadth", 0.1)
    cg0 = [0.5 * hb, 0.0, 0.0]
    cg0[axis] = 0.5 * hb * math.tan(math.radians(p["deadrise"]))
    for i, (t, z, v) in enumerate(zip(ts, zs, vs)):
        d = [0.0, 0.0, 0.0]
        d[axis] = -z
        vel = [0.0, 0.0, 0.0]
        vel[axis] = -v
        x = [c + e for c, e in zip(cg0, d)]
        rb.append("1\n\n  r i g i d   b o d y   m o t i o n   a t  cycle=%8d    time=%15.6E\n"
                  % (i * 10, t))
        six = lambda label, a, b: "%s%12.4E%12.4E%12.4E%12.4E%12.4E%12.4E\n" % (
            (label,) + tuple(a) + tuple(b))
        rb.append("\n rigid body%8d\n" % pid)
        rb.append("   global             x           y           z          x-rot       y-rot"
                  "       z-rot\n")
        rb.append("   coordinates:  %12.4E%12.4E%12.4E\n" % tuple(x))
        rb.append(six(" displacements:  ", d, (0, 0, 0)))
        rb.append(six("    velocities:  ", vel, (0, 0, 0)))
        rb.append(six(" accelerations:  ", (0, 0, 0), (0, 0, 0)))
        rb.append("\nprincipal or user defined local coordinate direction vectors\n")
        rb.append("                     a           b           c\n")
        rb.append("     row 1%15.4E%15.4E%15.4E\n" % (1.0, 0.0, 0.0))
        rb.append("     row 2%15.4E%15.4E%15.4E\n" % (0.0, 1.0, 0.0))
        rb.append("     row 3%15.4E%15.4E%15.4E\n\n" % (0.0, 0.0, 1.0))
        rb.append(" output in principal or user defined local coordinate directions\n")
        rb.append("                      a           b           c          a-rot       b-rot"
                  "       c-rot\n")
        rb.append(six(" displacements:  ", [7.0, 7.0, 7.0], (0, 0, 0)))  # must be ignored
        rb.append(six("    velocities:  ", vel, (0, 0, 0)))
        rb.append(six(" accelerations:  ", (0, 0, 0), (0, 0, 0)))
    with open(os.path.join(run_dir, "rbdout"), "w") as fh:
        fh.write(unsign_zeros("".join(rb)))

    gl = [header(title)]
    for i, t in enumerate(ts[::100]):
        gl.append("\n\n dt of cycle%8d is controlled by %-6s%10d of part%10d\n"
                  % (i * 1000, "sph", 77, 2))
        for label, value in (("time...........................", t),
                             ("time step......................", 1e-7),
                             ("kinetic energy.................", 1.0),
                             ("internal energy................", 0.1),
                             ("hourglass energy ..............", 0.0),
                             ("total energy...................", 1.1)):
            gl.append(" %s%14.5E\n" % (label, value))
    with open(os.path.join(run_dir, "glstat"), "w") as fh:
        fh.write(unsign_zeros("".join(gl)))

    n = p.get("particles") or 0
    d3 = ["     Date: 12/13/2026      Time: 07:00:00\n\n",
          " t i t l e\n %s\n\n" % title,
          " c o n t r o l   i n f o r m a t i o n\n\n",
          "     %-40s =%10d\n" % ("number of nodes", n + 80),
          "     %-40s =%10d\n" % ("number of sph particles", n),
          "\n T i m i n g   i n f o r m a t i o n\n",
          "                                          Clock(seconds)   %Clock\n",
          "  ----------------------------------------------------------------\n",
          "  %-38.38s %14.4E %8.2f\n" % ("sph", 0.8 * run_time, 80.0),
          "  %-38.38s %14.4E %8.2f\n" % ("output", 0.2 * run_time, 20.0),
          "  ----------------------------------------------------------------\n",
          "  %-38s %14.4E %8.2f\n\n" % ("T o t a l s", run_time, 100.0),
          "\n %-40s =%10d\n" % ("number of cycles", len(ts) * 10),
          " %-40s =%14.5E\n" % ("problem time", ts[-1]),
          " %-40s =%10d\n" % ("number of warnings", 0),
          "\n N o r m a l    t e r m i n a t i o n                   12/13/2026 07:00:13\n"]
    with open(os.path.join(run_dir, "d3hsp"), "w") as fh:
        fh.write("".join(d3))
    return ts, zs, fs


def write_vtk_series(run_dir, dim=2, times=(0.0, 0.01, 0.02, 0.03), dx=0.0025,
                     deadrise=30.0, half_breadth=0.1, velocity=1.281, single_block=False):
    """A small d3plot.pvd series in the solver's layout: d3plot_NNNN.vtm multiblocks with a
    point block "sph" and a cell block "rigid" (the wedge), pieces in d3plot_NNNN/; or, with
    single_block, d3plot_NNNN.vtp particle files only.  Needs python3-vtk9."""
    import vtk
    from vtk.util import numpy_support as ns
    import numpy as np

    os.makedirs(run_dir, exist_ok=True)
    tanb = math.tan(math.radians(deadrise))
    nx, nv = int(round(0.15 / dx)), int(round(0.05 / dx))
    ny = 4 if dim == 3 else 1
    xs, vs, ys = np.meshgrid((np.arange(nx) + 0.5) * dx, -(np.arange(nv) + 0.5) * dx,
                             (np.arange(ny) + 0.5) * dx if dim == 3 else np.zeros(1),
                             indexing="ij")
    x0, v0, y0 = xs.ravel(), vs.ravel(), ys.ravel()
    entries = []
    for k, t in enumerate(times):
        zeta = velocity * t
        # particles under the wedge move outwards and up: a crude jet
        push = np.clip(zeta - (x0 * tanb + (-v0)), 0.0, None)
        x = x0 + 0.8 * push
        v = v0 + 1.5 * push
        pressure = 1.0e4 * np.exp(-((x - zeta / tanb) ** 2 + v ** 2) / 0.02 ** 2) * (t > 0)
        pts3 = np.column_stack([x, y0, v]) if dim == 3 else np.column_stack([x, v, 0 * x])
        n = len(x)
        poly = vtk.vtkPolyData()
        pts = vtk.vtkPoints()
        pts.SetData(ns.numpy_to_vtk(np.ascontiguousarray(pts3), deep=1))
        poly.SetPoints(pts)
        # one vertex cell per particle, as the solver writes them
        verts = vtk.vtkCellArray()
        idx = np.arange(n + 1, dtype=np.int64)
        verts.SetData(ns.numpy_to_vtkIdTypeArray(idx, deep=1),
                      ns.numpy_to_vtkIdTypeArray(idx[:-1].copy(), deep=1))
        poly.SetVerts(verts)
        rho = np.full(n, 1000.0)
        mass = rho * dx ** (3 if dim == 3 else 2)
        vel = np.zeros((n, 3))
        vel[:, 2 if dim == 3 else 1] = -velocity * (v > -0.01)
        for name, arr in (("velocity", vel), ("pressure", pressure), ("density", rho),
                          ("smoothing_length", np.full(n, 1.2 * dx)), ("mass", mass),
                          ("part_id", np.full(n, 2.0))):
            a = ns.numpy_to_vtk(np.ascontiguousarray(arr, dtype=float), deep=1)
            a.SetName(name)
            poly.GetPointData().AddArray(a)
        stem = "d3plot_%04d" % k
        def configure(w):
            w.SetDataModeToAppended()
            w.EncodeAppendedDataOff()
            w.SetCompressorTypeToZLib()
            w.SetHeaderTypeToUInt64()

        if single_block:
            w = vtk.vtkXMLPolyDataWriter()
            configure(w)
            w.SetFileName(os.path.join(run_dir, stem + ".vtp"))
            w.SetInputData(poly)
            w.Write()
            entries.append((t, stem + ".vtp"))
            continue
        # wedge: a plane-strain band of quads (2-D) or a shell strip along y (3-D)
        grid = vtk.vtkUnstructuredGrid()
        wp = vtk.vtkPoints()
        nf = 20
        for lay in range(2):
            for i in range(nf + 1):
                xx = half_breadth * i / nf
                vv = xx * tanb - zeta + (0.001 * lay if dim == 2 else 0.0)
                if dim == 3:
                    wp.InsertNextPoint(xx, 0.01 * lay, vv)
                else:
                    wp.InsertNextPoint(xx, vv, 0.0)
        grid.SetPoints(wp)
        for i in range(nf):
            ids = [i, i + 1, nf + 2 + i, nf + 1 + i]
            grid.InsertNextCell(vtk.VTK_QUAD, 4, ids)
        mb = vtk.vtkMultiBlockDataSet()
        mb.SetNumberOfBlocks(2)
        mb.SetBlock(0, poly)
        mb.GetMetaData(0).Set(vtk.vtkCompositeDataSet.NAME(), "sph")
        mb.SetBlock(1, grid)
        mb.GetMetaData(1).Set(vtk.vtkCompositeDataSet.NAME(), "rigid")
        w = vtk.vtkXMLMultiBlockDataWriter()
        configure(w)
        w.SetFileName(os.path.join(run_dir, stem + ".vtm"))
        w.SetInputData(mb)
        w.Write()
        entries.append((t, stem + ".vtm"))
    with open(os.path.join(run_dir, "d3plot.pvd"), "w") as fh:
        fh.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" '
                 'byte_order="LittleEndian">\n  <Collection>\n')
        for t, f in entries:
            fh.write('    <DataSet timestep="%.17g" group="" part="0" file="%s"/>\n' % (t, f))
        fh.write("  </Collection>\n</VTKFile>\n")
    return entries


def fake_solver(argv):
    """`run DECK -o RUN_DIR`: a synthetic run whose error grows with the particle spacing."""
    if len(argv) < 2 or argv[0] != "run":
        sys.stderr.write("usage: synthetic_run.py run DECK -o RUN_DIR\n")
        return 2
    deck = argv[1]
    out = argv[argv.index("-o") + 1] if "-o" in argv else "."
    p = wedge.read_deck_parameters(deck)
    if p is None:
        sys.stderr.write("pontoon run: %s: not a wedge deck\n" % deck)
        return 1
    if p["bath"] == "hybrid":
        sys.stderr.write("pontoon run: error: *DEFINE_ADAPTIVE_SOLID_TO_SPH is not supported\n")
        return 1
    dx = p["dense_dx"]
    bias = 20.0 * dx * (1.5 if p["packing"] == "square" else 1.0)
    if p["sound_speed"] < 1000.0:
        bias += 0.02
    end = min(p["end_time"], 0.045)
    write_run(out, p, end_time=end, dt=2.0e-5, noise=0.03, bias=bias, seed=int(dx * 1e6),
              run_time=0.0)
    print("normal termination at cycle 1 (t = %.6e) after 0.00 s" % end)
    return 0


if __name__ == "__main__":
    sys.exit(fake_solver(sys.argv[1:]))

#!/usr/bin/python3
"""Buoyancy of a fixed rigid square in still SPH water: where the water meets a contact surface
(docs/contact.md, "Contact thickness"; docs/validation.md, "Rigid cone drops").

usage: sph_buoyancy_test.py PONTOON

A 2-D half model (IDIM = 2, symmetry plane x = 0): water 0.2 m deep and 0.2 m wide, 5 mm
particles at the cell centres of *DEFINE_SPH_MESH_BOX blocks, hydrostatic start (IHYDRO = 1),
gravity, fast-mode water (C 20 m/s, Q1/Q2 0.3/0.01, DDELTA 0.1). A fully constrained
*MAT_RIGID square of plane-strain quads, half-width 50 mm, height 100 mm, top 50 mm below the
surface, is the reference side of *CONTACT_AUTOMATIC_NODES_TO_SURFACE with SAST = the spacing.
The particles are left out where the body is, so the outer particle centres lie half a spacing
from its faces: the water's edge, half a spacing beyond its outer particle centres (as IHYDRO
takes the free surface), meets the body. The upward force on the body over 0.3-1.0 s is
compared with rho g V (49.05 N per metre):
  * faces on the body (the contact surface is the body): within 6 % (measured -3.85 %; with
    2.5 mm particles -0.5 % over 0.5-1.0 s);
  * faces moved half a spacing inwards (the particle centres reach the body surface): more
    than 6 points lower than the first (measured -15.7 % of rho g V; -8.2 % at 2.5 mm): the
    water then sees a body half a spacing thinner all round, so the offset is told apart.
"""

import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "tools"))

from pontoon_tools import lsdyna_ascii  # noqa: E402

DX = 0.005
W = D = 0.2                            # half-width and depth of the water
A, Y_TOP, Y_BOT = 0.05, -0.05, -0.15   # body half-width, top and bottom faces
RHO, G = 1000.0, 9.81
BUOYANCY = RHO * G * A * (Y_TOP - Y_BOT)


def deck(inset):
    """The deck text; the body's faces `inset` inside the square."""
    lines = [
        "*KEYWORD", "*TITLE", "buoyancy of a submerged rigid square, 2-D half model",
        "*CONTROL_TERMINATION", "       1.0         0",
        "*CONTROL_BULK_VISCOSITY", "       0.3      0.01         1",
        "*CONTROL_SPH",
        "         1              1.0e20         2       150         0       0.0    1.0e15",
        "         0         0         0         0         0         0         0       100",
        "         0         0      0.01         1                           0.1         2",
        "*DATABASE_RCFORC", "     0.001         1         0         1",
        "*PART", "body (rigid, fixed)",
        "         1         1         1         0         0         0         0         0",
        "*SECTION_SHELL",
        "         1        13       1.0         2         1         0         0         1",
        "       1.0       1.0       1.0       1.0       0.0       0.0       0.0         0",
        "*MAT_RIGID", "         1    1000.0  100000.0       0.3       0.0       0.0       0.0",
        "       1.0       7.0       7.0",
        "       0.0       0.0       0.0       0.0       0.0       0.0",
        "*PART", "water",
        "         2         2         2         1         0         0         0         0",
        "*SECTION_SPH",
        "         2       1.2       0.2       2.0       0.0    1.0e20       0.0         0",
        "*MAT_NULL", "         2    1000.0 -100000.0       0.0       0.0       0.0       0.0       0.0",
        "*EOS_GRUNEISEN", "         1      20.0     1.921       0.0       0.0      0.35       1.0       1.0",
        "       1.0",
        "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID", "         1water - body",
        "         2         1         3         3         0         0         0         0",
        "       0.0       0.0       0.0       0.0       0.0         0       0.0    1.0e20",
        "       1.0       1.0%10.4g       0.0       1.0       1.0       1.0       1.0" % DX,
        "*BOUNDARY_SPH_SYMMETRY_PLANE",
        "       0.0       0.0       0.0       1.0       0.0       0.0",
        "%10.4g       0.0       0.0%10.4g       0.0       0.0" % (W, -W),
        "       0.0%10.4g       0.0       0.0%10.4g       0.0" % (-D, D),
        "*LOAD_BODY_Y", "         1       1.0         0       0.0       0.0       0.0         0",
        "*DEFINE_CURVE", "         1         0       1.0       1.0       0.0       0.0         0         0",
        "                 0.0                9.81", "               100.0                9.81",
        "*NODE"]
    x1, y0, y1 = A - inset, Y_BOT + inset, Y_TOP - inset
    nx, ny = 5, 10
    for j in range(ny + 1):
        for i in range(nx + 1):
            lines.append("%8d%16.8e%16.8e%16.8e" % (j * (nx + 1) + i + 1, x1 * i / nx,
                                                    y0 + (y1 - y0) * j / ny, 0.0))
    lines.append("*ELEMENT_SHELL")
    for j in range(ny):
        for i in range(nx):
            n1 = j * (nx + 1) + i + 1
            lines.append("%8d%8d%8d%8d%8d%8d" % (j * nx + i + 1, 1, n1, n1 + 1, n1 + nx + 2,
                                                n1 + nx + 1))
    # the water around the true square: above, beside, below
    for xa, ya, xb, yb in ((0.0, Y_TOP, W, 0.0), (A, Y_BOT, W, Y_TOP), (0.0, -D, W, Y_BOT)):
        lines += ["*DEFINE_SPH_MESH_BOX",
                  "%10.6g%10.6g%10.6g%10.6g%10.6g%10.6g" % (xa, ya, 0, xb - xa, yb - ya, 0),
                  "%10d%10d%10d%10d" % (2, round((xb - xa) / DX), round((yb - ya) / DX), 1)]
    lines.append("*END")
    return "\n".join(lines) + "\n"


def mean_lift(pontoon, tmp, name, inset):
    path = os.path.join(tmp, name + ".k")
    with open(path, "w") as fh:
        fh.write(deck(inset))
    out = os.path.join(tmp, name)
    run = subprocess.run([pontoon, "run", path, "-o", out, "--threads", "1"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("%s: pontoon run failed (%d):\n%s" % (name, run.returncode, run.stderr[-2000:]))
    times, forces = lsdyna_ascii.contact_force_on_reference(
        lsdyna_ascii.read_rcforc(os.path.join(out, "rcforc")))
    sel = [f[1] for t, f in zip(times, forces) if 0.3 <= t <= 1.0]
    if len(sel) < 100:
        sys.exit("%s: only %d rcforc samples in 0.3-1.0 s" % (name, len(sel)))
    return sum(sel) / len(sel)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        body = mean_lift(sys.argv[1], tmp, "body", 0.0)
        inset = mean_lift(sys.argv[1], tmp, "inset", 0.5 * DX)
    e_body = 100.0 * (body / BUOYANCY - 1.0)
    e_inset = 100.0 * (inset / BUOYANCY - 1.0)
    print("rho g V = %.3f N/m; faces on the body: %.3f N/m (%+.2f %%); faces half a spacing "
          "inside: %.3f N/m (%+.2f %%)" % (BUOYANCY, body, e_body, inset, e_inset))
    if abs(e_body) > 6.0:
        failures.append("faces on the body: buoyancy %+.2f %% of rho g V (limit 6 %%)" % e_body)
    if not e_body - e_inset > 6.0:
        failures.append("the inset faces do not lower the buoyancy by more than 6 points "
                        "(%+.2f against %+.2f %%)" % (e_inset, e_body))
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print("OK")


if __name__ == "__main__":
    main()

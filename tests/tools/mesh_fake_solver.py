#!/usr/bin/python3
"""A stand-in deck generator and solver for tests/tools/test_mesh_study.py.

    mesh_fake_solver.py gen --h H -o DECK        writes a "deck" holding H
    mesh_fake_solver.py run DECK -o DIR [--threads N] [--quiet]

`run` writes glstat, rbdout (rigid body 1) and rcforc (interface 1) in the layouts of
src/io/ascii_history.cpp, over 0 to 1 ms at an output step that depends on H (so the runs
have different output times), with histories linear in time plus an error of known order:

    glstat kinetic energy   2 + 3 t/T + 1e4 H^2 (1 + t/T)             (order 2)
    rbdout body 1 vy        -1.281 + 50 t - 5e4 H^2 (1 + 2 t/T)       (order 2)
    rcforc interface 1 fy   10 + 5 t/T + s 1e5 H^2,  s = (-1)^round(log2(H/1e-3))
                            (changes alternate in sign: oscillatory)

T = 1 ms.  $MESH_FAKE_FAIL=H makes the run of that H fail with a diagnosis (exit 1).
"""

import math
import os
import sys

T = 1.0e-3


def histories(h, t):
    s = -1.0 if int(round(math.log2(h / 1.0e-3))) % 2 else 1.0
    return {"ke": 2.0 + 3.0 * t / T + 1.0e4 * h * h * (1.0 + t / T),
            "vy": -1.281 + 50.0 * t - 5.0e4 * h * h * (1.0 + 2.0 * t / T),
            "fy": 10.0 + 5.0 * t / T + s * 1.0e5 * h * h}


def write_run(out, h):
    os.makedirs(out, exist_ok=True)
    dt = 1.0e-5 * (1.0 + 25.0 * h)
    times = [k * dt for k in range(int(T / dt) + 1)]
    if times[-1] < T:
        times.append(T)
    head = (" %-72.72s\n" % "mesh fake" + "                         ls-dyna %-22s date %s\n"
            % ("pontoon 0.1.0", "12/13/2026"))
    gl, rb, rc = [head], [head], [head, "\n\n"]
    for i, t in enumerate(times):
        f = histories(h, t)
        gl.append("\n\n dt of cycle%8d is controlled by sph       77 of part         2\n" % i)
        for label, value in (("time...........................", t),
                             ("kinetic energy.................", f["ke"]),
                             ("total energy...................", f["ke"] + 1.0)):
            gl.append(" %s%14.5E\n" % (label, value))
        rb.append("1\n\n  r i g i d   b o d y   m o t i o n   a t  cycle=%8d    time=%15.6E\n"
                  % (i, t))
        rb.append("\n rigid body%8d\n" % 1)
        rb.append("   coordinates:  %12.4E%12.4E%12.4E\n" % (0.05, 0.02 + f["vy"] * t, 0.0))
        for label, vals in ((" displacements:  ", (0.0, f["vy"] * t, 0.0)),
                            ("    velocities:  ", (0.0, f["vy"], 0.0)),
                            (" accelerations:  ", (0.0, 0.0, 0.0))):
            rb.append(label + "%12.4E%12.4E%12.4E%12.4E%12.4E%12.4E\n" % (vals + (0, 0, 0)))
        for side, sign in (("slave ", -1.0), ("master", 1.0)):
            rc.append("  %s%11d time%12.5E  x %12.5E  y %12.5E  z %12.5E mass %12.5E\n"
                      % (side, 1, t, 0.0, sign * f["fy"], 0.0, 0.0))
    for name, lines in (("glstat", gl), ("rbdout", rb), ("rcforc", rc)):
        with open(os.path.join(out, name), "w") as fh:
            fh.write("".join(lines))


def main(argv):
    if len(argv) >= 1 and argv[0] == "gen":
        h = float(argv[argv.index("--h") + 1])
        deck = argv[argv.index("-o") + 1]
        with open(deck, "w") as fh:
            fh.write("*KEYWORD\n$ mesh_fake h=%r\n*END\n" % h)
        return 0
    if len(argv) < 2 or argv[0] != "run":
        sys.stderr.write("usage: mesh_fake_solver.py gen --h H -o DECK | run DECK -o DIR\n")
        return 2
    deck = argv[1]
    out = argv[argv.index("-o") + 1] if "-o" in argv else "."
    with open(deck) as fh:
        h = float(fh.read().split("h=")[1].split()[0])
    if os.environ.get("MESH_FAKE_FAIL") and float(os.environ["MESH_FAKE_FAIL"]) == h:
        sys.stderr.write("pontoon run: error termination: time step below DTMIN at cycle 3\n")
        return 1
    write_run(out, h)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

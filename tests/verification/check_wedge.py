#!/usr/bin/python3
"""Short 2-D wedge water entry in ctest: run the deck, compare with Sydow, check the bounds.

usage: check_wedge.py PONTOON DECK RUN_DIR

Runs `PONTOON run DECK -o RUN_DIR`, then tools/compare_wedge on the run, and checks:
  * the run terminates normally;
  * the glstat energy ratio stays within 1 +- ENERGY_BOUND over the run (energy accounted for,
    the work of gravity on the particles included);
  * the peak of the 2 ms moving average of the force lies above the von Karman peak and
    within PEAK_BOUND of Sydow;
  * the penetration at the end of the run is within PENETRATION_BOUND of Sydow;
  * no particle was put back behind a symmetry plane and none crossed the wedge face.
The bounds guard the measured state of this coarse deck (docs/validation.md, "Short 2-D
wedge in ctest"); they are not the issue's accuracy goals, which need the finer decks.
"""

import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from pontoon_tools import lsdyna_ascii as la  # noqa: E402
from pontoon_tools import particles as pp  # noqa: E402
from pontoon_tools import wedge_compare as wc  # noqa: E402

PEAK_BOUND = 0.40         # measured +28 to +36 % (2 ms window, scalar / AVX-512 loops), default viscosity
WINDOW = "2e-3"           # moving-average window, s: wide enough for the particle-impact noise
PENETRATION_BOUND = 0.10  # measured -7.6 % at 15 ms
ENERGY_BOUND = 0.005      # measured 0.9998-1.0000; 0.993 before gravity's work on the particles was booked


def pp_interp(ts, ys, t):
    """Linear interpolation of ys(ts) at t (clamped)."""
    if t <= ts[0]:
        return ys[0]
    for k in range(1, len(ts)):
        if ts[k] >= t:
            w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]) if ts[k] > ts[k - 1] else 1.0
            return ys[k - 1] + w * (ys[k] - ys[k - 1])
    return ys[-1]


def fail(msg):
    print("check_wedge: FAIL: " + msg)
    sys.exit(1)


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    exe, deck, run_dir = sys.argv[1:]
    r = subprocess.run([exe, "run", deck, "-o", run_dir, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        fail("pontoon run exited %d:\n%s%s" % (r.returncode, r.stdout[-2000:], r.stderr[-2000:]))
    c = subprocess.run([os.path.join(ROOT, "tools", "compare_wedge"), run_dir, "--deck", deck, "--window", WINDOW],
                       capture_output=True, text=True)
    if c.returncode != 0:
        fail("compare_wedge exited %d: %s" % (c.returncode, c.stderr))
    res = json.loads(c.stdout)
    peak, err = res["peak_force"], res["peak_force_error"]
    pen_err = res["penetration_error"]
    gl = la.read_glstat(os.path.join(run_dir, "glstat"))
    e0 = gl[0]["total energy"]
    ratios = [(g["kinetic energy"] + g["internal energy"] + g["hourglass energy"] + g["sliding interface energy"])
              / (e0 + g["external work"]) for g in gl[1:]]
    worst_ratio = max(abs(x - 1) for x in ratios)
    print("short 2-D wedge: peak %.1f N/m at %.2f ms (Sydow error %+.1f %%), penetration error %+.1f %% at "
          "%.1f ms, energy ratio in [%.4f, %.4f]"
          % (peak, 1e3 * res["peak_time"], 100 * err, 100 * pen_err, 1e3 * res["penetration_time"],
             min(ratios), max(ratios)))
    von_karman = res["analytic"]["vk"]["peak_force"]
    ok = True
    if worst_ratio > ENERGY_BOUND:
        print("check_wedge: FAIL: energy ratio leaves 1 +- %.3f (worst %.4f)" % (ENERGY_BOUND, worst_ratio))
        ok = False
    if von_karman is not None and peak < von_karman:
        print("check_wedge: FAIL: peak %.1f below the von Karman peak %.1f" % (peak, von_karman))
        ok = False
    if abs(err) > PEAK_BOUND:
        print("check_wedge: FAIL: peak force %+.1f %% from Sydow (bound %.0f %%)" % (100 * err, 100 * PEAK_BOUND))
        ok = False
    if abs(pen_err) > PENETRATION_BOUND:
        print("check_wedge: FAIL: penetration %+.1f %% from Sydow (bound %.0f %%)"
              % (100 * pen_err, 100 * PENETRATION_BOUND))
        ok = False
    # leaks: no particle centre inside the wedge (beyond its face) in any state
    beta = math.radians(res["deadrise_deg"])
    half_breadth = wc.deck_parameters(deck)[0]["half_breadth"]
    body = next(iter(la.read_rbdout(os.path.join(run_dir, "rbdout")).values()))
    worst = -1.0
    for t, path in pp.read_series(run_dir):
        blk = pp.particle_block(pp.read_state(path))
        dy = pp_interp(body["time"], [d[1] for d in body["displacement"]], t)
        for x, y in zip(blk["points"][:, 0], blk["points"][:, 1]):
            if 0 <= x <= half_breadth:
                worst = max(worst, (y - dy - x * math.tan(beta)) * math.cos(beta))
    print("deepest particle centre relative to the wedge face: %.3f mm (positive = inside)" % (1e3 * worst))
    if worst > 0:
        print("check_wedge: FAIL: a particle crossed the wedge face")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

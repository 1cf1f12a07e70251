#!/usr/bin/python3
"""Shell benchmark in ctest: generate a deck with tools/shell_deck, run it, compare with the sidecar.

usage: check_shell.py PONTOON RUN_DIR [options] -- SHELL_DECK_ARGS...

  --tol REL          relative tolerance on each compared reference (required)
  --ref I            compare only references[I] of the sidecar (repeatable; default all)
  --energy REL       |energy ratio - 1| bound over the run (default 0.01)
  --hourglass REL    bound on hourglass / largest internal energy (default 0.05)
  --assumed-strain   the deck's shells use IHQ 6: their membrane and rotation hourglass energy
                     is the bending energy of the element's linear strain field (docs/shells.md,
                     "Hourglass control"), so the share is printed and not bounded
  --threads N        OMP threads of the run (default 1)
  --identical        also run with 2 threads and require identical nodout and glstat files

Writes RUN_DIR/deck.k (+ .json) with `tools/shell_deck SHELL_DECK_ARGS -o RUN_DIR/deck.k`,
runs `PONTOON run RUN_DIR/deck.k -o RUN_DIR/out --quiet`, then reads nodout and glstat:
  * each reference of the sidecar: the statistic it names ("mean over the hold window",
    over the nodes and the window, or "frequency": mean spacing of the zero crossings of the
    node's displacement about its mean) within --tol of the reference value;
  * glstat: the energy ratio (total / (initial + external work)) within 1 +- --energy at
    every output time once the energy is above 1e-6 of its maximum, and the hourglass energy
    at the end at most --hourglass of the largest internal energy of the run (the internal
    energy of a vibration passes through zero; of a ramped static load it peaks at the end).
Prints the measured figures; exit status 0 when all checks hold, 1 otherwise.
"""

import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.realpath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from pontoon_tools import lsdyna_ascii as la  # noqa: E402

COMPONENTS = {"x-displacement": "x-disp", "y-displacement": "y-disp", "z-displacement": "z-disp"}


def fail(msg):
    print("check_shell: FAIL: " + msg)
    sys.exit(1)


def window_mean(rec, col, window):
    vals = [v for t, v in zip(rec["time"], rec[col]) if window[0] <= t <= window[1]]
    if len(vals) < 3:
        fail("fewer than 3 nodout samples in the window %s" % (window,))
    return sum(vals) / len(vals)


def frequency(rec, col):
    """Mean spacing of the zero crossings of col about its mean, as a frequency (Hz)."""
    ts, ys = rec["time"], rec[col]
    mean = sum(ys) / len(ys)
    zs = []
    for k in range(1, len(ys)):
        a, b = ys[k - 1] - mean, ys[k] - mean
        if a == 0.0 or a * b < 0.0:
            zs.append(ts[k - 1] + (ts[k] - ts[k - 1]) * a / (a - b))
    if len(zs) < 3:
        fail("fewer than 3 zero crossings in nodout")
    half = (zs[-1] - zs[0]) / (len(zs) - 1)
    return 1.0 / (2.0 * half)


def measure(ref, nodout):
    cmp = ref["compare"]
    col = COMPONENTS[cmp["component"]]
    nodes = cmp.get("nodes") or [cmp["node"]]
    for n in nodes:
        if n not in nodout:
            fail("node %d not in nodout (it has %s)" % (n, sorted(nodout)))
    stat = cmp["statistic"]
    if stat.startswith("frequency"):
        return sum(frequency(nodout[n], col) for n in nodes) / len(nodes)
    if stat.startswith("mean over the"):
        return sum(window_mean(nodout[n], col, cmp["window"]) for n in nodes) / len(nodes)
    fail("statistic %r is not known to this driver" % stat)
    return None


def run(exe, deck, out, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    r = subprocess.run([exe, "run", deck, "-o", out, "--quiet", "--d3plot-format", "vtk"],
                       capture_output=True, text=True, env=env)
    if r.returncode != 0:
        fail("pontoon run exited %d:\n%s%s" % (r.returncode, r.stdout[-3000:], r.stderr[-3000:]))


def main():
    if "--" not in sys.argv:
        print(__doc__)
        return 2
    cut = sys.argv.index("--")
    ap = argparse.ArgumentParser(add_help=False)
    ap.add_argument("pontoon")
    ap.add_argument("run_dir")
    ap.add_argument("--tol", type=float, required=True)
    ap.add_argument("--ref", type=int, action="append")
    ap.add_argument("--energy", type=float, default=0.01)
    ap.add_argument("--hourglass", type=float, default=0.05)
    ap.add_argument("--assumed-strain", action="store_true")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--identical", action="store_true")
    a = ap.parse_args(sys.argv[1:cut])
    deck_args = sys.argv[cut + 1:]

    os.makedirs(a.run_dir, exist_ok=True)
    deck = os.path.join(a.run_dir, "deck.k")
    r = subprocess.run([os.path.join(ROOT, "tools", "shell_deck")] + deck_args + ["-o", deck, "-q"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail("tools/shell_deck exited %d: %s" % (r.returncode, r.stderr))
    with open(deck + ".json") as fh:
        side = json.load(fh)
    out = os.path.join(a.run_dir, "out")
    run(a.pontoon, deck, out, a.threads)

    ok = True
    nodout = la.read_nodout(os.path.join(out, "nodout"))
    for rec in nodout.values():  # the displacement components as the columns COMPONENTS names
        for i, col in enumerate(("x-disp", "y-disp", "z-disp")):
            rec[col] = [d[i] for d in rec["displacement"]]
    refs = side["references"]
    for i in (a.ref if a.ref else range(len(refs))):
        ref = refs[i]
        got = measure(ref, nodout)
        err = got / ref["value"] - 1.0   # > 0: larger than the reference (in magnitude)
        good = abs(err) <= a.tol
        ok = ok and good
        print("check_shell: %s: %s = %.6g, reference %.6g (%s): %+.2f %% (bound %.1f %%) %s" % (
            side["deck"], ref["quantity"], got, ref["value"], ref.get("source_short", ref["source"]),
            100.0 * err, 100.0 * a.tol, "ok" if good else "FAIL"))

    gl = la.read_glstat(os.path.join(out, "glstat"))
    tot = [b.get("total energy", 0.0) for b in gl]
    top = max(abs(t) for t in tot) if tot else 0.0
    worst = 1.0
    for b, t in zip(gl, tot):
        if abs(t) > 1e-6 * top and "total energy / initial energy" in b:
            q = b["total energy / initial energy"]
            if abs(q - 1.0) > abs(worst - 1.0):
                worst = q
    good = abs(worst - 1.0) <= a.energy
    ok = ok and good
    print("check_shell: energy ratio worst %.5f (bound 1 +- %.3f) %s" % (worst, a.energy, "ok" if good else "FAIL"))
    ie = max(b.get("internal energy", 0.0) for b in gl)
    hg = gl[-1].get("hourglass energy", 0.0)
    frac = hg / ie if ie > 0.0 else float("inf")
    if a.assumed_strain:
        print("check_shell: hourglass energy at the end / largest internal energy %.3g %% "
              "(IHQ 6: the bending energy of the elements' linear strain field, not bounded)" % (100.0 * frac))
    else:
        good = frac <= a.hourglass
        ok = ok and good
        print("check_shell: hourglass energy at the end / largest internal energy %.3g %% (bound %.1f %%) %s" % (
            100.0 * frac, 100.0 * a.hourglass, "ok" if good else "FAIL"))

    if a.identical:
        out2 = os.path.join(a.run_dir, "out_2threads")
        run(a.pontoon, deck, out2, 2)
        for name in ("nodout", "glstat"):
            with open(os.path.join(out, name), "rb") as f1, open(os.path.join(out2, name), "rb") as f2:
                same = f1.read() == f2.read()
            ok = ok and same
            print("check_shell: %s with %d and 2 threads %s" % (
                name, a.threads, "identical" if same else "DIFFER: FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

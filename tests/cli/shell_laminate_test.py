#!/usr/bin/python3
"""Laminate strips of *MAT_054 plies (tools/shell_deck laminate-strip) against tools/clt.

Usage: shell_laminate_test.py PONTOON REPO LAYUP DRIVE [TOL] [SPLIT]
  DRIVE tension (Ex), tension-y (Ey: the layup turned by 90 degrees), tension-free and
  tension-y-free (the same with the strip free to curl: an unsymmetric laminate), shear (Gxy),
  cantilever (d11, the flexural compliance of a free-edge strip, from the tip deflection of a
  clamped strip) or moment (d11 of a free strip under end moments, where CLT's assumption
  My = Mxy = 0 holds everywhere; d12 and d16 checked too). TOL defaults to 0.02.
  SPLIT: each ply written as SPLIT plies of the same angle (the same laminate). *PART_COMPOSITE
  integrates one point per ply at its mid-plane, which leaves out each ply's own t^3/12 bending
  term (LS-DYNA's rule); SPLIT layers per ply reduce that to t^3/(12 SPLIT^2) (docs/shells.md).

The deck is written by tools/shell_deck with the T300/914C ply of decks/composite/ and run; the
measured value follows the sidecar's "compare" recipe (hold-window means of nodout
displacements) and is compared with tools/clt --deck on the same deck (full ABD inverse: the
apparent moduli of a free coupon). Also checked: the run ends normally, glstat energy ratio
within 1 %, hourglass energy under 5 % of internal over the hold.
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from shell_composite_test import FAILURES, expect, glstat, la  # noqa: E402


def window_mean(series, comp, window):
    vals = [u[comp] for t, u in series if window[0] <= t <= window[1]]
    assert vals, "no samples in the window"
    return sum(vals) / len(vals)


def read_xy(deck):
    """Node id -> (x, y) from the *NODE block of a fixed-format deck."""
    out, on = {}, False
    for line in open(deck, encoding="utf-8"):
        if line.startswith("*"):
            on = line.strip().upper() == "*NODE"
            continue
        if on and not line.startswith("$") and line.strip():
            out[int(line[:8])] = (float(line[8:24]), float(line[24:40]))
    return out


def main():
    exe, repo, layup, drive = sys.argv[1:5]
    tol = float(sys.argv[5]) if len(sys.argv) > 5 else 0.02
    split = int(sys.argv[6]) if len(sys.argv) > 6 else 1
    along_y = drive in ("tension-y", "tension-y-free")
    if along_y:
        # Ey: the same laminate with every ply turned by 90 degrees, pulled along x
        sym = layup.endswith("s")
        angles = [float(a) for a in layup.rstrip("s").split("/")]
        layup = "/".join("%g" % (a + 90.0 if a <= 0 else a - 90.0) for a in angles) + ("s" if sym else "")
        drive = "tension-free" if drive.endswith("-free") else "tension"
    ply_t = 0.324e-3
    if split > 1:
        sym = layup.endswith("s")
        layup = "/".join(a for a in layup.rstrip("s").split("/") for _ in range(split)) + ("s" if sym else "")
        ply_t /= split
    ply_deck = os.path.join(repo, "decks", "composite", "coupon_0_90s_single.k")
    with tempfile.TemporaryDirectory() as tmp:
        deck = os.path.join(tmp, "strip.k")
        def write(*extra):
            subprocess.run([sys.executable, os.path.join(repo, "tools", "shell_deck"), "laminate-strip", "--layup=" + layup,
                            "--ply-t", "%.9g" % ply_t, "--mat-from-deck", ply_deck + ":1", "--drive", drive, "-o", deck, "-q",
                            *extra], check=True)
            return json.loads(subprocess.run([sys.executable, os.path.join(repo, "tools", "clt"), "--deck", deck, "--part",
                                              "1", "--json"], check=True, capture_output=True, text=True).stdout)
        clt = write()
        hp = json.load(open(deck + ".json", encoding="utf-8"))["parameters"]["laminate_thickness"]
        if drive == "tension-free" and abs(clt["ABD_inverse"][3][0]) > 1e-6 * hp * abs(clt["ABD_inverse"][3][3]):
            # an unsymmetric laminate curls under tension: keep the CLT curl's tip deflection at
            # 1 % of the thickness (linear theory; at the default load it is several thicknesses
            # and the tension straightens the strip)
            p = json.load(open(deck + ".json", encoding="utf-8"))["parameters"]
            k_per_n = abs(clt["ABD_inverse"][3][0])
            nx_load = 0.01 * p["laminate_thickness"] * 2 / (p["length"] ** 2 * k_per_n)
            clt = write("--value", "%.6g" % (nx_load * p["width"]))
        if drive == "moment":
            # small curvature (end rotation 0.1 % from the CLT compliance)
            p = json.load(open(deck + ".json", encoding="utf-8"))["parameters"]
            clt = write("--value", "%.6g" % (1e-3 * p["width"] / (p["length"] * clt["ABD_inverse"][3][3])))
        if drive == "cantilever":
            # small deflection (tip 0.1 % of the length: linear theory) from the CLT compliance
            p = json.load(open(deck + ".json", encoding="utf-8"))["parameters"]
            load = 1e-3 * p["length"] * 3 * p["width"] / (p["length"] ** 3 * clt["ABD_inverse"][3][3])
            clt = write("--value", "%.6g" % load)
        side = json.load(open(deck + ".json", encoding="utf-8"))
        side_xy = read_xy(deck)
        r = subprocess.run([exe, "run", deck, "-o", tmp, "--quiet", "--d3plot-format", "vtk", "--threads", "1"],
                           capture_output=True, text=True)
        print(r.stdout[-1500:], r.stderr[-1500:])
        expect(r.returncode == 0, f"the run ends normally (exit {r.returncode})")
        nd = {n: list(zip(r["time"], r["displacement"])) for n, r in la.read_nodout(os.path.join(tmp, "nodout")).items()}
        g = glstat(os.path.join(tmp, "glstat"))
    ref = side["references"][0]
    c = ref["compare"]
    w = c["window"]
    q = ref["clt_quantity"]
    if q == "Ex":
        ux = sum(window_mean(nd[n], 0, w) for n in c["nodes"]) / len(c["nodes"])
        measured = (c["F"] / (c["b"] * c["h"])) / (ux / c["L"])
        expected = clt["engineering"]["Ex"]
        name = "Ey" if along_y else "Ex"
    elif q == "Gxy":
        n00, nl0, _, n0b = c["nodes"]
        b = side["parameters"]["width"]
        gamma = (window_mean(nd[n0b], 0, w) - window_mean(nd[n00], 0, w)) / b + \
                (window_mean(nd[nl0], 1, w) - window_mean(nd[n00], 1, w)) / c["L"]
        measured = (c["F"] / (c["L"] * c["h"])) / gamma
        expected = clt["engineering"]["Gxy"]
        name = "Gxy"
    elif q == "d11" and drive == "moment":
        # least-squares quadratic surface through the hold-window means of w at every node
        import numpy as np
        xs = np.array([[*side_xy[n], window_mean(nd[n], 2, w)] for n in c["nodes"]])
        x, y, z = xs[:, 0], xs[:, 1], xs[:, 2]
        coef = np.linalg.lstsq(np.stack([np.ones_like(x), x, y, x * x, y * y, x * y], 1), z, rcond=None)[0]
        fit = np.stack([np.ones_like(x), x, y, x * x, y * y, x * y], 1) @ coef
        print(f"fit residual {np.max(np.abs(fit - z)):.3g} of {np.max(np.abs(z)):.3g}")
        M, b = c["M"], c["b"]
        measured = -2 * coef[3] * b / M
        expected = clt["ABD_inverse"][3][3]
        name = "d11"
        d = clt["ABD_inverse"]
        for label, got, ref_ in (("d12", -2 * coef[4] * b / M, d[3][4]), ("d16", -2 * coef[5] * b / M, d[3][5])):
            scale = abs(expected)
            print(f"{label}: measured {got:.6g}, CLT {ref_:.6g} (difference {(got - ref_) / scale * 100:+.3f} % of d11)")
            expect(abs(got - ref_) < tol * scale, f"{label} within {tol * 100:g} % of d11 of CLT")
    elif q == "d11":
        wt = sum(window_mean(nd[n], 2, w) for n in c["nodes"]) / len(c["nodes"])
        measured = 3 * c["b"] * wt / (c["P"] * c["L"] ** 3)
        expected = clt["ABD_inverse"][3][3]
        name = "d11"
    else:
        raise SystemExit(f"unknown quantity {q}")
    rel = measured / expected - 1
    print(f"[{side['parameters']['layup']}] {name}: measured {measured:.6g}, CLT {expected:.6g} ({rel * 100:+.3f} %)")
    expect(abs(rel) < tol, f"{name} within {tol * 100:g} % of CLT ({rel * 100:+.3f} %)")
    rows = [x for x in g if w[0] <= x["time"] <= w[1] and x["internal"] > 0]
    expect(bool(rows), "glstat rows in the hold window")
    if rows:
        worst = max(abs(x["ratio"] - 1) for x in rows)
        hg = max(x["hourglass"] / x["internal"] for x in rows)
        print(f"energy ratio worst |r - 1| = {worst:.2e}, hourglass / internal max {hg:.2e}")
        expect(worst < 0.01, f"energy balance within 1 % over the hold ({worst:.2e})")
        expect(hg < 0.05, f"hourglass energy under 5 % of internal over the hold ({hg:.2e})")
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()

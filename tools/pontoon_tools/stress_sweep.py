"""Stability sweep: short wedge-entry and dam-break runs over a one-factor-at-a-time design.

Every case is a deck (the rigid wedge of tools/wedge_deck, or the dam break of dambreak.py)
run with `pontoon run`, and every run is classified:

    normal  "normal termination", exit 0, no NaN or Inf in any written output file and every
            active particle of the last d3plot state inside the tank;
    stop    a named safety stop: exit 1 with "pontoon run: error termination: <what>" (time
            step below DTMIN, NaN or infinite value, energy ratio out of bounds, a stage's
            health check such as a negative volume or a non-finite particle);
    FAIL    anything else: a crash (signal), a timeout, a non-zero exit without such a
            diagnosis (a refused deck included), exit 0 without "normal termination", or a
            normal exit with NaN/Inf in glstat, matsum, rbdout, rcforc, ... , the d3plot VTK
            arrays or binout.h5 (when python3-h5py is installed), or with a particle outside
            the tank.
"""

import json
import math
import os
import platform
import re
import shlex
import subprocess
import time

from . import dambreak
from . import kfile
from . import vtkxml
from . import wedge

# --------------------------------------------------------------------------------------
# design
# --------------------------------------------------------------------------------------

# wedge case: the thesis wedge (mass, length) with a 50 mm half-breadth in a small tank, water
# as uniform square SPH particles; the run lasts until the keel has moved WEDGE_DEPTH at the
# entry speed or WEDGE_END, whichever is shorter
WEDGE_HALF_BREADTH = 0.05
WEDGE_TANK = (0.24, wedge.THESIS["tank"][1], 0.10)
WEDGE_DX = 0.002
WEDGE_SLICE = 4              # 3-D slice thickness in particle spacings
WEDGE_END = 3.0e-3
WEDGE_DEPTH = 0.02
REDUCED_C = {"wedge": 150.0, "dambreak": 20.0}   # m/s; real water: wedge.WATER["C"]
DAMBREAK_DX = 0.0025
DAMBREAK_SLAB = 4            # 3-D slab width in particle spacings
DAMBREAK_END = {2: 0.02, 3: 0.01}

BASE = {"wedge": {"angle": 30.0, "speed": 5.0, "dim": 2, "tssfac": 0.9, "spacing": 1.0,
                  "sound": "real"},
        "dambreak": {"angle": None, "speed": None, "dim": 2, "tssfac": 0.9, "spacing": 1.0,
                     "sound": "real"}}
LEVELS = {"angle": [5.0, 10.0, 20.0, 45.0, 60.0],
          "speed": [0.5, 1.281, 10.0, 20.0],
          "dim": [3],
          "tssfac": [0.3, 0.6, 1.2],
          "spacing": [0.5, 0.75, 1.5, 2.0],
          "sound": ["reduced"]}
FACTORS = ("angle", "speed", "dim", "tssfac", "spacing", "sound")

# tolerance on the tank walls: a particle found behind a symmetry plane is put back by the
# solver (docs/sph.md), so a centre beyond a wall by more than rounding is a leak
WALL_TOL_REL = 1.0e-6


def _fmt(x):
    return ("%g" % x).replace(".", "p")


def case_name(c):
    snd = "c%s" % _fmt(sound_speed(c))
    if c["case"] == "wedge":
        return "w%dd_a%s_v%s_t%s_s%s_%s" % (c["dim"], _fmt(c["angle"]), _fmt(c["speed"]),
                                             _fmt(c["tssfac"]), _fmt(c["spacing"]), snd)
    return "db%dd_t%s_s%s_%s" % (c["dim"], _fmt(c["tssfac"]), _fmt(c["spacing"]), snd)


def _case(kind, group, **over):
    c = dict(BASE[kind])
    c.update(over)
    c["case"] = kind
    if c["sound"] not in ("real", "reduced"):
        raise ValueError("sound must be real or reduced")
    c["group"] = group
    c["name"] = case_name(c)
    return c


def cases(quick=False):
    """The sweep's cases: for each deck kind the base case, every factor level changed alone
    (2-D, and the extremes again in 3-D), and a few corner cases that combine the harshest
    levels."""
    if quick:
        return [
            _case("wedge", "base"),
            _case("wedge", "corner", angle=5.0, speed=20.0, tssfac=1.2, sound="reduced"),
            _case("wedge", "corner", dim=3, angle=60.0, speed=20.0, spacing=2.0, tssfac=1.2),
            _case("dambreak", "base"),
            _case("dambreak", "corner", tssfac=1.2, sound="reduced", spacing=2.0),
        ]
    out = []
    for kind in ("wedge", "dambreak"):
        out.append(_case(kind, "base"))
        for f in FACTORS:
            if BASE[kind][f] is None:
                continue
            for level in LEVELS[f]:
                out.append(_case(kind, "one factor: " + f, **{f: level}))
        # the extremes of every factor again in 3-D (the fine spacing stays 2-D: its 3-D
        # deck would hold several times the particle budget of a short run)
        for f in FACTORS:
            if BASE[kind][f] is None or f in ("dim",):
                continue
            for level in (LEVELS[f][0], LEVELS[f][-1]):
                if f == "spacing" and level < 1.0:
                    continue
                out.append(_case(kind, "3-D, one factor: " + f, dim=3, **{f: level}))
    corners = [
        ("wedge", dict(angle=5.0, speed=20.0, tssfac=1.2, sound="reduced")),
        ("wedge", dict(angle=5.0, speed=20.0, tssfac=1.2, spacing=2.0)),
        ("wedge", dict(angle=60.0, speed=20.0, tssfac=1.2, spacing=0.5)),
        ("wedge", dict(angle=5.0, speed=0.5, tssfac=0.3, spacing=0.5, sound="reduced")),
        ("wedge", dict(angle=60.0, speed=0.5, tssfac=1.2, spacing=2.0, sound="reduced")),
        ("wedge", dict(dim=3, angle=5.0, speed=20.0, tssfac=1.2, sound="reduced")),
        ("wedge", dict(dim=3, angle=60.0, speed=20.0, tssfac=1.2, spacing=2.0)),
        ("dambreak", dict(tssfac=1.2, spacing=0.5, sound="reduced")),
        ("dambreak", dict(tssfac=1.2, spacing=2.0, sound="reduced")),
        ("dambreak", dict(dim=3, tssfac=1.2, spacing=2.0, sound="reduced")),
    ]
    for kind, over in corners:
        out.append(_case(kind, "corner", **over))
    seen, unique = set(), []
    for c in out:
        if c["name"] not in seen:
            seen.add(c["name"])
            unique.append(c)
    return unique


# --------------------------------------------------------------------------------------
# decks
# --------------------------------------------------------------------------------------

class _TimestepWedgeWriter(wedge.DeckWriter):
    """The wedge deck with *CONTROL_TIMESTEP TSSFAC."""

    def __init__(self, model, command, title_name, tssfac):
        super().__init__(model, command, title_name)
        self.tssfac = tssfac

    def _controls(self, d, sph_pids):
        super()._controls(d, sph_pids)
        d.keyword("CONTROL_TIMESTEP")
        d.card(["DTINIT", "TSSFAC"], [0.0, float(self.tssfac)])


def sound_speed(c):
    return REDUCED_C[c["case"]] if c["sound"] == "reduced" else wedge.WATER["C"]


def write_deck(c, path):
    """Write the deck of case `c` to `path`; returns {"particles", "dx", "bounds", "end_time"}
    (bounds: {axis: (lo, hi)} that the particles must stay in)."""
    cs = sound_speed(c)
    if c["case"] == "wedge":
        dx = WEDGE_DX * c["spacing"]
        end = float("%.3g" % min(WEDGE_END, WEDGE_DEPTH / c["speed"]))
        m = wedge.WedgeModel(
            deadrise=c["angle"], half_breadth=WEDGE_HALF_BREADTH, dim=c["dim"],
            scheme="initial", velocity=c["speed"], tank=WEDGE_TANK,
            thickness=WEDGE_SLICE * dx if c["dim"] == 3 else None, dense_dx=dx,
            sound_speed=None if c["sound"] == "real" else cs, end_time=end)
        writer = _TimestepWedgeWriter(m, "tools/stress_sweep (case %s)" % c["name"],
                                      os.path.basename(path), c["tssfac"])
        with open(path, "w", newline="\n") as fh:
            summary = writer.write(fh)
        up = "z" if c["dim"] == 3 else "y"
        # open tank: the sanity box reaches one tank height above the calm surface
        bounds = {"x": (0.0, m.x_tank), up: (-m.depth, WEDGE_TANK[2])}
        if c["dim"] == 3:
            bounds["y"] = (0.0, m.thickness)
        return {"particles": summary["particles"], "dx": dx, "bounds": bounds, "end_time": end}
    dx = DAMBREAK_DX * c["spacing"]
    m = dambreak.DamBreakModel(dim=c["dim"], dx=dx, slab=DAMBREAK_SLAB,
                               sound_speed=None if c["sound"] == "real" else cs,
                               tssfac=c["tssfac"], end_time=DAMBREAK_END[c["dim"]])
    with open(path, "w", newline="\n") as fh:
        dambreak.write_deck(m, fh, "tools/stress_sweep (case %s)" % c["name"])
    return {"particles": m.particles(), "dx": m.pitch, "bounds": m.bounds(),
            "end_time": m.end_time}


# --------------------------------------------------------------------------------------
# classification
# --------------------------------------------------------------------------------------

HISTORY_FILES = ("glstat", "matsum", "rbdout", "nodout", "rcforc", "sphout", "elout")
_NONFINITE = re.compile(r"(?<![A-Za-z])[-+]?(?:nan|inf(?:inity)?)(?![A-Za-z])", re.IGNORECASE)
_STOP = re.compile(r"^pontoon run: error termination(?:: (.*))?$", re.MULTILINE)
_END = re.compile(r"^(normal termination[^\n]*|error termination[^\n]*) at cycle (\d+) "
                  r"\(t = (\S+)\) after (\S+) s", re.MULTILINE)
_RATIO = re.compile(r"^energies:.*ratio (\S+)", re.MULTILINE)
STOP_NAMES = ("time step below DTMIN", "NaN or infinite value", "energy ratio out of bounds")


def scan_histories(run_dir):
    """[(file, line number, text)] of the first non-finite value of each ASCII history."""
    found = []
    for name in HISTORY_FILES:
        path = os.path.join(run_dir, name)
        if not os.path.isfile(path):
            continue
        with open(path, errors="replace") as fh:
            for i, line in enumerate(fh, start=1):
                if _NONFINITE.search(line):
                    found.append((name, i, line.strip()[:100]))
                    break
    return found


def scan_binout(run_dir):
    """(checked, [dataset names with non-finite values]); not checked without python3-h5py."""
    path = os.path.join(run_dir, "binout.h5")
    if not os.path.isfile(path):
        return True, []
    try:
        import h5py
        import numpy
    except ImportError:
        return False, []
    bad = []
    try:
        with h5py.File(path, "r") as f:
            def visit(name, obj):
                if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f":
                    if not numpy.all(numpy.isfinite(obj[()])):
                        bad.append(name)
            f.visititems(visit)
    except (OSError, ValueError) as e:
        bad.append("binout.h5 unreadable: %s" % e)
    return True, bad


def scan_states(run_dir, bounds, tol):
    """Checks the d3plot series: returns {"states", "nonfinite": [(state, block, array)],
    "outside": count of active particles outside `bounds` in the last state, "excursion": the
    largest distance of one beyond a wall (m), "error": text or None}."""
    res = {"states": 0, "nonfinite": [], "outside": 0, "excursion": 0.0, "error": None}
    try:
        series = vtkxml.read_pvd(run_dir)
    except vtkxml.VtkError as e:
        res["error"] = str(e)
        return res
    res["states"] = len(series)
    last = None
    for t, path in series:
        try:
            blocks = vtkxml.read_state(path)
        except vtkxml.VtkError as e:
            res["error"] = str(e)
            return res
        for bname, ds in blocks.items():
            arrays = [("Points", ds["points"])] if ds["points"] is not None else []
            arrays += [(n, a) for n, (a, _) in ds["point_data"].items()]
            arrays += [(n, a) for n, (a, _) in ds["cell_data"].items()]
            for aname, a in arrays:
                if a.typecode in "fd" and not all(math.isfinite(v) for v in a):
                    res["nonfinite"].append((os.path.basename(path), bname, aname))
        last = blocks
    if last is None or not bounds:
        return res
    sph = last.get("sph")
    if sph is None or sph["points"] is None:
        return res
    pts = sph["points"]
    active = sph["point_data"].get("active", (None, 1))[0]
    axes = {"x": 0, "y": 1, "z": 2}
    for i in range(len(pts) // 3):
        if active is not None and active[i] == 0:
            continue
        worst = 0.0
        for ax, (lo, hi) in bounds.items():
            v = pts[3 * i + axes[ax]]
            if not math.isfinite(v):
                worst = float("inf")
                continue
            worst = max(worst, lo - v, v - hi)
        if worst > tol:
            res["outside"] += 1
        res["excursion"] = max(res["excursion"], worst)
    return res


def classify(run_dir, returncode, stdout, stderr, timed_out=False, bounds=None, dx=None):
    """Classify one run from its exit and its files.  Returns a dict with "result" (normal,
    stop, FAIL), "reason" and the checks' details."""
    tol = WALL_TOL_REL * (dx or 1.0)
    out = {"result": "FAIL", "reason": "", "stop": None, "nan_files": [], "nan_states": [],
           "outside": 0, "excursion": 0.0, "states": 0, "binout_checked": None,
           "cycles": None, "time": None, "energy_ratio": None}
    stdout = stdout or ""
    stderr = stderr or ""
    m = _END.search(stdout)
    if m:
        out["cycles"] = int(m.group(2))
        out["time"] = float(m.group(3))
    r = _RATIO.search(stdout)
    if r:
        try:
            out["energy_ratio"] = float(r.group(1))
        except ValueError:
            out["energy_ratio"] = r.group(1)
    # what was written
    hist = scan_histories(run_dir)
    out["nan_files"] = ["%s:%d" % (f, n) for f, n, _ in hist]
    checked, bad_h5 = scan_binout(run_dir)
    out["binout_checked"] = checked
    out["nan_files"] += ["binout.h5:" + b for b in bad_h5]
    st = scan_states(run_dir, bounds, tol)
    out["states"] = st["states"]
    out["nan_states"] = ["%s/%s/%s" % x for x in st["nonfinite"]]
    out["outside"] = st["outside"]
    out["excursion"] = st["excursion"]
    nan_any = bool(out["nan_files"] or out["nan_states"])

    if timed_out:
        out["reason"] = "timeout"
        return out
    if returncode is None or returncode < 0:
        import signal
        try:
            sig = signal.Signals(-returncode).name if returncode is not None else "?"
        except ValueError:
            sig = "signal %d" % -returncode
        out["reason"] = "crash (killed by %s)" % sig
        return out
    if returncode == 0:
        if not re.search(r"^normal termination", stdout, re.MULTILINE):
            out["reason"] = "exit 0 without \"normal termination\""
            return out
        problems = []
        if nan_any:
            problems.append("NaN/Inf in output with a normal exit: " +
                            ", ".join((out["nan_files"] + out["nan_states"])[:4]))
        if st["error"]:
            problems.append("d3plot unreadable: " + st["error"])
        if out["outside"]:
            problems.append("%d particle(s) outside the tank (up to %.3g m beyond a wall)"
                            % (out["outside"], out["excursion"]))
        if problems:
            out["reason"] = "; ".join(problems)
            return out
        out["result"] = "normal"
        out["reason"] = "normal termination"
        return out
    stop = _STOP.search(stderr)
    if returncode == 1 and stop:
        what = (stop.group(1) or "").strip()
        if not what:
            out["reason"] = "error termination without a diagnosis"
            return out
        if what.startswith("internal error") or "bad_alloc" in what:
            out["reason"] = "exit 1: " + what
            return out
        name = next((n for n in STOP_NAMES if what.startswith(n)), None)
        out["result"] = "stop"
        out["stop"] = name or what.split(":")[0][:60]
        out["reason"] = what[:200]
        notes = []
        if nan_any:
            notes.append("NaN/Inf in output")
        if out["outside"]:
            notes.append("%d particle(s) outside the tank" % out["outside"])
        if notes:
            out["reason"] += " [" + "; ".join(notes) + "]"
        return out
    tail = [ln.strip() for ln in stderr.splitlines() if ln.strip()]
    out["reason"] = "exit %d%s" % (returncode, (": " + tail[-1][:200]) if tail else
                                   " without a diagnosis")
    return out


# --------------------------------------------------------------------------------------
# running
# --------------------------------------------------------------------------------------

def supported_options(pontoon, options=("--quiet",)):
    """The run options of `options` that the binary accepts: listed in `run --help`, or not
    refused as unknown when given alone (`pontoon run OPTION` without a deck)."""
    ok = []
    try:
        help_text = subprocess.run([pontoon, "run", "--help"], capture_output=True, text=True,
                                   timeout=30)
        text = help_text.stdout + help_text.stderr
    except (OSError, subprocess.TimeoutExpired):
        return ok
    for opt in options:
        if opt in text:
            ok.append(opt)
            continue
        try:
            p = subprocess.run([pontoon, "run", opt], capture_output=True, text=True, timeout=30)
        except (OSError, subprocess.TimeoutExpired):
            continue
        if "unknown option" not in (p.stdout + p.stderr):
            ok.append(opt)
    return ok


def run_case(c, out_dir, pontoon, run_options, threads=1, timeout=600.0, log=None):
    decks = os.path.join(out_dir, "decks")
    os.makedirs(decks, exist_ok=True)
    deck = os.path.join(decks, c["name"] + ".k")
    run_dir = os.path.join(out_dir, "runs", c["name"])
    rec = dict(c)
    rec["deck"] = deck
    rec["sound_speed"] = sound_speed(c)
    try:
        info = write_deck(c, deck)
    except (wedge.DeckError, ValueError) as e:
        rec.update({"result": "FAIL", "reason": "deck not written: %s" % e})
        return rec
    rec.update({"particles": info["particles"], "dx": info["dx"], "end_time": info["end_time"],
                "bounds": info["bounds"]})
    os.makedirs(run_dir, exist_ok=True)
    cmd = [pontoon, "run", deck, "-o", run_dir, "--threads", str(threads)] + list(run_options)
    rec["command"] = shlex.join(cmd)
    if log:
        log("stress_sweep: %s (%d particles): %s\n" % (c["name"], info["particles"],
                                                       rec["command"]))
    t0 = time.monotonic()
    timed_out = False
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        rc, so, se = proc.returncode, proc.stdout, proc.stderr
    except subprocess.TimeoutExpired as e:
        timed_out = True
        rc = None
        so = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        se = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
    rec["wall_s"] = time.monotonic() - t0
    rec["exit"] = rc
    with open(os.path.join(run_dir, "pontoon.log"), "w") as fh:
        fh.write(so or "")
        fh.write(se or "")
    rec.update(classify(run_dir, rc, so, se, timed_out=timed_out, bounds=info["bounds"],
                        dx=info["dx"]))
    return rec


def run_sweep(out_dir, pontoon, quick=False, only=None, threads=1, timeout=600.0,
              command="", log=None):
    cs = cases(quick)
    if only:
        names = {c["name"] for c in cs}
        unknown = [n for n in only if n not in names]
        if unknown:
            raise ValueError("unknown case(s) %s; --list shows them" % ", ".join(unknown))
        cs = [c for c in cs if c["name"] in only]
    os.makedirs(out_dir, exist_ok=True)
    run_options = supported_options(pontoon)
    meta = {"command": command, "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
            "host": platform.node() or "?", "cpus": os.cpu_count(), "pontoon": pontoon,
            "run_options": run_options, "threads": threads, "timeout_s": timeout,
            "quick": quick}
    records = []
    t0 = time.monotonic()
    for c in cs:
        rec = run_case(c, out_dir, pontoon, run_options, threads=threads, timeout=timeout,
                       log=log)
        records.append(rec)
        if log:
            log("stress_sweep: %s: %s%s\n" % (rec["name"], rec["result"],
                                              ("" if rec["result"] == "normal" else
                                               ": " + rec["reason"])))
        write_reports(out_dir, meta, records)
    meta["wall_s"] = time.monotonic() - t0
    write_reports(out_dir, meta, records)
    return meta, records


# --------------------------------------------------------------------------------------
# report
# --------------------------------------------------------------------------------------

def _g(x, fmt="%g"):
    return "" if x is None else fmt % x


def markdown_table(records):
    lines = ["| case | deck | dim | angle [deg] | speed [m/s] | TSSFAC | spacing | C [m/s] | "
             "particles | end [ms] | cycles | wall [s] | energy ratio | result |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in records:
        res = r.get("result", "")
        if res == "stop":
            res = "stop: " + (r.get("stop") or "")
        elif res == "FAIL":
            res = "**FAIL**: " + r.get("reason", "")
        ratio = r.get("energy_ratio")
        lines.append("| %s | %s | %d | %s | %s | %g | x%g (%s mm) | %g | %s | %s | %s | %s | %s "
                     "| %s |" % (
                         r["name"], r["case"], r["dim"], _g(r.get("angle")), _g(r.get("speed")),
                         r["tssfac"], r["spacing"],
                         _g(None if r.get("dx") is None else r["dx"] * 1e3, "%.3g"),
                         r["sound_speed"],
                         "" if r.get("particles") is None else "{:,}".format(r["particles"]),
                         _g(None if r.get("end_time") is None else r["end_time"] * 1e3, "%.3g"),
                         _g(r.get("cycles"), "%d"), _g(r.get("wall_s"), "%.1f"),
                         _g(ratio, "%.4f") if isinstance(ratio, float) else (ratio or ""),
                         res.replace("|", "/")))
    return lines


def summary_counts(records):
    counts = {"normal": 0, "stop": 0, "FAIL": 0}
    for r in records:
        counts[r.get("result", "FAIL")] = counts.get(r.get("result", "FAIL"), 0) + 1
    return counts


def write_reports(out_dir, meta, records):
    counts = summary_counts(records)
    with open(os.path.join(out_dir, "sweep.json"), "w") as fh:
        json.dump({"meta": meta, "counts": counts, "cases": records}, fh, indent=1,
                  sort_keys=True, default=str)
        fh.write("\n")
    lines = ["# Stability sweep", "",
             "Generated by `%s` on %s (%s, %s CPUs, %d thread(s) per run). Solver: `%s`%s." % (
                 meta["command"], meta["date"], meta["host"], meta["cpus"], meta["threads"],
                 meta["pontoon"], (" with " + " ".join(meta["run_options"]))
                 if meta["run_options"] else ""),
             "",
             "%d cases: %d normal termination, %d named safety stop, %d FAIL." % (
                 len(records), counts["normal"], counts["stop"], counts["FAIL"]), ""]
    lines += markdown_table(records)
    unchecked = [r["name"] for r in records if r.get("binout_checked") is False]
    if unchecked:
        lines += ["", "binout.h5 not scanned (python3-h5py not installed)."]
    with open(os.path.join(out_dir, "sweep.md"), "w") as fh:
        fh.write("\n".join(lines) + "\n")

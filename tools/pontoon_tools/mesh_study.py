"""Convergence over refinements: selectors, three-grid analysis, runner and report.

A study runs a deck generator at three or more values of one refinement parameter, runs each
deck with `pontoon run`, reads the selected histories (lsdyna_ascii readers), interpolates
them to a common time grid and, for every successive triplet of refinements, reports the
change between refinements, the observed order of convergence, the Richardson-extrapolated
value and its grid convergence index (Roache, safety factor 1.25 for three grids).

Notation (Roache; Celik et al., J. Fluids Eng. 130, 2008): refinements 1 (finest), 2, 3
(coarsest) with spacings h1 < h2 < h3, ratios r21 = h2/h1, r32 = h3/h2, changes
e21 = f2 - f1, e32 = f3 - f2.  With R = e21/e32:
  0 < R < 1   monotonic convergence: p = ln(|e32|/|e21|)/ln r (constant r; for r21 != r32
              the root of |e32/e21| = (h3^p - h2^p)/(h2^p - h1^p), Celik's equation with
              s = 1), f_exact ~ f1 + (f1 - f2)/(r21^p - 1) and the GCI band
              U = 1.25 |f1 - f2|/(r21^p - 1) (GCI = U/|f1|);
  R >= 1      divergence (the change does not shrink);
  R < 0       oscillatory convergence or divergence: no order or extrapolation is given.
An order outside a sane range (default 0.5 to 6) gives no extrapolation either.
"""

import bisect
import json
import math
import os
import platform
import re
import shlex
import subprocess
import time

from . import lsdyna_ascii as la
from . import solver_run

SAFETY_FACTOR = 1.25
DEFAULT_ORDER_RANGE = (0.5, 6.0)
DEFAULT_NOISE_FLOOR = 1.0e-3


class StudyError(ValueError):
    """Bad options: selector, values, template."""


# --------------------------------------------------------------------------------------
# selectors
# --------------------------------------------------------------------------------------

RBDOUT_COLUMNS = {}
for _key, _what in (("", "coordinates"), ("d", "displacement"), ("v", "velocity")):
    for _i, _c in enumerate("xyz"):
        RBDOUT_COLUMNS[_key + _c] = (_what, _i)
RCFORC_COLUMNS = {"fx": 0, "fy": 1, "fz": 2, "fmag": None}
REDUCERS = ("max", "min", "absmax", "end", "argmax", "argmin")
_SELECTOR = re.compile(r"^(glstat|rbdout|rcforc)(?:\.(-?\d+))?:([A-Za-z0-9_ ()/\-]+)$")


def parse_selector(text, scalar=False):
    """FILE[.ID]:COLUMN, and for a scalar FILE[.ID]:COLUMN@REDUCER (max, min, absmax, end,
    argmax, argmin or t=TIME).  Returns {"text", "file", "id", "column", "reducer", "at"}."""
    text = text.strip()
    reducer = at = None
    body = text
    if scalar:
        if "@" not in text:
            raise StudyError("scalar %r: expected FILE[.ID]:COLUMN@WHAT, WHAT one of %s or "
                             "t=TIME" % (text, ", ".join(REDUCERS)))
        body, reducer = text.rsplit("@", 1)
        reducer = reducer.strip()
        if reducer.startswith("t="):
            try:
                at = float(reducer[2:])
            except ValueError:
                raise StudyError("scalar %r: %r is not a time" % (text, reducer[2:]))
            reducer = "at"
        elif reducer not in REDUCERS:
            raise StudyError("scalar %r: unknown %r, expected one of %s or t=TIME"
                             % (text, reducer, ", ".join(REDUCERS)))
    elif "@" in text:
        raise StudyError("history %r: '@' belongs to --scalar" % text)
    m = _SELECTOR.match(body)
    if not m:
        raise StudyError("selector %r: expected FILE[.ID]:COLUMN with FILE glstat, rbdout or "
                         "rcforc (for example rbdout:vz, rcforc.1:fz, glstat:kinetic_energy)"
                         % text)
    fname, ident, column = m.group(1), m.group(2), m.group(3).strip()
    if fname == "rbdout" and column not in RBDOUT_COLUMNS:
        raise StudyError("selector %r: rbdout columns are %s" % (
            text, ", ".join(sorted(RBDOUT_COLUMNS))))
    if fname == "rcforc" and column not in RCFORC_COLUMNS:
        raise StudyError("selector %r: rcforc columns are fx, fy, fz, fmag" % text)
    if fname == "glstat" and ident is not None:
        raise StudyError("selector %r: glstat has no ids" % text)
    return {"text": text, "file": fname, "id": None if ident is None else int(ident),
            "column": column, "reducer": reducer, "at": at}


def _dedup(rows):
    """Sorted by time, a repeated time keeping its last value."""
    seen = {}
    for t, y in rows:
        seen[t] = y
    return sorted(seen.items())


def read_history(run_dir, sel):
    """(times, values) of a selector in a run directory, sorted by time.  rcforc: the force on
    the reference side (master, SURFB) summed over all interfaces or of interface ID;
    rbdout: the body ID (required when the run has several)."""
    path = os.path.join(run_dir, sel["file"])
    rows = []
    if sel["file"] == "glstat":
        blocks = la.read_glstat(path)
        label = sel["column"].replace("_", " ")
        rows = [(b["time"], b[label]) for b in blocks if "time" in b and label in b]
        if not rows:
            labels = sorted({k.replace(" ", "_") for b in blocks for k in b})
            raise la.HistoryError("%s: no %r (it has %s)" % (
                path, sel["column"], ", ".join(labels) or "no blocks"))
    elif sel["file"] == "rbdout":
        bodies = la.read_rbdout(path)
        bid = sel["id"]
        if bid is None:
            if len(bodies) != 1:
                raise la.HistoryError("%s has bodies %s: name one (rbdout.ID:%s)" % (
                    path, sorted(bodies), sel["column"]))
            bid = next(iter(bodies))
        if bid not in bodies:
            raise la.HistoryError("%s has no rigid body %d (it has %s)" % (
                path, bid, sorted(bodies)))
        key, i = RBDOUT_COLUMNS[sel["column"]]
        b = bodies[bid]
        rows = [(t, v[i]) for t, v in zip(b["time"], b[key]) if v is not None]
    else:
        rc = la.read_rcforc(path)
        ts, fs = la.contact_force_on_reference(
            rc, None if sel["id"] is None else [sel["id"]])
        i = RCFORC_COLUMNS[sel["column"]]
        rows = [(t, math.sqrt(sum(c * c for c in f)) if i is None else f[i])
                for t, f in zip(ts, fs)]
    rows = _dedup(rows)
    if len(rows) < 2:
        raise la.HistoryError("%s: %s has fewer than two samples" % (path, sel["text"]))
    return [r[0] for r in rows], [r[1] for r in rows]


def _interp(ts, ys, t):
    """Linear interpolation in sorted ts, held constant outside."""
    if t <= ts[0]:
        return ys[0]
    if t >= ts[-1]:
        return ys[-1]
    k = bisect.bisect_right(ts, t)
    t0, t1 = ts[k - 1], ts[k]
    w = (t - t0) / (t1 - t0)
    return ys[k - 1] + w * (ys[k] - ys[k - 1])


def reduce_history(ts, ys, sel):
    """The scalar of a selector with a reducer from one run's own samples."""
    r = sel["reducer"]
    if r == "at":
        if not ts[0] <= sel["at"] <= ts[-1]:
            raise la.HistoryError("%s: t=%g is outside the history (%g to %g)" % (
                sel["text"], sel["at"], ts[0], ts[-1]))
        return _interp(ts, ys, sel["at"])
    if r == "max":
        return max(ys)
    if r == "min":
        return min(ys)
    if r == "absmax":
        return max(abs(y) for y in ys)
    if r == "end":
        return ys[-1]
    if r == "argmax":
        return ts[max(range(len(ys)), key=lambda k: ys[k])]
    if r == "argmin":
        return ts[min(range(len(ys)), key=lambda k: ys[k])]
    raise ValueError(r)


def common_grid(histories):
    """The output times of the history with the fewest samples inside the time range every
    history covers; raises HistoryError when they do not overlap."""
    lo = max(ts[0] for ts, _ in histories)
    hi = min(ts[-1] for ts, _ in histories)
    if not hi > lo:
        raise la.HistoryError("the histories share no time range")
    tol = 1e-9 * max(abs(hi), abs(lo), 1e-30)
    inside = [[t for t in ts if lo - tol <= t <= hi + tol] for ts, _ in histories]
    grid = min(inside, key=len)
    if len(grid) < 2:
        raise la.HistoryError("the histories share fewer than two output times")
    return [min(max(t, lo), hi) for t in grid]


# --------------------------------------------------------------------------------------
# three-grid analysis
# --------------------------------------------------------------------------------------

def observed_order(e21, e32, r21, r32=None):
    """Observed order from the changes e21 = f2 - f1, e32 = f3 - f2 (1 finest), or nan when
    a change is zero.  Constant ratio: ln(|e32|/|e21|)/ln r21.  Otherwise the root of
    |e32/e21| = (h3^p - h2^p)/(h2^p - h1^p) (h1 = 1, h2 = r21, h3 = r21 r32), the exact
    relation for f = f0 + C h^p, found by bisection on -30 < p < 30 (Celik's fixed point with
    s = 1; it can oscillate or step to a negative p).  The magnitudes are used, so a
    divergent triplet gives p < 0; an oscillatory one gets the order of its magnitudes."""
    if e21 == 0.0 or e32 == 0.0 or not (math.isfinite(e21) and math.isfinite(e32)):
        return float("nan")
    r32 = r21 if r32 is None else r32
    target = math.log(abs(e32 / e21))
    if abs(r32 - r21) <= 1e-12 * r21:
        return target / math.log(r21)
    l2, l3 = math.log(r21), math.log(r21 * r32)

    def g(p):
        if p == 0.0:
            return math.log((l3 - l2) / l2) - target
        # (h3^p - h2^p)/(h2^p - 1) with expm1 for accuracy near p = 0
        return math.log(math.exp(p * l2) * math.expm1(p * (l3 - l2)) / math.expm1(p * l2)) \
            - target

    lo, hi = -30.0, 30.0
    try:
        glo, ghi = g(lo), g(hi)
    except (OverflowError, ValueError, ZeroDivisionError):
        return float("nan")
    if glo * ghi > 0.0:
        return float("nan")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        gm = g(mid)
        if gm == 0.0:
            return mid
        if (gm < 0.0) == (glo < 0.0):
            lo, glo = mid, gm
        else:
            hi = mid
        if hi - lo <= 1e-15 * max(1.0, abs(mid)):
            break
    return 0.5 * (lo + hi)


def classify(e21, e32, floor=0.0):
    """'monotonic' (0 < e21/e32 < 1), 'divergent' (e21/e32 >= 1), 'oscillatory convergence'
    or 'oscillatory divergence' (e21/e32 < 0), or 'below noise' when a change is not above
    `floor`."""
    if not (abs(e21) > floor and abs(e32) > floor):
        return "below noise"
    ratio = e21 / e32
    if ratio < 0.0:
        return "oscillatory convergence" if abs(ratio) < 1.0 else "oscillatory divergence"
    return "monotonic" if ratio < 1.0 else "divergent"


def richardson(f1, f2, r21, p):
    """f1 + (f1 - f2)/(r21^p - 1)."""
    return f1 + (f1 - f2) / (r21 ** p - 1.0)


def gci_band(f1, f2, r21, p, fs=SAFETY_FACTOR):
    """Roache's fine-grid uncertainty Fs |f1 - f2|/(r21^p - 1) (absolute; GCI = it / |f1|)."""
    return fs * abs(f1 - f2) / (r21 ** p - 1.0)


def _status_message(kind, p, order_range):
    if kind == "monotonic" and not (order_range[0] <= p <= order_range[1]):
        return ("order out of range", "observed order %.3g is outside the sane range %g to %g: "
                "no extrapolation" % (p, order_range[0], order_range[1]))
    return {
        "monotonic": ("converging", None),
        "divergent": ("divergent", "the change does not shrink under refinement (|f2-f1| >= "
                      "|f3-f2|): no order or extrapolation"),
        "oscillatory convergence": ("oscillatory", "the changes alternate in sign (oscillatory "
                                    "convergence): no order or extrapolation"),
        "oscillatory divergence": ("oscillatory", "the changes alternate in sign and grow "
                                   "(oscillatory divergence): no order or extrapolation"),
        "below noise": ("below noise", "the changes are not above the noise floor: converged "
                        "to within it, no order"),
    }[kind]


def analyse_scalar(f, r21, r32=None, floor=0.0, order_range=DEFAULT_ORDER_RANGE,
                   fs=SAFETY_FACTOR):
    """Three values f = (f1, f2, f3), finest first.  Returns a dict with e21, e32, kind,
    status, message, p, extrapolated, uncertainty (absolute) and gci (relative)."""
    f1, f2, f3 = f
    e21, e32 = f2 - f1, f3 - f2
    kind = classify(e21, e32, floor)
    p = observed_order(e21, e32, r21, r32) if kind != "below noise" else float("nan")
    if kind == "monotonic" and not math.isfinite(p):
        kind = "divergent"
    status, message = _status_message(kind, p, order_range)
    out = {"values": [f1, f2, f3], "e21": e21, "e32": e32, "kind": kind, "status": status,
           "message": message, "p": p if kind not in ("below noise",) else None,
           "extrapolated": None, "uncertainty": None, "gci": None}
    if status == "converging":
        out["extrapolated"] = richardson(f1, f2, r21, p)
        out["uncertainty"] = gci_band(f1, f2, r21, p, fs)
        out["gci"] = out["uncertainty"] / abs(f1) if f1 != 0.0 else None
    return out


def _median(xs):
    xs = sorted(xs)
    n = len(xs)
    if not n:
        return float("nan")
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def analyse_history(f1, f2, f3, r21, r32=None, noise_floor=DEFAULT_NOISE_FLOOR,
                    order_range=DEFAULT_ORDER_RANGE, fs=SAFETY_FACTOR):
    """Three histories on a common time grid, finest first.  Per time: e21, e32, kind and p
    where both changes are above noise_floor times the largest |f| of the three.  Summary:
    the order is the median p over the monotonic times; the history is oscillatory when most
    times above the floor are, divergent when the median order is not positive; the
    extrapolation and band use the summary order at every time."""
    n = len(f1)
    scale = max(max(abs(v) for v in f) for f in (f1, f2, f3))
    floor = noise_floor * scale
    e21 = [f2[k] - f1[k] for k in range(n)]
    e32 = [f3[k] - f2[k] for k in range(n)]
    kinds = [classify(e21[k], e32[k], floor) for k in range(n)]
    ps = [observed_order(e21[k], e32[k], r21, r32) if kinds[k] != "below noise"
          else float("nan") for k in range(n)]
    above = [k for k in range(n) if kinds[k] != "below noise"]
    mono = [k for k in above if kinds[k] in ("monotonic", "divergent")
            and math.isfinite(ps[k])]
    osc = [k for k in above if kinds[k].startswith("oscillatory")]
    n21 = max(abs(v) for v in e21)
    n32 = max(abs(v) for v in e32)
    p_norm = observed_order(n21, n32, r21, r32) if n21 > floor and n32 > floor else float("nan")
    out = {"scale": scale, "noise_floor": floor, "times_total": n, "times_above_floor":
           len(above), "times_oscillatory": len(osc), "times_monotonic": len(mono),
           "e21_max": n21, "e32_max": n32, "e21_max_rel": n21 / scale if scale else None,
           "e32_max_rel": n32 / scale if scale else None,
           "p_max_norm": p_norm if math.isfinite(p_norm) else None,
           "p_quartiles": None, "p": None, "kind": None, "status": None, "message": None,
           "extrapolated": None, "uncertainty": None, "uncertainty_max": None,
           "uncertainty_max_rel": None, "e21": e21, "e32": e32,
           "p_per_time": [p if math.isfinite(p) else None for p in ps], "kind_per_time": kinds}
    if not above:
        kind, p = "below noise", float("nan")
    elif len(osc) > len(above) / 2.0:
        kind, p = ("oscillatory divergence" if _median(
            [abs(e21[k] / e32[k]) for k in osc]) >= 1.0 else "oscillatory convergence"), \
            float("nan")
    else:
        p = _median([ps[k] for k in mono])
        kind = "monotonic" if math.isfinite(p) and p > 0.0 else "divergent"
        qs = sorted(ps[k] for k in mono)
        if qs:
            out["p_quartiles"] = [qs[len(qs) // 4], qs[(3 * len(qs)) // 4]]
    status, message = _status_message(kind, p, order_range)
    if status in ("oscillatory",):
        message += " (%d of %d times above the noise floor)" % (len(osc), len(above))
    out.update(kind=kind, status=status, message=message,
               p=p if math.isfinite(p) else None)
    if status == "converging":
        out["extrapolated"] = [richardson(f1[k], f2[k], r21, p) for k in range(n)]
        out["uncertainty"] = [gci_band(f1[k], f2[k], r21, p, fs) for k in range(n)]
        out["uncertainty_max"] = max(out["uncertainty"])
        out["uncertainty_max_rel"] = out["uncertainty_max"] / scale if scale else None
    return out


# --------------------------------------------------------------------------------------
# refinements and the generator template
# --------------------------------------------------------------------------------------

_PLACEHOLDER = re.compile(r"\{(h|deck|level)(?:\s*([*/])\s*(%s))?\}" % la.NUMBER)


def expand_template(template, value_text, deck, level):
    """The generator command for one refinement as an argument list: {h} is the value as
    given, {h*K} / {h/K} the value times / over K, {deck} the deck path, {level} the index
    (0 coarsest)."""
    if "{h" not in template or "{deck}" not in template:
        raise StudyError("--gen must contain {h} (the refinement value) and {deck} (the deck "
                         "to write): %r" % template)

    def sub(m):
        name, op, k = m.group(1), m.group(2), m.group(3)
        if name == "deck":
            text = deck
        elif name == "level":
            text = str(level)
        elif op is None:
            text = value_text
        else:
            v = float(value_text)
            text = "%.12g" % (v * float(k) if op == "*" else v / float(k))
        return shlex.quote(text)

    out = _PLACEHOLDER.sub(sub, template)
    left = re.search(r"\{[^}]*\}", out)
    if left:
        raise StudyError("--gen: unknown placeholder %s (use {h}, {h*K}, {h/K}, {deck}, "
                         "{level})" % left.group(0))
    return shlex.split(out)


def refinement_levels(value_texts, parameter="spacing", ratio=None):
    """Levels ordered coarsest first: [{"level", "value_text", "value"}], and the ratio of
    each level to the next finer one.  parameter 'spacing': smaller is finer, ratio
    h_coarse/h_fine; 'count': larger is finer, ratio n_fine/n_coarse.  A stated ratio keeps
    the given order (coarsest first) and uses that ratio throughout."""
    if len(value_texts) < 3:
        raise StudyError("--values needs at least three refinements, got %d"
                         % len(value_texts))
    levels = []
    for text in value_texts:
        try:
            v = float(text)
        except ValueError:
            raise StudyError("--values: %r is not a number" % text)
        if ratio is None and not (math.isfinite(v) and v > 0.0):
            raise StudyError("--values: %r is not positive" % text)
        levels.append({"value_text": text, "value": v})
    if len({lv["value"] for lv in levels}) != len(levels):
        raise StudyError("--values: repeated value")
    if ratio is None:
        levels.sort(key=lambda lv: -lv["value"] if parameter == "spacing" else lv["value"])
        ratios = []
        for a, b in zip(levels, levels[1:]):
            ratios.append(a["value"] / b["value"] if parameter == "spacing"
                          else b["value"] / a["value"])
    else:
        if not ratio > 1.0:
            raise StudyError("--ratio must be above 1, got %g" % ratio)
        ratios = [ratio] * (len(levels) - 1)
    for i, lv in enumerate(levels):
        lv["level"] = i
    return levels, ratios


def _safe(text):
    return re.sub(r"[^A-Za-z0-9.+-]", "_", text)


_tail = solver_run.tail


def run_level(lv, template, out_dir, pontoon, threads=1, timeout=None, log=None):
    """Generate and run one refinement; fills lv with deck, run_dir, commands, wall_s,
    status ("ok" or "failed") and error."""
    deck = os.path.join(out_dir, "decks", "level%d_%s.k" % (lv["level"], _safe(lv["value_text"])))
    run_dir = os.path.join(out_dir, "runs", "level%d" % lv["level"])
    os.makedirs(os.path.dirname(deck), exist_ok=True)
    gen = expand_template(template, lv["value_text"], deck, lv["level"])
    lv.update(deck=deck, run_dir=run_dir, gen_command=shlex.join(gen), status="failed",
              error=None, wall_s=None)
    if log:
        log("mesh_study: level %d (%s): %s\n" % (lv["level"], lv["value_text"], lv["gen_command"]))
    try:
        proc = subprocess.run(gen, capture_output=True, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as e:
        lv["error"] = "generator failed: %s" % e
        return lv
    if proc.returncode != 0 or not os.path.isfile(deck):
        lv["error"] = "generator %s: %s" % (
            "exit %d" % proc.returncode if proc.returncode else "wrote no deck",
            _tail(proc.stderr) or _tail(proc.stdout) or "no output")
        return lv
    if log:
        log("mesh_study: level %d: %s run %s\n" % (lv["level"], pontoon, deck))
    r = solver_run.run_solver(pontoon, deck, run_dir, ("--quiet", "--threads", str(threads)), timeout)
    lv["run_command"], lv["wall_s"] = r["command"], r["wall_s"]
    if r["error"]:
        lv["error"] = r["error"]
        return lv
    lv["status"] = "ok"
    return lv


# --------------------------------------------------------------------------------------
# the study
# --------------------------------------------------------------------------------------

def _clean(x):
    """JSON-safe: non-finite floats become None."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    return x


def analyse(levels, ratios, histories, scalars, noise_floor=DEFAULT_NOISE_FLOOR,
            order_range=DEFAULT_ORDER_RANGE, fs=SAFETY_FACTOR):
    """The analysis of read data.  levels coarsest first; histories {selector text: [(ts, ys)
    per level]}; scalars {selector text: [value per level]}.  Every successive triplet is
    analysed; "triplets" are listed finest first (the first is the headline)."""
    n = len(levels)
    triplets = []
    for i in range(n - 3, -1, -1):
        # i, i+1, i+2 coarse to fine: f3 = level i, f2 = i+1, f1 = i+2
        triplets.append({"levels": [i + 2, i + 1, i],
                         "values": [levels[i + 2]["value"], levels[i + 1]["value"],
                                    levels[i]["value"]],
                         "r21": ratios[i + 1], "r32": ratios[i]})
    out = {"histories": {}, "scalars": {}, "triplets": triplets}
    for name, per in histories.items():
        grid = common_grid(per)
        vals = [[_interp(ts, ys, t) for t in grid] for ts, ys in per]
        entry = {"time": grid, "values": vals, "triplets": []}
        for tr in triplets:
            a, b, c = tr["levels"]
            res = analyse_history(vals[a], vals[b], vals[c], tr["r21"], tr["r32"],
                                  noise_floor, order_range, fs)
            entry["triplets"].append(res)
        out["histories"][name] = entry
    for name, per in scalars.items():
        scale = max(abs(v) for v in per)
        entry = {"values": list(per), "triplets": []}
        for tr in triplets:
            a, b, c = tr["levels"]
            entry["triplets"].append(analyse_scalar(
                (per[a], per[b], per[c]), tr["r21"], tr["r32"], noise_floor * scale,
                order_range, fs))
        out["scalars"][name] = entry
    return out


def _fmt(x, fmt="%.4g"):
    return "" if x is None else fmt % x


def _pct(x):
    return "" if x is None else "%.3g %%" % (100.0 * x)


def write_markdown(path, meta, levels, result):
    lines = ["# Convergence study", ""]
    lines.append("Generated by `%s` on %s (%s, %s CPUs). Solver: `%s`, %d thread(s)." % (
        meta["command"], meta["date"], meta["host"], meta["cpus"], meta["pontoon"],
        meta["threads"]))
    lines.append("")
    lines.append("| level | %s | ratio to next finer | wall time [s] | status |"
                 % meta["parameter"])
    lines.append("|---:|---:|---:|---:|---|")
    for lv, r in zip(levels, meta["ratios"] + [None]):
        lines.append("| %d | %s | %s | %s | %s |" % (
            lv["level"], lv["value_text"], _fmt(r, "%.4g"), _fmt(lv.get("wall_s"), "%.1f"),
            lv["status"] if lv["status"] == "ok" else "failed: %s" % lv["error"]))
    lines.append("")
    if result is None:
        lines.append("No analysis: %s." % (meta.get("error") or "not every refinement ran"))
        lines.append("")
    else:
        lines.append("f1 is the finest of each triplet. Changes are max norms over the common "
                     "output times, relative to the largest |f|; p is the median observed "
                     "order over the times where both changes exceed the noise floor (%g of "
                     "the largest |f|), with its interquartile range and the order of the max "
                     "norms; the band is Roache's GCI uncertainty, %.2f |f1-f2|/(r^p-1), at "
                     "its largest over time." % (meta["noise_floor"], meta["safety_factor"]))
        lines.append("")
        if result["histories"]:
            lines.append("| history | triplet (levels) | max \\|f2-f1\\| | max \\|f3-f2\\| | "
                         "p (median) | p IQR | p (max norm) | times used | largest band | "
                         "status |")
            lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---|")
            for name, h in result["histories"].items():
                for tr, res in zip(result["triplets"], h["triplets"]):
                    iqr = ("%.3g to %.3g" % tuple(res["p_quartiles"])
                           if res["p_quartiles"] else "")
                    status = res["status"] + (": " + res["message"] if res["message"] else "")
                    lines.append("| `%s` | %s | %s (%s) | %s (%s) | %s | %s | %s | %d / %d | "
                                 "%s | %s |" % (
                                     name, ",".join(str(x) for x in tr["levels"]),
                                     _fmt(res["e21_max"]), _pct(res["e21_max_rel"]),
                                     _fmt(res["e32_max"]), _pct(res["e32_max_rel"]),
                                     _fmt(res["p"], "%.3g"), iqr, _fmt(res["p_max_norm"], "%.3g"),
                                     res["times_above_floor"], res["times_total"],
                                     "" if res["uncertainty_max"] is None else "%.4g (%s)" % (
                                         res["uncertainty_max"],
                                         _pct(res["uncertainty_max_rel"])), status))
            lines.append("")
        if result["scalars"]:
            lines.append("| scalar | triplet (levels) | f1 | f2 | f3 | p | Richardson | "
                         "band (GCI) | status |")
            lines.append("|---|---|---:|---:|---:|---:|---:|---:|---|")
            for name, s in result["scalars"].items():
                for tr, res in zip(result["triplets"], s["triplets"]):
                    status = res["status"] + (": " + res["message"] if res["message"] else "")
                    lines.append("| `%s` | %s | %.6g | %.6g | %.6g | %s | %s | %s | %s |" % (
                        name, ",".join(str(x) for x in tr["levels"]), res["values"][0],
                        res["values"][1], res["values"][2], _fmt(res["p"], "%.3g"),
                        _fmt(res["extrapolated"], "%.6g"),
                        "" if res["uncertainty"] is None else "%.3g (%s)" % (
                            res["uncertainty"], _pct(res["gci"])), status))
            lines.append("")
    lines.append("## Refinements")
    lines.append("")
    for lv in levels:
        lines.append("- level %d (%s): `%s`" % (lv["level"], lv["value_text"],
                                                lv.get("gen_command", "")))
    lines.append("")
    with open(path, "w") as fh:
        fh.write("\n".join(lines))


def _relative_spacing(levels, ratios):
    """h / h_finest of each level (coarsest first) from the ratios."""
    rel = [1.0]
    for r in reversed(ratios):
        rel.insert(0, rel[0] * r)
    return rel


def write_plot(path, levels, ratios, result):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hs = list(result["histories"].items())
    ss = list(result["scalars"].items())
    rows = len(hs) + (1 if ss else 0)
    fig, axes = plt.subplots(max(rows, 1), 2, figsize=(11.0, 3.4 * max(rows, 1)), dpi=110,
                             squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    label = lambda lv: "level %d (%s)" % (lv["level"], lv["value_text"])
    for row, (name, h) in enumerate(hs):
        ax, bx = axes[row]
        t = h["time"]
        for lv, ys in zip(levels, h["values"]):
            ax.plot(t, ys, lw=1.0, color=colors[lv["level"] % len(colors)], label=label(lv))
        head = h["triplets"][0]
        if head["extrapolated"] is not None:
            ext, u = head["extrapolated"], head["uncertainty"]
            ax.plot(t, ext, "k--", lw=1.0, label="Richardson (p = %.3g)" % head["p"])
            ax.fill_between(t, [a - b for a, b in zip(ext, u)], [a + b for a, b in zip(ext, u)],
                            color="0.5", alpha=0.3, lw=0, label="GCI band")
        ax.set_title("%s: %s%s" % (name, head["status"], "" if head["p"] is None else
                                   ", p = %.3g" % head["p"]), fontsize=9,
                     color="k" if head["status"] in ("converging", "below noise") else "tab:red")
        ax.set_xlabel("time [s]")
        ax.legend(fontsize=7)
        ax.grid(True, lw=0.3)
        for i in range(len(levels) - 1):
            diff = [abs(b - a) for a, b in zip(h["values"][i], h["values"][i + 1])]
            # zero changes (all levels agree) drawn at a thousandth of the noise floor
            bx.semilogy(t, [max(d, 1e-3 * head["noise_floor"]) for d in diff], lw=1.0,
                        color=colors[(i + 1) % len(colors)],
                        label="|level %d - level %d|" % (i + 1, i))
        bx.axhline(head["noise_floor"], color="0.5", ls=":", lw=0.8, label="noise floor")
        bx.set_title("%s: change between refinements" % name, fontsize=9)
        bx.set_xlabel("time [s]")
        bx.legend(fontsize=7)
        bx.grid(True, which="both", lw=0.3)
    if ss:
        ax, bx = axes[len(hs)]
        for k, (name, s) in enumerate(ss):
            c = colors[k % len(colors)]
            xs = _relative_spacing(levels, ratios)
            ax.plot(xs, s["values"], "o-", color=c, label=name)
            head = s["triplets"][0]
            if head["extrapolated"] is not None:
                ax.errorbar([0.0], [head["extrapolated"]], yerr=[head["uncertainty"]], fmt="s",
                            color=c, capsize=3, label="%s Richardson" % name)
        ax.set_xlim(left=-0.1 * max(_relative_spacing(levels, ratios)))
        ax.set_xlabel("spacing relative to the finest (Richardson at 0)")
        ax.set_title("scalars", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(True, lw=0.3)
        bx.axis("off")
        txt = ["%s: %s" % (name, s["triplets"][0]["status"]) for name, s in ss]
        bx.text(0.0, 1.0, "\n".join(txt), va="top", fontsize=8, transform=bx.transAxes)
    if not rows:
        axes[0][0].text(0.5, 0.5, "no analysis", ha="center")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def run_study(out_dir, template, value_texts, pontoon, history_texts, scalar_texts=(),
              parameter="spacing", ratio=None, threads=1, timeout=None,
              noise_floor=DEFAULT_NOISE_FLOOR, order_range=DEFAULT_ORDER_RANGE,
              fs=SAFETY_FACTOR, command="", log=None):
    """Generate, run, read and analyse; writes mesh_study.md, mesh_study.json and
    mesh_study.png into out_dir.  Returns (meta, levels, result); result is None when a
    refinement failed (its error is in levels and the report)."""
    hsel = [parse_selector(t) for t in history_texts]
    ssel = [parse_selector(t, scalar=True) for t in scalar_texts]
    if not hsel and not ssel:
        raise StudyError("nothing to compare: give --history or --scalar")
    levels, ratios = refinement_levels(value_texts, parameter, ratio)
    expand_template(template, levels[0]["value_text"], "x.k", 0)   # check before running
    os.makedirs(out_dir, exist_ok=True)
    meta = {"command": command, "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
            "host": platform.node() or "?", "cpus": os.cpu_count(), "pontoon": pontoon,
            "threads": threads, "template": template, "parameter": parameter,
            "ratios": ratios, "stated_ratio": ratio, "noise_floor": noise_floor,
            "order_range": list(order_range), "safety_factor": fs}
    for lv in levels:
        run_level(lv, template, out_dir, pontoon, threads, timeout, log)
        if log:
            log("mesh_study: level %d: %s\n" % (lv["level"], "%.1f s" % lv["wall_s"]
                                                 if lv["status"] == "ok" else lv["error"]))
    result = None
    if all(lv["status"] == "ok" for lv in levels):
        try:
            histories = {s["text"]: [read_history(lv["run_dir"], s) for lv in levels]
                         for s in hsel}
            scalars = {}
            for s in ssel:
                vals = []
                for lv in levels:
                    ts, ys = read_history(lv["run_dir"], s)
                    vals.append(reduce_history(ts, ys, s))
                scalars[s["text"]] = vals
            result = analyse(levels, ratios, histories, scalars, noise_floor, order_range, fs)
        except la.HistoryError as e:
            meta["error"] = "reading the histories failed: %s" % e
    with open(os.path.join(out_dir, "mesh_study.json"), "w") as fh:
        json.dump(_clean({"meta": meta, "levels": levels, "result": result}), fh, indent=1,
                  sort_keys=True)
        fh.write("\n")
    write_markdown(os.path.join(out_dir, "mesh_study.md"), meta, levels, result)
    if result is not None:
        write_plot(os.path.join(out_dir, "mesh_study.png"), levels, ratios, result)
    return meta, levels, result

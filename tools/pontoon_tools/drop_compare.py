"""Compare a tools/cone_deck run with the repeat trials of the cone drop data set.

The data set (https://github.com/Illimited-Lab/TwoBodyConeImpactData) holds one .mat file per
case with six repeat trials, each an N x 4 array: column 0 the time in s with t = 0 at first
contact, column 1 the body acceleration along the drop axis in g as an accelerometer reads it
(1 at rest, 0 in free fall; the authors plot the force as 9.81 x column 1 x m), columns 2 and
3 the two cross axes.  Pontoon's rigid-body acceleration a_z (rbdout, up positive, gravity
included) reads the same as a_z / g + 1.
"""

import math

from . import cone
from . import lsdyna_ascii
from .wedge_compare import moving_average, interp

DEFAULT_DATA = "/work/.mirror/Illimited-Lab+TwoBodyConeImpactData/repo"


ONSET_LEVEL = 0.5   # g: the reading that marks the onset of the slam (free fall reads 0)


class CompareError(RuntimeError):
    pass


def load_trials(path):
    """[(name, times, accel_g)] of the trials in .mat file `path`, sorted by name."""
    try:
        import numpy as np
        import scipy.io
    except ImportError as err:  # pragma: no cover - Debian python3-scipy
        raise CompareError("reading .mat files needs python3-scipy (%s)" % err)
    try:
        data = scipy.io.loadmat(path)
    except (OSError, ValueError, NotImplementedError) as err:
        raise CompareError("cannot read %s: %s" % (path, err))
    trials = []
    for key in sorted(k for k in data if not k.startswith("__")):
        arr = np.asarray(data[key], dtype=float)
        if arr.ndim != 2 or arr.shape[1] < 2 or arr.shape[0] < 10:
            raise CompareError("%s: %s is not an N x 4 trial array (shape %s)"
                               % (path, key, arr.shape))
        trials.append((key, arr[:, 0], arr[:, 1]))
    if not trials:
        raise CompareError("%s holds no trials" % path)
    return trials


def mat_path(data, case):
    """The .mat file of `case`: `data` itself if it is a file, else DATA/CASE.mat (a directory)
    or CASE.mat in the HEAD of a bare git snapshot, extracted to a temporary file."""
    import os
    if os.path.isfile(data):
        return data, None
    if os.path.isdir(data):
        direct = os.path.join(data, case + ".mat")
        if os.path.isfile(direct):
            return direct, None
        import subprocess
        import tempfile
        try:
            blob = subprocess.run(["git", "-C", data, "show", "HEAD:%s.mat" % case],
                                  check=True, capture_output=True).stdout
        except (OSError, subprocess.CalledProcessError):
            raise CompareError("no %s.mat in %s (a directory or a git snapshot)" % (case, data))
        fd, tmp = tempfile.mkstemp(suffix=".mat")
        with os.fdopen(fd, "wb") as fh:
            fh.write(blob)
        return tmp, tmp
    raise CompareError("data %s: no such file or directory" % data)


def trial_statistics(trials, t_from, t_to, dt):
    """Grid of step dt over [t_from, t_to] and the trials' mean, min, max and standard
    deviation on it (linear interpolation of each trial, as the authors' plotAvg)."""
    import numpy as np
    n = int(math.floor((t_to - t_from) / dt + 1e-9)) + 1
    grid = t_from + dt * np.arange(n)
    curves = np.array([np.interp(grid, t, a) for _, t, a in trials])
    return grid, curves, curves.mean(axis=0), curves.min(axis=0), curves.max(axis=0), \
        curves.std(axis=0, ddof=1) if len(trials) > 1 else np.zeros(n)


def first_crossing(ts, ys, level=None, after=-5e-3):
    """The first time after `after` at which ys rises through `level` (ONSET_LEVEL g by
    default), interpolated linearly between the samples; None if it never does."""
    level = ONSET_LEVEL if level is None else level
    prev = None
    for t, y in zip(ts, ys):
        if t > after:
            if y > level:
                if prev is None or prev[1] >= level:
                    return float(t)
                t0, y0 = prev
                return float(t0 + (t - t0) * (level - y0) / (y - y0))
            prev = (t, y)
    return None


def onset_times(trials, level=None):
    """When each trial's reading first exceeds `level` g (free fall reads about 0): how well
    the trials' t = 0 marks first contact."""
    return [first_crossing(t, a, level) for _, t, a in trials]


def simulated(run_dir, params):
    """(times, accel_g) of the cone from RUN_DIR/rbdout: a_z / g + 1."""
    import os
    bodies = lsdyna_ascii.read_rbdout(os.path.join(run_dir, "rbdout"))
    pid = int(params.get("body_part", cone.PID_CONE))
    if pid not in bodies:
        raise CompareError("rbdout has no rigid body %d" % pid)
    b = bodies[pid]
    if not b["acceleration"] or b["acceleration"][0] is None:
        raise CompareError("rbdout holds no accelerations")
    g = params.get("gravity") or cone.BOOM["g"]
    ts = list(b["time"])
    return ts, [a[2] / cone.BOOM["g"] + (1.0 if params.get("gravity") else 0.0)
                for a in b["acceleration"]], g


def lowpass(ts, ys, hz, order=2):
    """Causal Butterworth low-pass of `order` at `hz` (scipy.signal.butter + lfilter, the
    response of an analogue sensor chain of that bandwidth) on a run's history, resampled to
    its mean step first when the step varies."""
    import numpy as np
    from scipy import signal
    ts = np.asarray(ts, dtype=float)
    ys = np.asarray(ys, dtype=float)
    step = (ts[-1] - ts[0]) / (len(ts) - 1)
    if not 0.0 < hz < 0.5 / step:
        raise CompareError("--lowpass %g Hz must lie below the run's Nyquist frequency %g Hz"
                           % (hz, 0.5 / step))
    grid = ts[0] + step * np.arange(len(ts))
    uniform = np.interp(grid, ts, ys)
    b, a = signal.butter(order, hz * 2.0 * step)
    # start from the free-fall reading, as a sensor that has been in free fall
    zi = signal.lfilter_zi(b, a) * uniform[0]
    out, _ = signal.lfilter(b, a, uniform, zi=zi)
    return list(grid), list(out)


def von_karman_cone(params, grid):
    """Reading (g) of von Karman's momentum model for the cone on `grid`: the added mass of the
    disc of the geometric wetted radius r = zeta tan(half angle), m_a = (4/3) rho r^3 (half the
    disc's in an unbounded fluid), grows until the cone is immersed (zeta = h), and
    (m + m_a) dV/dt = m g - V^2 dm_a/dzeta; the reading is the water force over m g.  No
    pile-up, so a lower bound of the slam in small-deadrise theory; zero once zeta > h."""
    import numpy as np
    rho, m, g = params["density"], params["mass"], params.get("gravity") or 0.0
    tan = math.tan(math.radians(params["half_angle"]))
    h = params["cone_height"]
    k = 4.0 / 3.0 * rho * tan ** 3
    dt = 1.0e-6
    t, z, v = 0.0, 0.0, params["velocity"]
    out_t, out_a = [0.0], [0.0]
    while t < grid[-1]:
        zz = min(z, h)
        ma = k * zz ** 3
        dma = 3.0 * k * zz ** 2 if z < h else 0.0
        acc = (m * g - v * v * dma) / (m + ma)     # downward
        v += acc * dt
        z += v * dt
        t += dt
        out_t.append(t)
        out_a.append((1.0 - acc / g) if g else (-acc * m))
    return np.interp(grid, out_t, out_a)


def _peak(ts, ys):
    i = max(range(len(ys)), key=lambda k: ys[k])
    return float(ys[i]), float(ts[i])


def _pct(value, ref):
    return None if ref == 0 else 100.0 * (value - ref) / ref


def compare(run_dir, deck, data=DEFAULT_DATA, case=None, plot_dir=None, plots=True,
            sample_dt=None, align="data", lowpass_hz=None):
    """align: "data" keeps the data set's time origin (t = 0 at first contact, as the authors
    use it) and the run's; "onset" shifts the run so that its reading first exceeds
    ONSET_LEVEL g at the trials' mean onset time."""
    import numpy as np
    params = cone.read_deck_parameters(deck)
    if params is None:
        raise CompareError("%s has no `$ pontoon-cone:` header (not a tools/cone_deck deck)"
                           % deck)
    case = (case or params.get("case") or "").upper()
    if not case:
        raise CompareError("the deck names no case; give --case")
    path, tmp = mat_path(data, case)
    try:
        trials = load_trials(path)
    finally:
        if tmp:
            import os
            os.remove(tmp)
    ts, acc, g = simulated(run_dir, params)
    if lowpass_hz:
        ts, acc = lowpass(ts, acc, lowpass_hz)
    if sample_dt is None:
        sample_dt = float(np.median(np.diff(trials[0][1])))
    onsets = onset_times(trials)
    sim_onset = first_crossing(ts, moving_average(ts, acc, sample_dt))
    shift = 0.0
    if align == "onset":
        known = [t for t in onsets if t is not None]
        if not known or sim_onset is None:
            raise CompareError("--align onset: no onset above %g g in the trials or the run"
                               % ONSET_LEVEL)
        shift = sum(known) / len(known) - sim_onset
    elif align != "data":
        raise CompareError("align must be data or onset, got %r" % align)
    ts = [t + shift for t in ts]
    t_end = min(ts[-1], params["end_time"])
    if t_end <= 0:
        raise CompareError("the run has no samples after t = 0")
    grid, curves, mean, lo, hi, std = trial_statistics(trials, 0.0, t_end, sample_dt)
    # the run filtered as the data are sampled: a centred average over one sample interval
    filt = moving_average(ts, acc, sample_dt)
    sim = np.array([interp(ts, filt, t) for t in grid])
    mass = params["mass"]
    m_peak, m_tpeak = _peak(grid, mean)
    s_peak, s_tpeak = _peak(grid, sim)
    raw_peak, raw_tpeak = _peak(ts, acc)
    # the peak a sampler of step sample_dt records, over ten sampling phases
    phase_peaks = []
    for q in range(10):
        pts = np.arange(q * sample_dt / 10.0, t_end + 1e-12, sample_dt)
        phase_peaks.append(max(interp(ts, filt, t) for t in pts))
    in_window = [k for k, t in enumerate(ts) if 0.0 <= t <= t_end]
    avg_peak, avg_tpeak = _peak([ts[k] for k in in_window], [filt[k] for k in in_window])
    trial_peaks = [float(c.max()) for c in curves]
    trial_tpeaks = [float(grid[int(c.argmax())]) for c in curves]
    inside = np.logical_and(sim >= lo, sim <= hi)
    fine = np.linspace(0.0, t_end, 2001)
    vk = von_karman_cone(params, fine)
    vk_peak, vk_tpeak = _peak(fine, vk)
    # speed: V0 minus the integral of (reading - 1) g, trapezoidal on the grid
    def speed(reading):
        return params["velocity"] - g * float(np.trapz(reading - 1.0, grid))
    v_trials = [speed(c) for c in curves]
    v_sim = speed(sim)
    # impulse of the water force while the cone immerses (t = 0 to h / V, the tip sinking the
    # cone height): the slam phase as one number that the sampling phase and the spikes of
    # the contact force hardly move
    t_imm = min(float(t_end), params["cone_height"] / params["velocity"])
    imm = np.linspace(0.0, t_imm, 1001)

    def impulse(reading):
        return float(np.trapz(np.interp(imm, grid, reading), imm))
    j_trials = [impulse(c) for c in curves]
    j_sim = impulse(sim)
    rms = float(np.sqrt(np.mean((sim - mean) ** 2)))
    result = {
        "case": case, "data": data, "run_dir": run_dir, "deck": deck,
        "trials": [name for name, _, _ in trials], "sample_dt": sample_dt,
        "window": [0.0, float(t_end)], "mass": mass,
        "lowpass_hz": lowpass_hz,
        "onset_times": onsets, "onset_level_g": ONSET_LEVEL,
        "sim_onset_time": sim_onset, "align": align, "sim_time_shift": shift,
        "mean_peak_g": m_peak, "mean_peak_time": m_tpeak,
        "mean_peak_force": m_peak * g * mass,
        "trial_peaks_g": trial_peaks, "trial_peak_times": trial_tpeaks,
        "trial_peak_range_g": [min(trial_peaks), max(trial_peaks)],
        "sim_peak_g": s_peak, "sim_peak_time": s_tpeak, "sim_peak_force": s_peak * g * mass,
        "sim_avg_peak_g": avg_peak, "sim_avg_peak_time": avg_tpeak,
        "avg_peak_error_pct": _pct(avg_peak, m_peak),
        "sim_sampled_peak_range_g": [min(phase_peaks), max(phase_peaks)],
        "sampled_peak_error_range_pct": [_pct(min(phase_peaks), m_peak),
                                         _pct(max(phase_peaks), m_peak)],
        "sim_raw_peak_g": raw_peak, "sim_raw_peak_time": raw_tpeak,
        "peak_error_pct": _pct(s_peak, m_peak),
        "von_karman_peak_g": vk_peak, "von_karman_peak_time": vk_tpeak,
        "peak_time_error_pct": _pct(s_tpeak, m_tpeak),
        "peak_within_trial_range": bool(min(trial_peaks) <= s_peak <= max(trial_peaks)),
        "rms_difference_g": rms, "rms_pct_of_mean_peak": 100.0 * rms / m_peak,
        "fraction_inside_band": float(inside.mean()),
        "end_speed_trials": [min(v_trials), float(np.mean(v_trials)), max(v_trials)],
        "end_speed_sim": v_sim,
        "end_speed_error_pct": _pct(v_sim, float(np.mean(v_trials))),
        "speed_loss_error_pct": _pct(params["velocity"] - v_sim,
                                     params["velocity"] - float(np.mean(v_trials))),
        "immersion_time": t_imm,
        "immersion_impulse_trials": [min(j_trials), float(np.mean(j_trials)), max(j_trials)],
        "immersion_impulse_sim": j_sim,
        "immersion_impulse_error_pct": _pct(j_sim, float(np.mean(j_trials))),
    }
    if plots:
        import os
        out = plot_dir or run_dir
        os.makedirs(out, exist_ok=True)
        result["plot"] = write_plot(os.path.join(out, "drop_%s%s.png" % (
            case.lower(), ("" if align == "data" else "_" + align)
            + ("_lp%g" % lowpass_hz if lowpass_hz else ""))), result,
                                    grid, mean, lo, hi, ts, acc, sim, g, mass, (fine, vk))
    return result


def write_plot(path, r, grid, mean, lo, hi, ts, acc, sim, g, mass, vk=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f = g * mass
    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    ms = 1e3
    ax.fill_between(grid * ms, lo * f, hi * f, color="tab:blue", alpha=0.25,
                    label="trials: range (%d)" % len(r["trials"]))
    ax.plot(grid * ms, mean * f, color="tab:blue", label="trials: mean")
    ax.plot([t * ms for t in ts], [a * f for a in acc], color="0.6", lw=0.6,
            label="Pontoon rbdout (%s)" % ("%g Hz low-pass" % r["lowpass_hz"]
                                           if r["lowpass_hz"] else "raw"))
    ax.plot(grid * ms, sim * f, color="tab:red", lw=1.6,
            label="Pontoon, %.3g ms average" % (r["sample_dt"] * ms))
    if vk is not None:
        upto = vk[0] <= r["von_karman_peak_time"]
        ax.plot(vk[0][upto] * ms, vk[1][upto] * f, color="k", ls="--", lw=0.9,
                label="von Karman (no pile-up), until immersed")
    ax.set_xlabel("time from first contact (ms)%s" % (
        "" if r["align"] == "data" else ", run shifted by %+.2f ms" % (r["sim_time_shift"] * ms)))
    ax.set_ylabel("F = m g a (N)")
    ax.set_xlim(0, r["window"][1] * ms)
    ax.set_title("%s: peak %.3g g vs mean %.3g g (%+.1f %%)" % (
        r["case"], r["sim_peak_g"], r["mean_peak_g"], r["peak_error_pct"]))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

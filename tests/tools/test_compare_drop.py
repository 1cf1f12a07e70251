#!/usr/bin/python3
"""tools/compare_drop on a synthetic data set (.mat written here with scipy.io.savemat: six
trials of known peaks) and synthetic rbdout files of known acceleration; no real data needed."""

import json
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, HERE)

import numpy as np  # noqa: E402
import scipy.io  # noqa: E402

from pontoon_tools import cone  # noqa: E402
from pontoon_tools import drop_compare as dc  # noqa: E402
from synthetic_run import header, unsign_zeros  # noqa: E402
from tool_loader import load_tool, run_main  # noqa: E402

TOOL = os.path.join(ROOT, "tools", "compare_drop")
G = 9.81
DT_DATA = 0.25e-3
PEAKS = (9.0, 9.4, 9.8, 10.2, 10.6, 11.0)       # g; mean 10.0, range 9.0 .. 11.0
T_PEAK = 3.0e-3                                 # s, on the data grid


def bump(t, peak, t_peak=T_PEAK, width=1.2e-3):
    """A smooth slam pulse: 0 before t = 0 (free fall), `peak` g at t_peak."""
    t = np.asarray(t, dtype=float)
    return np.where(t > 0.0, peak * np.exp(-((t - t_peak) / width) ** 2), 0.0)


def write_mat(path, case="SR60100", delay=0.0):
    data = {}
    for i, peak in enumerate(PEAKS, start=1):
        t = np.arange(-0.01, 0.02 + 1e-12, DT_DATA)
        a = bump(t - delay, peak, T_PEAK)
        data["%s%d" % (case, i)] = np.column_stack([t, a, 0.01 * a, -0.01 * a])
    scipy.io.savemat(path, data)


def write_rbdout(run_dir, peak, end_time, t_peak=T_PEAK, dt=1.0e-5):
    """rbdout of body 1 whose accelerometer reading is bump(t, peak): a_z = (reading - 1) g."""
    os.makedirs(run_dir, exist_ok=True)
    rb = [header("synthetic cone run")]
    six = lambda label, a, b: "%s%12.4E%12.4E%12.4E%12.4E%12.4E%12.4E\n" % (
        (label,) + tuple(a) + tuple(b))
    n = int(round(end_time / dt))
    for i in range(n + 1):
        t = i * dt
        az = (float(bump(t, peak, t_peak)) - 1.0) * G
        rb.append("1\n\n  r i g i d   b o d y   m o t i o n   a t  cycle=%8d    time=%15.6E\n"
                  % (i, t))
        rb.append("\n rigid body%8d\n" % 1)
        rb.append("   coordinates:  %12.4E%12.4E%12.4E\n" % (0.01, 0.01, -4.4 * t))
        rb.append(six(" displacements:  ", (0, 0, -4.4 * t), (0, 0, 0)))
        rb.append(six("    velocities:  ", (0, 0, -4.4), (0, 0, 0)))
        rb.append(six(" accelerations:  ", (0, 0, az), (0, 0, 0)))
    with open(os.path.join(run_dir, "rbdout"), "w") as fh:
        fh.write(unsign_zeros("".join(rb)))


class Synthetic(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        cls.deck = os.path.join(t, "c.k")
        model = cone.ConeModel(60.0, dense_dx=0.005, coarse_dx=0.01, end_time=0.008)
        with open(cls.deck, "w") as fh:
            cone.DeckWriter(model, "tools/cone_deck (test)", "c.k", case="SR60100").write(fh)
        cls.data = os.path.join(t, "data")
        os.makedirs(cls.data)
        write_mat(os.path.join(cls.data, "SR60100.mat"))
        cls.inside = os.path.join(t, "inside")
        write_rbdout(cls.inside, 10.3, 0.008)
        cls.outside = os.path.join(t, "outside")
        write_rbdout(cls.outside, 12.5, 0.008, t_peak=T_PEAK - 0.5e-3)
        cls.res = dc.compare(cls.inside, cls.deck, data=cls.data,
                             plot_dir=os.path.join(t, "plots"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_trial_statistics(self):
        r = self.res
        self.assertEqual(len(r["trials"]), 6)
        self.assertAlmostEqual(r["sample_dt"], DT_DATA, places=12)
        self.assertAlmostEqual(r["mean_peak_g"], np.mean(PEAKS), places=9)
        self.assertAlmostEqual(r["mean_peak_time"], T_PEAK, places=9)
        self.assertAlmostEqual(r["trial_peak_range_g"][0], min(PEAKS), places=9)
        self.assertAlmostEqual(r["trial_peak_range_g"][1], max(PEAKS), places=9)
        self.assertAlmostEqual(r["mean_peak_force"], 10.0 * G * 0.58958, places=6)

    def test_filtered_peak_and_error(self):
        r = self.res
        # the 0.25 ms average of a 1.2 ms Gaussian lowers its top by about 0.4 %
        avg = np.mean(bump(np.linspace(T_PEAK - DT_DATA / 2, T_PEAK + DT_DATA / 2, 26), 10.3))
        self.assertAlmostEqual(r["sim_peak_g"], avg, delta=5e-3)
        self.assertLess(r["sim_peak_g"], 10.3)
        self.assertAlmostEqual(r["sim_raw_peak_g"], 10.3, delta=1e-3)
        self.assertGreaterEqual(r["sim_avg_peak_g"], r["sim_peak_g"] - 1e-9)
        self.assertAlmostEqual(r["sim_avg_peak_g"], avg, delta=5e-3)
        lo, hi = r["sim_sampled_peak_range_g"]
        self.assertLessEqual(lo, hi)
        self.assertLessEqual(hi, r["sim_avg_peak_g"] + 1e-9)
        self.assertLess(lo, r["sim_avg_peak_g"])   # one phase misses the top
        self.assertAlmostEqual(r["peak_error_pct"], 100 * (r["sim_peak_g"] - 10.0) / 10.0,
                               places=9)
        self.assertTrue(r["peak_within_trial_range"])
        self.assertAlmostEqual(r["sim_peak_time"], T_PEAK, places=9)
        self.assertTrue(os.path.isfile(r["plot"]))

    def test_outside_the_spread(self):
        r = dc.compare(self.outside, self.deck, data=self.data, plots=False)
        self.assertFalse(r["peak_within_trial_range"])
        self.assertGreater(r["peak_error_pct"], 20.0)
        self.assertAlmostEqual(r["sim_peak_time"], T_PEAK - 0.5e-3, places=9)
        self.assertLess(r["fraction_inside_band"], self.res["fraction_inside_band"])

    def test_speed_from_the_readings(self):
        r = self.res
        # the same pulse shape: the speed change scales with the peak, V0 - g int (a - 1) dt
        t = np.arange(0.0, 0.008 + 1e-12, DT_DATA)
        v_mean = r["end_speed_trials"][1]
        expect = math.sqrt(2 * G) - G * np.trapz(bump(t, 10.0) - 1.0, t)
        self.assertAlmostEqual(v_mean, expect, places=4)
        self.assertLess(r["end_speed_sim"], v_mean)

    def test_immersion_impulse(self):
        r = self.res
        # 0 to h / V: the same pulse shape, so the impulse scales with the peak (10.3 / 10)
        h = 0.026 / math.tan(math.radians(60.0))
        t_imm = h / math.sqrt(2 * G)
        self.assertAlmostEqual(r["immersion_time"], t_imm, places=12)
        t = np.linspace(0.0, t_imm, 20001)
        self.assertAlmostEqual(r["immersion_impulse_trials"][1], np.trapz(bump(t, 10.0), t),
                               delta=2e-3 * r["immersion_impulse_trials"][1])
        lo, mean, hi = r["immersion_impulse_trials"]
        self.assertLess(lo, mean)
        self.assertLess(mean, hi)
        self.assertAlmostEqual(r["immersion_impulse_error_pct"], 3.0, delta=0.3)
        late = dc.compare(self.outside, self.deck, data=self.data, plots=False)
        self.assertGreater(late["immersion_impulse_error_pct"], 20.0)

    def test_onset_alignment(self):
        # trials recorded 0.4 ms late: --align onset shifts the run by about that
        late = os.path.join(self.tmp.name, "late")
        os.makedirs(late)
        write_mat(os.path.join(late, "SR60100.mat"), delay=0.4e-3)
        plain = dc.compare(self.inside, self.deck, data=late, plots=False)
        shifted = dc.compare(self.inside, self.deck, data=late, plots=False, align="onset")
        self.assertAlmostEqual(shifted["sim_time_shift"], 0.4e-3, delta=0.3 * DT_DATA)
        self.assertLess(abs(shifted["sim_peak_time"] - shifted["mean_peak_time"]),
                        abs(plain["sim_peak_time"] - plain["mean_peak_time"]))
        self.assertLess(shifted["rms_difference_g"], plain["rms_difference_g"])

    def test_von_karman_reference(self):
        # at constant speed the model's force at immersion is 4 rho tan^3 h^2 V^2 (zeta = h);
        # the cone slows a little, so slightly less and slightly later than h / V
        p = cone.read_deck_parameters(self.deck)
        v, h = p["velocity"], p["cone_height"]
        f = 4 * p["density"] * math.tan(math.radians(60)) ** 3 * h * h * v * v
        r = self.res
        self.assertLess(r["von_karman_peak_g"], f / (p["mass"] * G) + 1)
        self.assertGreater(r["von_karman_peak_g"], 0.9 * f / (p["mass"] * G))
        self.assertGreater(r["von_karman_peak_time"], h / v)
        self.assertLess(r["von_karman_peak_time"], 1.05 * h / v)

    def test_lowpass(self):
        # a causal low-pass lowers and delays the pulse; a constant passes unchanged
        ts = [i * 1e-5 for i in range(1001)]
        flat = dc.lowpass(ts, [0.3] * len(ts), 1000.0)[1]
        self.assertAlmostEqual(max(flat), 0.3, places=12)
        self.assertAlmostEqual(min(flat), 0.3, places=12)
        r = dc.compare(self.inside, self.deck, data=self.data, plots=False, lowpass_hz=500.0)
        self.assertLess(r["sim_peak_g"], self.res["sim_peak_g"] - 0.05)
        self.assertGreater(r["sim_peak_time"], self.res["sim_peak_time"])
        with self.assertRaises(dc.CompareError):
            dc.compare(self.inside, self.deck, data=self.data, plots=False, lowpass_hz=1e6)

    def test_cli(self):
        tool = load_tool(TOOL, "compare_drop_cli")
        status, out, err = run_main(tool, [self.inside, "--deck", self.deck, "--data",
                                           os.path.join(self.data, "SR60100.mat"),
                                           "--no-plot"])
        self.assertEqual(status, 0, err)
        r = json.loads(out)
        for key in ("mean_peak_g", "sim_peak_g", "peak_error_pct", "peak_within_trial_range",
                    "trial_peak_range_g", "end_speed_sim", "fraction_inside_band", "align"):
            self.assertIn(key, r)
        status, _, err = run_main(tool, [self.inside, "--deck", self.deck, "--data",
                                         os.path.join(self.tmp.name, "none")])
        self.assertEqual(status, 1)
        self.assertIn("no such file", err)
        status, _, err = run_main(tool, [os.path.join(self.tmp.name, "norun"), "--deck",
                                         self.deck, "--data", self.data])
        self.assertEqual(status, 1)
        status, _, err = run_main(tool, [self.inside, "--deck", self.deck, "--align", "x"])
        self.assertEqual(status, 2)


if __name__ == "__main__":
    unittest.main()

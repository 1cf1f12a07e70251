#!/usr/bin/python3
"""tools/compare_wedge on synthetic run directories (rcforc, rbdout, d3hsp in the solver's
layouts, made from the Sydow curve plus noise), and the ASCII readers on LS-DYNA variants."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, HERE)

import synthetic_run  # noqa: E402
from pontoon_tools import lsdyna_ascii as la  # noqa: E402
from pontoon_tools import wedge  # noqa: E402
from pontoon_tools import water_entry as we  # noqa: E402
from pontoon_tools import wedge_compare as wc  # noqa: E402

TOOL = os.path.join(ROOT, "tools", "compare_wedge")
KEYS = ("peak_force", "peak_time", "peak_force_raw", "peak_time_raw", "peak_force_error",
        "peak_force_raw_error", "peak_time_error", "penetration", "penetration_time",
        "penetration_error", "penetration_at_end_of_run", "run_time_s", "particles", "filter",
        "analytic", "gravity", "force_units", "force_scale", "force_component", "plots",
        "warnings", "peak_between_bounds", "termination", "dim", "deadrise_deg")


def make_deck(path, dim, thickness=None):
    """A small deck written in-process, as tools/wedge_deck writes it."""
    model = wedge.WedgeModel(deadrise=30, half_breadth=0.1, dim=dim, scheme="vgms",
                             dense_size="M2", dense_dx=0.003, coarse_dx=0.006,
                             thickness=thickness)
    with open(path, "w") as fh:
        wedge.DeckWriter(model, "tools/wedge_deck (test)", os.path.basename(path)).write(fh)
    return wedge.read_deck_parameters(path)


from tool_loader import load_tool, run_main  # noqa: E402,F401


class Synthetic(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        cls.deck2 = os.path.join(t, "w2.k")
        cls.p2 = make_deck(cls.deck2, 2)
        cls.deck3 = os.path.join(t, "w3.k")
        cls.p3 = make_deck(cls.deck3, 3, 0.012)
        cls.run2 = os.path.join(t, "run2")
        synthetic_run.write_run(cls.run2, cls.p2, end_time=0.045, noise=0.05, seed=3)
        cls.res2 = wc.compare(cls.run2, deck=cls.deck2, plot_dir=os.path.join(t, "plots"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_keys_and_peak(self):
        r = self.res2
        for key in KEYS:
            self.assertIn(key, r)
        self.assertEqual(r["dim"], 2)
        self.assertEqual(r["force_component"], "y")
        self.assertEqual(r["force_units"], "N/m")
        self.assertEqual(r["force_scale"], 2.0)
        self.assertEqual(r["filter"]["window_s"], wc.DEFAULT_WINDOW)
        self.assertEqual(r["filter"]["window_samples"], 201)
        # 5 % noise averaged over 51 samples: the filtered peak is within 3 % of Sydow,
        # the raw peak is well above it
        self.assertLess(abs(r["peak_force_error"]), 0.03, r["peak_force_error"])
        self.assertGreater(r["peak_force_raw_error"], r["peak_force_error"] + 0.03)
        self.assertLess(abs(r["peak_time"] - r["analytic"]["sydow"]["peak_time"]), 2.0e-3)
        self.assertTrue(r["peak_between_bounds"])
        self.assertTrue(r["gravity"])
        # penetration at 40 ms: rbdout keeps 5 digits
        self.assertEqual(r["penetration_time"], 0.04)
        self.assertFalse(r["penetration_at_end_of_run"])
        self.assertLess(abs(r["penetration_error"]), 2e-4)
        self.assertAlmostEqual(r["run_time_s"], 12.5)
        self.assertEqual(r["particles"], self.p2["particles"])
        self.assertEqual(r["termination"], "normal")
        self.assertEqual(r["warnings"], [])
        # the thesis wedge per metre: Sydow peak with gravity 61.4 N / 0.333 m
        self.assertAlmostEqual(r["analytic"]["sydow"]["peak_force"] * 0.333, 61.4, delta=0.05)

    def test_speed_fit(self):
        """The momentum model fitted to the wedge speed recovers the wetting factor of the
        motion it was made from (rbdout keeps 5 digits), whatever the force noise."""
        r = self.res2
        self.assertAlmostEqual(r["speed_fit"]["k_over_sydow"], 1.0, delta=1e-3)
        self.assertLess(abs(r["speed_fit"]["peak_force_error"]), 1e-3)
        run = os.path.join(self.tmp.name, "run_sim")
        synthetic_run.write_run(run, self.p2, end_time=0.03, noise=0.3, model="similarity")
        r = wc.compare(run, deck=self.deck2, plots=False)
        k_ratio = we.wetting_factor("similarity", 30) / we.wetting_factor("sydow", 30)
        self.assertAlmostEqual(r["speed_fit"]["k_over_sydow"], k_ratio, delta=1e-3)
        self.assertLess(abs(r["speed_fit"]["peak_force_error_similarity"]), 1e-3)
        self.assertAlmostEqual(r["speed_fit"]["window_s"][1], 2 * r["analytic"]["sydow"]["peak_time"])

    def test_plots(self):
        self.assertEqual(len(self.res2["plots"]), 2)
        for path in self.res2["plots"]:
            with open(path, "rb") as fh:
                self.assertEqual(fh.read(8), b"\x89PNG\r\n\x1a\n")

    def test_cli_json(self):
        proc = subprocess.run([TOOL, self.run2, "--deck", self.deck2, "--no-plots"],
                              capture_output=True, text=True)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        r = json.loads(proc.stdout)
        self.assertAlmostEqual(r["peak_force"], self.res2["peak_force"], places=9)
        self.assertEqual(r["plots"], [])

    def test_3d_bias_and_short_run(self):
        run = os.path.join(self.tmp.name, "run3")
        synthetic_run.write_run(run, self.p3, end_time=0.02, noise=0.0, bias=0.10)
        r = wc.compare(run, deck=self.deck3, plots=False)
        self.assertEqual(r["force_component"], "z")
        self.assertEqual(r["force_units"], "N")
        self.assertAlmostEqual(r["force_scale"], 2 * 0.333 / 0.012)
        self.assertAlmostEqual(r["peak_force_error"], 0.10, delta=0.002)
        self.assertAlmostEqual(r["analytic"]["sydow"]["peak_force"], 61.4, delta=0.05)
        # against the similarity-coefficient model (64.37 N with gravity at 30 deg):
        # 1.10 x 61.41 / 64.37 - 1
        self.assertAlmostEqual(r["analytic"]["similarity"]["peak_force"], 64.37, delta=0.05)
        self.assertAlmostEqual(r["peak_force_error_similarity"], 1.10 * 61.41 / 64.37 - 1, delta=0.003)
        self.assertTrue(r["penetration_at_end_of_run"])
        self.assertAlmostEqual(r["penetration_time"], 0.02)
        self.assertTrue(any("before" in w for w in r["warnings"]))
        # without gravity the analytic peak is the closed form of the thesis (49.7 N)
        r = wc.compare(run, deck=self.deck3, plots=False, gravity=False)
        self.assertAlmostEqual(r["analytic"]["sydow"]["peak_force"], 49.7, delta=0.05)
        self.assertFalse(r["gravity"])
        self.assertTrue(r["deck_gravity"])

    def test_deck_in_run_dir_and_header_text(self):
        run = os.path.join(self.tmp.name, "run_copy")
        shutil.copytree(self.run2, run)
        with open(self.deck2) as fh:
            text = fh.read()
        with open(os.path.join(run, "deck.k"), "w") as fh:
            fh.write("".join(ln for ln in text.splitlines(True)
                             if not ln.startswith(wedge.PARAMS_TAG)))
        r = wc.compare(run, plots=False)
        self.assertEqual(r["parameters_source"], "header text")
        self.assertAlmostEqual(r["peak_force"], self.res2["peak_force"], places=9)
        self.assertEqual(r["particles"], self.p2["particles"])

    def test_failures(self):
        t = self.tmp.name
        cases = []
        cases.append(([os.path.join(t, "nowhere")], "run directory not found"))
        empty = os.path.join(t, "empty")
        os.makedirs(empty, exist_ok=True)
        cases.append(([empty], "--deck"))
        cases.append(([empty, "--deck", self.deck2], "rcforc not found"))
        only_rc = os.path.join(t, "only_rc")
        os.makedirs(only_rc, exist_ok=True)
        shutil.copy(os.path.join(self.run2, "rcforc"), only_rc)
        cases.append(([only_rc, "--deck", self.deck2], "rbdout not found"))
        cases.append(([self.run2, "--deck", os.path.join(t, "missing.k")], "deck not found"))
        bad = os.path.join(t, "bad.k")
        with open(bad, "w") as fh:
            fh.write("*KEYWORD\n*END\n")
        cases.append(([self.run2, "--deck", bad], "is not a tools/wedge_deck deck"))
        garbage = os.path.join(t, "garbage")
        os.makedirs(garbage, exist_ok=True)
        for name in ("rcforc", "rbdout"):
            with open(os.path.join(garbage, name), "w") as fh:
                fh.write("nothing here\n")
        cases.append(([garbage, "--deck", self.deck2], "no contact force lines"))
        for args, word in cases:
            with self.subTest(args=args):
                try:
                    wc.compare(args[0], deck=args[2] if len(args) > 2 else None, plots=False)
                except wc.CompareError as err:
                    self.assertIn(word, str(err))
                else:
                    self.fail("no error for %s" % args)
        cli = load_tool(TOOL, "compare_wedge_cli")
        status, out, err = run_main(cli, [os.path.join(t, "nowhere")])
        self.assertEqual(status, 1)
        self.assertIn("compare_wedge: error: run directory not found", err)
        self.assertEqual(out, "")
        status, out, err = run_main(cli, [self.run2, "--window", "-1"])
        self.assertEqual(status, 2)
        self.assertIn("--window", err)


class Readers(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as fh:
            fh.write(text)
        return path

    def test_rcforc_lsdyna_variants(self):
        text = (" title\n                         ls-dyna R13.1                  date 01/02/2023\n"
                "\n{BEGIN LEGEND}\n Entity #        Title\n        1     sph - wedge\n"
                "\n{END LEGEND}\n"
                "  SURFA           1 time 1.00000E-05  x  1.00000E+00  y  0.00000E+00  z "
                "-2.00000E+00 mass  0.00000E+00\n"
                "  mx  0.00000E+00  my  0.00000E+00  mz  0.00000E+00\n"
                "  SURFB           1 time 1.00000E-05  x -1.00000E+00  y  0.00000E+00  z "
                " 2.00000E+00 mass  1.00000E+00\n"
                "  slave           2 time 1.00000E-05  x  0.00000E+00  y  0.00000E+00  z "
                "-3.00000E+00 mass  0.00000E+00\n"
                "  SURFA           1 time 2.00000E-05  x  0.00000E+00  y  0.00000E+00  z "
                "-1.00000E+00 mass  0.00000E+00\n")
        rc = la.read_rcforc(self.write("rcforc", text))
        self.assertEqual(sorted(rc), [1, 2])
        self.assertEqual(len(rc[1]["master"]), 1)
        ts, fs = la.contact_force_on_reference(rc)
        # interface 1 has master lines (its slave-only second time is not used), interface 2
        # only slave lines (negated); only the time both report is kept
        self.assertEqual(ts, [1e-5])
        self.assertAlmostEqual(fs[0][2], 2.0 + 3.0)
        ts, fs = la.contact_force_on_reference(rc, [2])
        self.assertEqual(len(ts), 1)

    def test_rbdout_fixed_columns(self):
        text = ("1\n\n  r i g i d   b o d y   m o t i o n   a t  cycle=      10    time=   "
                "1.000000E-03\n\n rigid body       1\n"
                "   global             x           y           z          x-rot       y-rot"
                "       z-rot\n"
                "   coordinates:    1.0000E+00-2.0000E+00 3.0000E+00\n"
                " displacements:   -1.0000E-03-1.2810E-03 0.0000E+00 0.0000E+00 0.0000E+00"
                " 0.0000E+00\n"
                "    velocities:    0.0000E+00-1.2810E+00 0.0000E+00 0.0000E+00 0.0000E+00"
                " 0.0000E+00\n"
                " output in principal or user defined local coordinate directions\n"
                " displacements:    9.0000E+00 9.0000E+00 9.0000E+00 0.0000E+00 0.0000E+00"
                " 0.0000E+00\n"
                "\n nodal rigid body       5\n"
                " displacements:    1.0000E+00 0.0000E+00 0.0000E+00 0.0000E+00 0.0000E+00"
                " 0.0000E+00\n")
        b = la.read_rbdout(self.write("rbdout", text))
        self.assertEqual(sorted(b), [-5, 1])
        self.assertEqual(b[1]["time"], [1e-3])
        self.assertEqual(b[1]["displacement"], [(-1e-3, -1.281e-3, 0.0)])
        self.assertEqual(b[1]["coordinates"], [(1.0, -2.0, 3.0)])

    def test_d3hsp_lsdyna(self):
        text = (" number of sph particles ........  12345\n"
                "  T o t a l s            4.5270E+02  100.00     4.5400E+02  100.00\n"
                " Elapsed time     454 seconds (   0 hours  7 min. 34 sec.) for   12345 cycles\n"
                " N o r m a l    t e r m i n a t i o n                   01/02/23 10:07:34\n")
        info = la.read_d3hsp(self.write("d3hsp", text))
        self.assertEqual(info["sph_particles"], 12345)
        self.assertEqual(info["run_time_s"], 454.0)
        self.assertEqual(info["termination"], "normal")
        info = la.read_d3hsp(self.write("d3hsp2", text.replace("Elapsed", "Gone")))
        self.assertEqual(info["run_time_s"], 454.0)
        self.assertEqual(info["run_time_source"], "d3hsp timing totals")
        # no timing table: the start and termination stamps (the solver's d3hsp layout)
        text = ("     Date: 12/13/2026      Time: 07:00:00\n\n"
                "\n E r r o r   t e r m i n a t i o n                      12/13/2026 07:02:05\n")
        info = la.read_d3hsp(self.write("d3hsp3", text))
        self.assertEqual(info["run_time_s"], 125.0)
        self.assertEqual(info["termination"], "error")

    def test_glstat(self):
        run = os.path.join(self.tmp.name, "g")
        p = {"dim": 2, "mass": 1.639, "length": 0.333, "velocity": 1.281, "deadrise": 30.0,
             "gravity": 9.81, "force_scale": 2.0, "particles": 10}
        synthetic_run.write_run(run, p, end_time=0.002)
        blocks = la.read_glstat(os.path.join(run, "glstat"))
        self.assertEqual(len(blocks), 3)
        self.assertEqual(blocks[1]["time"], 1e-3)
        self.assertEqual(blocks[1]["hourglass energy"], 0.0)

    def test_moving_average(self):
        ts = [i * 1e-3 for i in range(11)]
        ys = [0.0] * 5 + [11.0] + [0.0] * 5
        f = wc.moving_average(ts, ys, 0.0105)
        self.assertAlmostEqual(f[5], 1.0)
        self.assertEqual(f[0], 0.0)
        self.assertEqual(wc.moving_average(ts, ys, 0.0), ys)

    def test_peak_only_where_the_window_is_whole(self):
        # a smooth hump peaking at 10 ms and one spike in the last sample: the shrunken window
        # at the end would make the spike the peak
        import math
        ts = [i * 1e-4 for i in range(201)]
        ys = [100.0 * math.sin(math.pi * t / 0.02) for t in ts]
        ys[-1] = 500.0
        lo, hi = wc.full_window_range(ts, 0.002)
        self.assertEqual((ts[lo], ts[hi - 1]), (ts[10], ts[190]))
        self.assertEqual(wc.full_window_range(ts[:15], 0.002), (0, 15))
        filt = wc.moving_average(ts, ys, 0.002)
        self.assertGreater(filt[-1], 400.0)  # the end is the raw spike
        i = max(range(lo, hi), key=filt.__getitem__)
        self.assertAlmostEqual(ts[i], 0.010, delta=1e-4)


class SimilarityFit(unittest.TestCase):
    """--similarity: F/(rho V^3 t) fitted from a synthetic constant-velocity rcforc."""

    def test_fit(self):
        import random
        with tempfile.TemporaryDirectory() as t:
            deck = os.path.join(t, "c.k")
            model = wedge.WedgeModel(deadrise=30, half_breadth=0.1, dim=2, scheme="initial",
                                     dense_dx=0.004, velocity=10.0, drive="constant",
                                     end_time=0.002)
            with open(deck, "w") as fh:
                wedge.DeckWriter(model, "tools/wedge_deck (test)", "c.k").write(fh)
            p = wedge.read_deck_parameters(deck)
            self.assertEqual((p["drive"], p["gravity"]), ("constant", 0.0))
            run = os.path.join(t, "run")
            os.makedirs(run)
            rng = random.Random(2)
            coef = 1.03 * 14.139          # 3 % above the similarity value
            rc = [synthetic_run.header("synthetic constant-velocity run"), "\n\n"]
            for i in range(201):
                tt = i * 1.0e-5
                f = coef * 1000.0 * 10.0 ** 3 * tt * (1.0 + rng.gauss(0.0, 0.1)) / 2.0
                rc.append("  master%11d time%12.5E  x %12.5E  y %12.5E  z %12.5E mass %12.5E\n"
                          % (1, tt, 0.0, f, 0.0, 0.0))
            with open(os.path.join(run, "rcforc"), "w") as fh:
                fh.write(synthetic_run.unsign_zeros("".join(rc)))
            r = wc.similarity_compare(run, deck=deck, plots=False)
            fc = r["force_coefficient"]
            self.assertEqual(fc["similarity"], 14.139)
            self.assertAlmostEqual(fc["through_origin"], coef, delta=0.02 * coef)
            self.assertAlmostEqual(fc["error_through_origin"], 0.03, delta=0.02)
            self.assertAlmostEqual(fc["slope"], coef, delta=0.06 * coef)
            self.assertEqual(r["window"][0], 0.4 * 2.0e-3)
            # no d3plot.pvd: the pressure peak is not measured, with a warning
            self.assertNotIn("pressure_peak", r)
            self.assertTrue(any("pressure peak" in w for w in r["warnings"]))
            # a free-drop deck is flagged
            free = os.path.join(t, "f.k")
            m2 = wedge.WedgeModel(deadrise=30, half_breadth=0.1, dim=2, scheme="initial",
                                  dense_dx=0.004)
            with open(free, "w") as fh:
                wedge.DeckWriter(m2, "tools/wedge_deck (test)", "f.k").write(fh)
            r2 = wc.similarity_compare(run, deck=free, plots=False)
            self.assertTrue(any("constant velocity" in w for w in r2["warnings"]))


if __name__ == "__main__":
    unittest.main()

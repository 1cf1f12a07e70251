#!/usr/bin/python3
"""tools/mesh_study: the three-grid analysis on synthetic data of known order, the selectors
and the template, and an end-to-end run with a stand-in generator and solver
(mesh_fake_solver.py: histories with an order-2 error, one with alternating changes)."""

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

from pontoon_tools import mesh_study as ms  # noqa: E402
from tool_loader import load_tool, run_main  # noqa: E402

TOOL = os.path.join(ROOT, "tools", "mesh_study")
FAKE = os.path.join(HERE, "mesh_fake_solver.py")


def f_of_h(h, f0=3.0, c=50.0, p=2.0):
    return f0 + c * h ** p


class Analysis(unittest.TestCase):
    def test_order_two_recovered_constant_ratio(self):
        hs = (1e-3, 2e-3, 4e-3)             # finest first
        res = ms.analyse_scalar([f_of_h(h) for h in hs], 2.0)
        self.assertEqual(res["status"], "converging")
        self.assertEqual(res["kind"], "monotonic")
        self.assertAlmostEqual(res["p"], 2.0, delta=1e-6)
        self.assertAlmostEqual(res["extrapolated"], 3.0, delta=1e-9)
        # GCI band: 1.25 |f1-f2|/(r^p-1) = 1.25 * 50 * 3e-6 / 3
        self.assertAlmostEqual(res["uncertainty"], 1.25 * 50.0 * 3e-6 / 3.0, delta=1e-15)
        self.assertAlmostEqual(res["gci"], res["uncertainty"] / f_of_h(1e-3), delta=1e-15)
        # the exact value lies inside the band
        self.assertLessEqual(abs(res["extrapolated"] - 3.0), res["uncertainty"])

    def test_other_orders_and_decreasing_error(self):
        for p in (1.0, 1.5, 3.0):
            hs = (0.1, 0.2, 0.4)
            res = ms.analyse_scalar([f_of_h(h, 1.0, -2.0, p) for h in hs], 2.0)
            self.assertAlmostEqual(res["p"], p, delta=1e-6)
            self.assertAlmostEqual(res["extrapolated"], 1.0, delta=1e-9)

    def test_order_two_non_constant_ratio(self):
        hs = (1.0e-3, 1.5e-3, 3.3e-3)        # r21 = 1.5, r32 = 2.2
        res = ms.analyse_scalar([f_of_h(h) for h in hs], 1.5, 2.2)
        self.assertEqual(res["status"], "converging")
        self.assertAlmostEqual(res["p"], 2.0, delta=1e-6)
        self.assertAlmostEqual(res["extrapolated"], 3.0, delta=1e-9)
        # the constant-ratio formula would be wrong here
        self.assertGreater(abs(math.log(abs((f_of_h(3.3e-3) - f_of_h(1.5e-3))
                                            / (f_of_h(1.5e-3) - f_of_h(1e-3)))) / math.log(1.5)
                               - 2.0), 0.5)

    def test_oscillatory_and_divergent(self):
        # changes of alternating sign
        res = ms.analyse_scalar([1.0, 1.1, 0.7], 2.0)
        self.assertEqual(res["kind"], "oscillatory convergence")
        self.assertEqual(res["status"], "oscillatory")
        self.assertIsNone(res["extrapolated"])
        self.assertIsNone(res["uncertainty"])
        self.assertIn("alternate in sign", res["message"])
        res = ms.analyse_scalar([1.0, 1.5, 1.3], 2.0)
        self.assertEqual(res["kind"], "oscillatory divergence")
        self.assertIsNone(res["extrapolated"])
        # the change grows under refinement
        res = ms.analyse_scalar([1.0, 1.4, 1.6], 2.0)
        self.assertEqual(res["status"], "divergent")
        self.assertLess(res["p"], 0.0)
        self.assertIsNone(res["extrapolated"])
        self.assertIn("does not shrink", res["message"])

    def test_order_out_of_range_and_noise(self):
        # p = log2(1000) ~ 10: monotonic but not believable
        res = ms.analyse_scalar([1.0, 1.0 + 1e-4, 1.0 + 1e-4 + 1e-1], 2.0)
        self.assertEqual(res["kind"], "monotonic")
        self.assertEqual(res["status"], "order out of range")
        self.assertAlmostEqual(res["p"], math.log2(1000.0), delta=1e-9)
        self.assertIsNone(res["extrapolated"])
        self.assertIn("outside the sane range", res["message"])
        res = ms.analyse_scalar([1.0, 1.0 + 1e-9, 1.0 + 5e-9], 2.0, floor=1e-6)
        self.assertEqual(res["status"], "below noise")
        self.assertIsNone(res["p"])

    def test_history_known_order(self):
        ts = [0.01 * k for k in range(101)]
        hs = (0.01, 0.02, 0.04)
        f = [[math.sin(3 * t) + 40.0 * h * h * (1.0 + t) for t in ts] for h in hs]
        res = ms.analyse_history(f[0], f[1], f[2], 2.0)
        self.assertEqual(res["status"], "converging")
        self.assertAlmostEqual(res["p"], 2.0, delta=1e-6)
        self.assertAlmostEqual(res["p_max_norm"], 2.0, delta=1e-6)
        self.assertEqual(res["times_above_floor"], 101)
        for t, e, u in zip(ts, res["extrapolated"], res["uncertainty"]):
            self.assertAlmostEqual(e, math.sin(3 * t), delta=1e-9)
            self.assertGreater(u, 0.0)
        self.assertAlmostEqual(res["e21_max"], 40.0 * 3e-4 * 2.0, delta=1e-12)

    def test_history_round_off_times_are_left_out(self):
        # the changes vanish at t <= 0.2 (all refinements agree there): those times give no
        # order and do not spoil the median
        ts = [0.01 * k for k in range(101)]
        hs = (0.01, 0.02, 0.04)
        f = [[1.0 + (40.0 * h ** 1.5 * (t - 0.2) if t > 0.2 else 0.0) for t in ts] for h in hs]
        res = ms.analyse_history(f[0], f[1], f[2], 2.0)
        self.assertEqual(res["status"], "converging")
        self.assertLess(res["times_above_floor"], 85)
        self.assertAlmostEqual(res["p"], 1.5, delta=1e-6)
        self.assertIsNone(res["p_per_time"][0])

    def test_history_oscillatory(self):
        ts = [0.01 * k for k in range(51)]
        f = [[1.0 + t + s * 0.1 * h for t in ts] for s, h in ((1, 1.0), (-1, 2.0), (1, 4.0))]
        res = ms.analyse_history(f[0], f[1], f[2], 2.0)
        self.assertEqual(res["status"], "oscillatory")
        self.assertIsNone(res["p"])
        self.assertIsNone(res["extrapolated"])
        self.assertIn("51 of 51", res["message"])

    def test_common_grid_and_interpolation(self):
        a = ([0.0, 0.1, 0.2, 0.3, 0.4], [0.0] * 5)
        b = ([0.05, 0.15, 0.25, 0.35], [0.0] * 4)
        c = ([k * 0.01 for k in range(41)], [0.0] * 41)
        grid = ms.common_grid([a, b, c])
        self.assertEqual(grid, [0.1, 0.2, 0.3])
        with self.assertRaises(ms.la.HistoryError):
            ms.common_grid([([0.0, 1.0], [0, 0]), ([2.0, 3.0], [0, 0])])


class Options(unittest.TestCase):
    def test_selectors(self):
        s = ms.parse_selector("rbdout.3:vz")
        self.assertEqual((s["file"], s["id"], s["column"]), ("rbdout", 3, "vz"))
        s = ms.parse_selector("glstat:kinetic_energy")
        self.assertEqual((s["file"], s["id"]), ("glstat", None))
        s = ms.parse_selector("rcforc:fy@t=1.5e-3", scalar=True)
        self.assertEqual((s["reducer"], s["at"]), ("at", 1.5e-3))
        for bad, scalar, text in (("rbdout:speed", False, "rbdout columns"),
                                  ("rcforc:mz", False, "fx, fy, fz"),
                                  ("d3plot:x", False, "glstat, rbdout or"),
                                  ("glstat.2:kinetic_energy", False, "no ids"),
                                  ("rcforc:fy", True, "@WHAT"),
                                  ("rcforc:fy@mean", True, "unknown 'mean'"),
                                  ("rcforc:fy@max", False, "--scalar")):
            with self.assertRaises(ms.StudyError) as cm:
                ms.parse_selector(bad, scalar=scalar)
            self.assertIn(text, str(cm.exception))

    def test_template_and_levels(self):
        cmd = ms.expand_template("gen --dense {h} --coarse {h*2} --z {h/4} -o {deck} -l {level}",
                                 "2e-3", "/tmp/a b.k", 1)
        self.assertEqual(cmd, ["gen", "--dense", "2e-3", "--coarse", "0.004", "--z", "0.0005",
                               "-o", "/tmp/a b.k", "-l", "1"])
        with self.assertRaises(ms.StudyError):
            ms.expand_template("gen {h}", "1", "x.k", 0)
        with self.assertRaises(ms.StudyError) as cm:
            ms.expand_template("gen {h} {deck} {H}", "1", "x.k", 0)
        self.assertIn("{H}", str(cm.exception))
        levels, ratios = ms.refinement_levels(["1e-3", "4e-3", "2e-3"])
        self.assertEqual([lv["value_text"] for lv in levels], ["4e-3", "2e-3", "1e-3"])
        self.assertEqual(ratios, [2.0, 2.0])
        levels, ratios = ms.refinement_levels(["40", "20", "60"], parameter="count")
        self.assertEqual([lv["value_text"] for lv in levels], ["20", "40", "60"])
        self.assertEqual(ratios, [2.0, 1.5])
        levels, ratios = ms.refinement_levels(["1", "2", "3", "4"], ratio=2.0)
        self.assertEqual([lv["value_text"] for lv in levels], ["1", "2", "3", "4"])
        self.assertEqual(ratios, [2.0, 2.0, 2.0])
        for bad in (["1", "2"], ["1", "x", "3"], ["1", "1", "2"], ["1", "-2", "3"]):
            with self.assertRaises(ms.StudyError):
                ms.refinement_levels(bad)


class EndToEnd(unittest.TestCase):
    def study(self, tmp, values, extra=(), env=None):
        out = os.path.join(tmp, "study")
        args = ["-o", out, "--pontoon", FAKE, "--gen", FAKE + " gen --h {h} -o {deck}",
                "--values", values, "--history", "glstat:kinetic_energy",
                "--history", "rbdout:vy", "--history", "rcforc.1:fy",
                "--scalar", "rbdout.1:vy@t=5e-4", "--scalar", "glstat:kinetic_energy@max"]
        args += list(extra)
        saved = dict(os.environ)
        os.environ.update(env or {})
        try:
            status, _, err = run_main(load_tool(TOOL, "mesh_study_cli"), args)
        finally:
            os.environ.clear()
            os.environ.update(saved)
        return out, status, err

    def test_stand_in_study(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, status, err = self.study(tmp, "4e-3,2e-3,1e-3,0.5e-3")
            # the oscillatory force makes the exit status 4; the report is complete
            self.assertEqual(status, 4, err)
            self.assertIn("rcforc.1:fy: oscillatory", err)
            for name in ("mesh_study.md", "mesh_study.json", "mesh_study.png"):
                self.assertTrue(os.path.isfile(os.path.join(out, name)), name)
            with open(os.path.join(out, "mesh_study.json")) as fh:
                res = json.load(fh)
            levels = res["levels"]
            self.assertEqual([lv["status"] for lv in levels], ["ok"] * 4)
            self.assertIn("--threads 1", levels[0]["run_command"])
            self.assertIn("--quiet", levels[0]["run_command"])
            r = res["result"]
            self.assertEqual(len(r["triplets"]), 2)
            self.assertEqual(r["triplets"][0]["levels"], [3, 2, 1])
            ke = r["histories"]["glstat:kinetic_energy"]
            # the runs' output times differ; the common grid is the coarsest run's
            self.assertGreater(len(ke["time"]), 50)
            T = 1.0e-3
            for tri in ke["triplets"]:
                self.assertEqual(tri["status"], "converging")
                # 5 significant digits in the files: p within 0.01
                self.assertAlmostEqual(tri["p"], 2.0, delta=0.01)
                for t, e, u in zip(ke["time"], tri["extrapolated"], tri["uncertainty"]):
                    exact = 2.0 + 3.0 * t / T
                    self.assertLess(abs(e - exact), max(u, 2e-4))
            vy = r["histories"]["rbdout:vy"]["triplets"][0]
            self.assertEqual(vy["status"], "converging")
            self.assertAlmostEqual(vy["p"], 2.0, delta=0.01)
            fy = r["histories"]["rcforc.1:fy"]["triplets"][0]
            self.assertEqual(fy["status"], "oscillatory")
            self.assertIsNone(fy["extrapolated"])
            s = r["scalars"]["rbdout.1:vy@t=5e-4"]["triplets"][0]
            self.assertEqual(s["status"], "converging")
            self.assertAlmostEqual(s["p"], 2.0, delta=0.01)
            self.assertAlmostEqual(s["extrapolated"], -1.281 + 50.0 * 5e-4, delta=2e-4)
            s = r["scalars"]["glstat:kinetic_energy@max"]["triplets"][0]
            self.assertAlmostEqual(s["extrapolated"], 5.0, delta=2e-4)
            with open(os.path.join(out, "mesh_study.md")) as fh:
                md = fh.read()
            self.assertIn("| `glstat:kinetic_energy` | 3,2,1 |", md)
            self.assertIn("oscillatory: the changes alternate in sign", md)
            self.assertIn("| `glstat:kinetic_energy@max` | 3,2,1 |", md)
            with open(os.path.join(out, "mesh_study.png"), "rb") as fh:
                self.assertEqual(fh.read(4), b"\x89PNG")

    def test_converging_only_exit_zero(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "study")
            args = ["-o", out, "--pontoon", FAKE, "--gen", FAKE + " gen --h {h} -o {deck}",
                    "--values", "1e-3,2e-3,4e-3", "--history", "rbdout:vy"]
            status, _, err = run_main(load_tool(TOOL, "mesh_study_cli"), args)
            self.assertEqual(status, 0, err)
            self.assertIn("rbdout:vy: converging, p = 2", err)

    def test_failed_refinement(self):
        with tempfile.TemporaryDirectory() as tmp:
            out, status, err = self.study(tmp, "4e-3,2e-3,1e-3", env={"MESH_FAKE_FAIL": "2e-3"})
            self.assertEqual(status, 3, err)
            self.assertIn("level 1 (2e-3) failed: solver exit 1", err)
            self.assertIn("DTMIN", err)
            with open(os.path.join(out, "mesh_study.md")) as fh:
                md = fh.read()
            self.assertIn("No analysis", md)
            self.assertIn("failed: solver exit 1", md)
            self.assertFalse(os.path.exists(os.path.join(out, "mesh_study.png")))

    def test_missing_history_and_bad_options(self):
        cli = load_tool(TOOL, "mesh_study_cli")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "study")
            base = ["-o", out, "--pontoon", FAKE, "--gen", FAKE + " gen --h {h} -o {deck}"]
            status, _, err = run_main(cli, base + ["--values", "4e-3,2e-3,1e-3", "--history",
                                                   "glstat:hourglass_energy"])
            self.assertEqual(status, 3, err)
            self.assertIn("no 'hourglass_energy'", err)
            self.assertIn("kinetic_energy", err)
            status, _, err = run_main(cli, base + ["--values", "4e-3,2e-3", "--history",
                                                   "rbdout:vy"])
            self.assertEqual(status, 2)
            self.assertIn("at least three", err)
            status, _, err = run_main(cli, base + ["--values", "4e-3,2e-3,1e-3"])
            self.assertEqual(status, 2)
            self.assertIn("nothing to compare", err)
            status, _, err = run_main(cli, ["-o", out, "--pontoon", os.path.join(tmp, "none"),
                                            "--gen", "x {h} {deck}", "--values", "1,2,3",
                                            "--history", "rbdout:vy"])
            self.assertEqual(status, 1)
            self.assertIn("not found", err)


if __name__ == "__main__":
    unittest.main()

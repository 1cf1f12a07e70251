#!/usr/bin/python3
"""tools/stress_sweep: its design, its decks, and how it classifies runs, fed with synthetic
outputs (stress_outputs.py) and a stand-in solver (stress_fake_solver.py).  With $PONTOON set
(ctest passes the built solver) one tiny real dam break also goes through the classifier."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, HERE)

from pontoon_tools import stress_sweep as ss  # noqa: E402
from pontoon_tools import vtkxml  # noqa: E402
import stress_outputs as so  # noqa: E402
from tool_loader import load_tool, run_main  # noqa: E402

TOOL = os.path.join(ROOT, "tools", "stress_sweep")
FAKE = os.path.join(HERE, "stress_fake_solver.py")
NORMAL_OUT = ("normal termination: ENDTIM reached at cycle 100 (t = 1.000000e-03) after 0.10 s\n"
              "energies: kinetic 1.0  internal 0.5  hourglass 0.0  external work 0.0  ratio "
              "0.998000\n")


class Classify(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def classify(self, rc, stdout="", stderr="", **kw):
        return ss.classify(self.dir, rc, stdout, stderr, bounds=so.TANK, dx=0.005, **kw)

    def test_clean_normal_run(self):
        so.write_run(self.dir)
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "normal", r["reason"])
        self.assertEqual((r["cycles"], r["time"], r["energy_ratio"]), (100, 1e-3, 0.998))
        self.assertEqual(r["states"], 2)
        self.assertEqual(r["outside"], 0)

    def test_nan_in_glstat_with_exit_0_fails(self):
        so.write_run(self.dir, nan_glstat=True)
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "FAIL")
        self.assertIn("NaN/Inf in output with a normal exit", r["reason"])
        self.assertEqual(r["nan_files"], ["glstat:14"])

    def test_nan_in_a_d3plot_array_with_exit_0_fails(self):
        so.write_run(self.dir, nan_state=True)
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "FAIL")
        self.assertEqual(r["nan_states"], ["d3plot_0001.vtm/sph/pressure"])

    def test_particle_outside_the_tank_fails(self):
        so.write_run(self.dir, leak=True)
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "FAIL")
        self.assertEqual(r["outside"], 1)
        self.assertAlmostEqual(r["excursion"], 0.004)
        self.assertIn("1 particle(s) outside the tank", r["reason"])

    def test_deactivated_particle_outside_is_not_counted(self):
        so.write_run(self.dir, leak_inactive=True)
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "normal", r["reason"])

    def test_named_stops(self):
        so.write_run(self.dir)
        for text, name in (
                ("time step below DTMIN: dt 1e-12 < TSMIN 1e-9", "time step below DTMIN"),
                ("energy ratio out of bounds: 1.62 > 1.5", "energy ratio out of bounds"),
                ("NaN or infinite value: node 12", "NaN or infinite value"),
                ("SPH particle 41 (part 2): non-finite or non-positive state (rho = nan)",
                 "SPH particle 41 (part 2)"),
                ("negative volume in solid 7 of part 3 at cycle 40", "negative volume in solid 7 "
                 "of part 3 at cycle 40")):
            r = self.classify(1, "error termination at cycle 12 (t = 1e-05) after 0.1 s\n",
                              "pontoon run: error termination: %s\n" % text)
            self.assertEqual(r["result"], "stop", text)
            self.assertEqual(r["stop"], name)
            self.assertEqual(r["reason"], text)

    def test_nan_after_a_named_stop_is_noted_not_failed(self):
        so.write_run(self.dir, nan_glstat=True)
        r = self.classify(1, "", "pontoon run: error termination: NaN or infinite value: x\n")
        self.assertEqual(r["result"], "stop")
        self.assertIn("[NaN/Inf in output]", r["reason"])

    def test_failures_without_a_diagnosis(self):
        so.write_run(self.dir)
        cases = [
            ((-11, NORMAL_OUT, ""), "crash (killed by SIGSEGV)"),
            ((1, "", ""), "exit 1 without a diagnosis"),
            ((1, "", "pontoon run: error termination\n"), "error termination without a diagnosis"),
            ((1, "", "pontoon run: error termination: internal error: std::bad_alloc\n"),
             "exit 1: internal error: std::bad_alloc"),
            ((2, "", "d.k:3: error: *FOO: unknown keyword\n"),
             "exit 2: d.k:3: error: *FOO: unknown keyword"),
            ((0, "done\n", ""), "exit 0 without \"normal termination\""),
        ]
        for (rc, out, err), reason in cases:
            r = self.classify(rc, out, err)
            self.assertEqual((r["result"], r["reason"]), ("FAIL", reason))
        r = self.classify(None, "", "", timed_out=True)
        self.assertEqual((r["result"], r["reason"]), ("FAIL", "timeout"))

    def test_unreadable_d3plot_with_exit_0_fails(self):
        so.write_run(self.dir)
        with open(os.path.join(self.dir, "d3plot_0001", "d3plot_0001_0.vtp"), "wb") as fh:
            fh.write(b"<VTKFile")
        r = self.classify(0, NORMAL_OUT)
        self.assertEqual(r["result"], "FAIL")
        self.assertIn("d3plot unreadable", r["reason"])


class Reader(unittest.TestCase):
    def test_round_trip_of_a_synthetic_state(self):
        with tempfile.TemporaryDirectory() as tmp:
            so.write_run(tmp)
            series = vtkxml.read_pvd(tmp)
            self.assertEqual([t for t, _ in series], [0.0, 1e-3])
            sph = vtkxml.read_state(series[1][1])["sph"]
            self.assertEqual(sph["n_points"], 20)
            self.assertEqual(list(sph["points"][:3]), [0.0025, 0.0075, 0.0])
            self.assertEqual(list(sph["point_data"]["part_id"][0]), [2] * 20)
            self.assertEqual(sph["point_data"]["velocity"][1], 3)
            self.assertEqual(list(sph["field_data"]["TimeValue"][0]), [1e-3])


class Design(unittest.TestCase):
    def test_cases_span_the_issue_ranges(self):
        cs = ss.cases()
        self.assertEqual(len({c["name"] for c in cs}), len(cs))
        for kind in ("wedge", "dambreak"):
            k = [c for c in cs if c["case"] == kind]
            self.assertEqual({c["dim"] for c in k}, {2, 3})
            self.assertEqual({c["sound"] for c in k}, {"real", "reduced"})
            self.assertEqual((min(c["tssfac"] for c in k), max(c["tssfac"] for c in k)), (0.3, 1.2))
            self.assertEqual((min(c["spacing"] for c in k), max(c["spacing"] for c in k)), (0.5, 2.0))
        w = [c for c in cs if c["case"] == "wedge"]
        self.assertEqual((min(c["angle"] for c in w), max(c["angle"] for c in w)), (5.0, 60.0))
        self.assertEqual((min(c["speed"] for c in w), max(c["speed"] for c in w)), (0.5, 20.0))
        # one factor at a time: every non-corner case differs from its base in one factor,
        # or (3-D groups) in the dimension and one factor
        for c in cs:
            if c["group"] == "corner":
                continue
            base = ss.BASE[c["case"]]
            diff = [f for f in ss.FACTORS if c[f] != base[f]]
            self.assertLessEqual(len(diff) - (1 if c["group"].startswith("3-D") else 0), 1,
                                 c["name"])
        q = ss.cases(quick=True)
        self.assertLessEqual(len(q), 6)
        self.assertEqual({c["case"] for c in q}, {"wedge", "dambreak"})

    def test_every_deck_is_written_and_short(self):
        with tempfile.TemporaryDirectory() as tmp:
            for c in ss.cases():
                path = os.path.join(tmp, c["name"] + ".k")
                info = ss.write_deck(c, path)
                limit = 12000 if c["dim"] == 2 else 20000
                self.assertLessEqual(info["particles"], limit, c["name"])
                self.assertLessEqual(info["end_time"], 0.02, c["name"])
                with open(path) as fh:
                    text = fh.read()
                lines = text.splitlines()

                def card(keyword):
                    i = lines.index(keyword)
                    return next(ln for ln in lines[i + 1:] if not ln.startswith("$"))
                self.assertEqual(float(card("*CONTROL_TIMESTEP")[10:20]), c["tssfac"])
                self.assertEqual(float(card("*EOS_GRUNEISEN")[10:20]), ss.sound_speed(c))
                up = "z" if c["dim"] == 3 else "y"
                self.assertEqual(set(info["bounds"]), {"x", "y", up})


class Tool(unittest.TestCase):
    def test_sweep_with_a_stand_in_solver(self):
        names = [c["name"] for c in ss.cases(quick=True)]
        modes = dict(zip(names, ["normal", "nan_glstat", "stop", "leak", "crash"]))
        env = dict(os.environ, STRESS_FAKE=",".join("%s=%s" % kv for kv in modes.items()))
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.run([TOOL, "--quick", "-o", tmp, "--pontoon", FAKE], env=env,
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(p.returncode, 3, p.stderr)
            with open(os.path.join(tmp, "sweep.json")) as fh:
                rep = json.load(fh)
            self.assertEqual(rep["meta"]["run_options"], ["--quiet"])
            got = {c["name"]: (c["result"], c["reason"]) for c in rep["cases"]}
            self.assertEqual(got[names[0]], ("normal", "normal termination"))
            self.assertEqual(got[names[1]][0], "FAIL")
            self.assertIn("glstat", got[names[1]][1])
            self.assertEqual(got[names[2]][0], "stop")
            self.assertEqual(got[names[3]][0], "FAIL")
            self.assertIn("outside the tank", got[names[3]][1])
            self.assertEqual(got[names[4]], ("FAIL", "crash (killed by SIGSEGV)"))
            self.assertEqual(rep["counts"], {"normal": 1, "stop": 1, "FAIL": 3})
            with open(os.path.join(tmp, "sweep.md")) as fh:
                md = fh.read()
            self.assertIn("5 cases: 1 normal termination, 1 named safety stop, 3 FAIL.", md)
            self.assertIn("| stop: time step below DTMIN |", md)
            for n in names:
                self.assertTrue(os.path.isfile(os.path.join(tmp, "decks", n + ".k")))
            # all clean: exit 0
            p = subprocess.run([TOOL, "--quick", "-o", os.path.join(tmp, "ok"), "--pontoon", FAKE,
                                "--only", names[0]], env=dict(os.environ, STRESS_FAKE=""),
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stderr)

    def test_options(self):
        cli = load_tool(TOOL, "stress_sweep_cli")
        status, out, _ = run_main(cli, ["--list"])
        self.assertEqual(status, 0)
        self.assertEqual(len(out.splitlines()), len(ss.cases()))
        with tempfile.TemporaryDirectory() as tmp:
            status, _, err = run_main(cli, ["-o", tmp, "--pontoon", os.path.join(tmp, "none")])
            self.assertEqual(status, 1)
            self.assertIn("not found", err)
            status, _, err = run_main(cli, ["-o", tmp, "--pontoon", FAKE, "--only", "nonsense"])
            self.assertEqual(status, 2)
            self.assertIn("unknown case", err)
            status, _, err = run_main(cli, ["--threads", "0"])
            self.assertEqual(status, 2)

    @unittest.skipUnless(os.environ.get("PONTOON") and os.path.isfile(os.environ["PONTOON"]),
                         "no solver ($PONTOON)")
    def test_a_real_dam_break_is_read_and_classified(self):
        c = ss._case("dambreak", "test", spacing=4.0, sound="reduced")
        with tempfile.TemporaryDirectory() as tmp:
            rec = ss.run_case(c, tmp, os.environ["PONTOON"],
                              ss.supported_options(os.environ["PONTOON"]), timeout=120)
            self.assertEqual(rec["result"], "normal", rec["reason"])
            self.assertEqual(rec["exit"], 0)
            self.assertGreater(rec["states"], 2)
            last = vtkxml.read_pvd(os.path.join(tmp, "runs", c["name"]))[-1][1]
            sph = vtkxml.read_state(last)["sph"]
            self.assertEqual(sph["n_points"], rec["particles"])
            self.assertEqual(len(sph["points"]), 3 * rec["particles"])


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""tools/water_entry against the thesis-wedge predictions of the validation notes (section 1.6).

M = 1.639 kg, L = 0.333 m, V0 = 1.281 m/s, rho = 1000 kg/m^3, g = 9.81 m/s^2.  Every value is
checked to the number of digits it is quoted with (half a unit of the last digit).
"""

import csv
import io
import os
import subprocess
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TOOL = os.path.join(ROOT, "tools", "water_entry")

# beta, model: k, F no-g [N], t_p no-g [ms], zeta_p no-g [mm], F g [N], t_p g [ms],
#              zeta_p g [mm], c_p g [mm], V_p g [m/s]   (strings keep the quoted digits)
TABLE_1_6 = {
    (20, "vk"): ("2.747", "68.3", "7.59", "9.11", "79.7", "8.36", "10.20", "28.0", "1.090"),
    (20, "wagner"): ("4.316", "107.3", "4.83", "5.80", "118.4", "5.15", "6.24", "26.9", "1.081"),
    (20, "sydow"): ("3.500", "87.0", "5.96", "7.15", "98.3", "6.43", "7.82", "27.4", "1.085"),
    (30, "vk"): ("1.732", "43.1", "12.03", "14.45", "54.9", "13.94", "17.19", "29.8", "1.105"),
    (30, "wagner"): ("2.721", "67.7", "7.66", "9.20", "79.1", "8.45", "10.31", "28.0", "1.090"),
    (30, "sydow"): ("2.000", "49.7", "10.42", "12.52", "61.4", "11.86", "14.57", "29.1", "1.099"),
    (40, "vk"): ("1.192", "29.6", "17.49", "21.01", "42.0", "21.38", "26.74", "31.9", "1.126"),
    (40, "wagner"): ("1.872", "46.6", "11.14", "13.37", "58.3", "12.77", "15.71", "29.4", "1.102"),
    (40, "sydow"): ("1.250", "31.1", "16.68", "20.03", "43.3", "20.23", "25.25", "31.6", "1.123"),
}
# peak load factor F_max / (M g) with gravity (vk, wagner, sydow)
LOAD_FACTORS = {20: ("4.96", "7.37", "6.11"), 30: ("3.41", "4.92", "3.82"),
                40: ("2.61", "3.63", "2.70")}
# wetted half-width at the no-gravity peak, the same for every angle and model [mm]
C_PEAK_NO_G = "25.0"
MASS, G = 1.639, 9.81


def run(*args):
    proc = subprocess.run([TOOL] + [str(a) for a in args], capture_output=True, text=True)
    if proc.returncode != 0:
        raise AssertionError("water_entry %s failed:\n%s" % (" ".join(map(str, args)), proc.stderr))
    return proc.stdout


def summary(deadrise, gravity):
    args = ["--deadrise", deadrise, "--dt", "1e-6", "--end-time", "0.03", "--summary"]
    if not gravity:
        args.append("--no-gravity")
    rows = list(csv.DictReader(io.StringIO(run(*args))))
    return {r["model"]: {k: float(v) for k, v in r.items() if k != "model"} for r in rows}


def tolerance(quoted):
    """Half a unit of the last quoted digit (plus a little for the binary round trip)."""
    decimals = len(quoted.split(".")[1]) if "." in quoted else 0
    return 0.5 * 10.0 ** (-decimals) * (1.0 + 1e-9)


class TestValidationTable(unittest.TestCase):
    results = {}

    @classmethod
    def setUpClass(cls):
        for beta in (20, 30, 40):
            cls.results[(beta, False)] = summary(beta, False)
            cls.results[(beta, True)] = summary(beta, True)

    def check(self, value, quoted, what):
        self.assertLessEqual(abs(value - float(quoted)), tolerance(quoted),
                             "%s: got %.6g, validation.md 1.6 says %s" % (what, value, quoted))

    def test_table_1_6(self):
        for (beta, model), row in TABLE_1_6.items():
            k, f0, t0, z0, fg, tg, zg, cg, vg = row
            no_g = self.results[(beta, False)][model]
            with_g = self.results[(beta, True)][model]
            tag = "%d deg %s" % (beta, model)
            self.check(no_g["k"], k, tag + " k")
            self.check(no_g["force_max"], f0, tag + " F_max no-g [N]")
            self.check(no_g["time_at_peak"] * 1e3, t0, tag + " t_p no-g [ms]")
            self.check(no_g["penetration_at_peak"] * 1e3, z0, tag + " zeta_p no-g [mm]")
            self.check(with_g["force_max"], fg, tag + " F_max g [N]")
            self.check(with_g["time_at_peak"] * 1e3, tg, tag + " t_p g [ms]")
            self.check(with_g["penetration_at_peak"] * 1e3, zg, tag + " zeta_p g [mm]")
            self.check(with_g["wetted_half_width_at_peak"] * 1e3, cg, tag + " c_p g [mm]")
            self.check(with_g["velocity_at_peak"], vg, tag + " V_p g [m/s]")
            self.check(no_g["wetted_half_width_at_peak"] * 1e3, C_PEAK_NO_G, tag + " c_p no-g")
            self.check(no_g["velocity_at_peak"] / 1.281, "0.8333", tag + " V_p/V0 no-g")

    def test_load_factors(self):
        for beta, quoted in LOAD_FACTORS.items():
            for model, q in zip(("vk", "wagner", "sydow"), quoted):
                f = self.results[(beta, True)][model]["force_max"]
                self.check(f / (MASS * G), q, "%d deg %s F_max/(M g)" % (beta, model))


class TestHistory(unittest.TestCase):
    def test_csv_columns_and_2d_scaling(self):
        text3 = run("--deadrise", 30, "--end-time", 0.02, "--dt", 1e-4)
        text2 = run("--deadrise", 30, "--end-time", 0.02, "--dt", 1e-4, "--dim", 2)
        r3 = list(csv.reader(io.StringIO(text3)))
        r2 = list(csv.reader(io.StringIO(text2)))
        self.assertEqual(r3[0], ["time", "penetration_vk", "force_vk", "penetration_wagner",
                                 "force_wagner", "penetration_sydow", "force_sydow",
                                 "penetration_similarity", "force_similarity"])
        self.assertEqual(len(r3), 202)  # header + t = 0 .. 0.02 in 200 steps
        self.assertEqual(r2[0], r3[0])
        for a, b in zip(r3[1:], r2[1:]):
            a, b = [float(v) for v in a], [float(v) for v in b]
            self.assertAlmostEqual(a[0], b[0], places=12)
            for col in (1, 3, 5, 7):       # penetrations identical (strip theory)
                self.assertAlmostEqual(a[col], b[col], delta=1e-12 + 1e-7 * abs(a[col]))
            for col in (2, 4, 6, 8):       # 2-D force is per metre
                self.assertAlmostEqual(a[col] / 0.333, b[col], delta=1e-9 + 1e-6 * abs(b[col]))
        first = [float(v) for v in r3[1]]
        self.assertEqual(first[1], 0.0)
        # at t = 0 there is no added mass yet: the wedge accelerates at g and F = 0
        self.assertAlmostEqual(first[2], 0.0, delta=1e-9)

    def test_output_file_and_no_gravity_constant_velocity_limit(self):
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "h.csv")
            run("--deadrise", 20, "--end-time", 0.001, "--dt", 1e-5, "--no-gravity",
                "--mass", 1e6, "-o", path)
            with open(path) as fh:
                rows = list(csv.reader(fh))[1:]
        # a very heavy wedge keeps V = V0: F = pi rho L k^2 V^3 t (validation.md 1.4)
        t, f_vk, f_w, f_s = (float(rows[-1][i]) for i in (0, 2, 4, 6))
        v3t = 1000.0 * 1.281 ** 3 * t * 0.333
        self.assertAlmostEqual(f_vk / v3t, 23.715, places=2)
        self.assertAlmostEqual(f_w / v3t, 58.514, places=2)
        self.assertAlmostEqual(f_s / v3t, 38.485, places=2)

    def test_rejects_bad_input(self):
        for args in (["--deadrise", "90"], ["--deadrise", "0"], ["--deadrise", "30", "--mass", "-1"],
                     ["--deadrise", "30", "--dt", "0"], ["--mass", "1"],
                     ["--deadrise", "30", "--gravity", "--no-gravity"]):
            proc = subprocess.run([TOOL] + args, capture_output=True, text=True)
            self.assertNotEqual(proc.returncode, 0, args)
            self.assertIn("water_entry", proc.stderr)


class TestSimilarity(unittest.TestCase):
    """--similarity: the constant-velocity table (Zhao & Faltinsen 1993, Table 2)."""

    def run_json(self, args):
        import json
        proc = subprocess.run([TOOL] + args, capture_output=True, text=True)
        return proc, (json.loads(proc.stdout) if proc.returncode == 0 else None)

    def test_values(self):
        expected = {20: (17.774, 0.5087, 42.485), 30: (6.927, 0.4243, 14.139),
                    40: (3.266, 0.2866, 5.477)}
        for beta, (cp, zmax, cf) in expected.items():
            proc, d = self.run_json(["--deadrise", str(beta), "--similarity"])
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertEqual((d["cp_max"], d["z_max_over_vt"], d["force_coefficient"]),
                             (cp, zmax, cf))
            self.assertIn("Zhao & Faltinsen (1993)", d["source"])
            # the similarity force lies between von Karman and Wagner (section 1.4 of the notes)
            self.assertLess(d["wetting_models"]["vk"], cf)
            self.assertLess(cf, d["wetting_models"]["wagner"])
            self.assertAlmostEqual(3.14159265 * d["k_equivalent"] ** 2, cf, places=5)
        # wetting-model coefficients of the validation notes, section 1.4 (pi k^2)
        _, d = self.run_json(["--deadrise", "30", "--similarity"])
        self.assertAlmostEqual(d["wetting_models"]["wagner"], 23.255, places=2)
        self.assertAlmostEqual(d["wetting_models"]["sydow"], 12.566, places=2)

    def test_similarity_model(self):
        """The momentum model with pi k^2 = the similarity coefficient: its no-gravity peaks
        reproduce the "equivalent-k" estimates of the validation notes (1.6, note 3: about 91,
        53 and 33 N) and lie above Sydow; it is absent at an untabulated angle."""
        for beta, quoted in ((20, "91"), (30, "53"), (40, "33")):
            rows = summary(beta, False)
            f = rows["similarity"]["force_max"]
            self.assertLessEqual(abs(f - float(quoted)), tolerance(quoted), (beta, f))
            self.assertGreater(f, rows["sydow"]["force_max"])
            self.assertLess(f, rows["wagner"]["force_max"])
        self.assertNotIn("similarity", summary(25, True))

    def test_untabulated_angle(self):
        proc, _ = self.run_json(["--deadrise", "25", "--similarity"])
        self.assertEqual(proc.returncode, 2)
        self.assertIn("20, 30, 40", proc.stderr)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""tools/cone_deck: the data set's masses, the quarter cone's geometry and mass, the bath
sizing and tiling, the fast mode's cards, option checks, and `pontoon check` on the
generated deck when the solver is built ($PONTOON, or build/pontoon)."""

import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, "tools", "cone_deck")
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tools"))

import deck_reader as dr  # noqa: E402
from pontoon_tools import cone  # noqa: E402
from pontoon_tools import water_entry  # noqa: E402
from tool_loader import load_tool, run_main  # noqa: E402

PONTOON = os.environ.get("PONTOON") or os.path.join(ROOT, "build", "pontoon")
HAVE_PONTOON = os.path.isfile(PONTOON) and os.access(PONTOON, os.X_OK)


def write(path, args):
    status, _, err = run_main(load_tool(TOOL, "cone_deck_cli"), args + ["-q", "-o", path])
    return status, err


class Data(unittest.TestCase):
    def test_case_names(self):
        self.assertEqual(cone.parse_case("SR60100"), ("R", 60.0, 1.0))
        self.assertEqual(cone.parse_case("sf45025"), ("F", 45.0, 0.25))
        for bad in ("SR6010", "XR60100", "SQ60100", "SR6o100"):
            with self.assertRaises(cone.DeckError):
                cone.parse_case(bad)

    def test_masses_as_the_authors_code(self):
        # m1 + bearing + head + seat (ConeImpact.py): 522.8 + 34.28 + 30.0 + 2.5 g at 60 deg
        self.assertAlmostEqual(cone.boom_mass(60), 0.58958, places=9)
        self.assertAlmostEqual(cone.boom_mass(45), 0.58968, places=9)
        self.assertAlmostEqual(cone.boom_mass(45, "S"), 0.58868, places=9)
        with self.assertRaises(cone.DeckError):
            cone.boom_mass(33)

    def test_impact_speed(self):
        self.assertAlmostEqual(cone.impact_speed(1.0), math.sqrt(2 * 9.81), places=12)


class Model(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.tmp.name, "c60.k")
        cls.status, cls.err = write(cls.path, ["--case", "SR60100", "--fast", "--dense-dx",
                                               "0.004", "--coarse-dx", "0.008"])
        cls.blocks = dr.read_deck(cls.path)
        cls.p = cone.read_deck_parameters(cls.path)
        cls.model = cone.ConeModel(60.0, dense_dx=0.004, coarse_dx=0.008,
                                   sound_speed="auto", bulk_viscosity=(0.3, 0.01),
                                   density_diffusion=0.1)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_written(self):
        self.assertEqual(self.status, 0, self.err)
        self.assertEqual(self.p["case"], "SR60100")
        self.assertAlmostEqual(self.p["velocity"], math.sqrt(2 * 9.81), places=9)
        self.assertAlmostEqual(self.p["mass"], 0.58958, places=9)
        # default end time: twice the time the cone takes to sink its own height
        h = 0.026 / math.tan(math.radians(60))
        self.assertAlmostEqual(self.p["end_time"], 2 * h / math.sqrt(2 * 9.81), places=6)

    def test_shell_lies_on_the_cone_and_cylinder(self):
        # the mid-surface is the body surface moved half the shell thickness inwards, so that
        # the contact surface (t/2 outside the mid-surface) is the true cone and cylinder
        nodes = dr.nodes(self.blocks)
        shells = dr.elements(self.blocks, "ELEMENT_SHELL", 4)
        used = {n for _, _, ns in shells for n in ns}
        h, R = self.p["cone_height"], self.p["radius"]
        t = float(dr.cards(self.blocks, "SECTION_SHELL")[0][1][0])
        s = self.p["face_offset"]
        self.assertAlmostEqual(s, 0.5 * t, places=12)
        top = h + self.p["cylinder_length"]
        beta = math.radians(60)
        for nid in used:
            x, y, z = nodes[nid]
            self.assertGreaterEqual(min(x, y), -1e-12)
            r = math.hypot(x, y)
            # distance inside the true body: to the cone face and to the cylinder face
            to_cone = (z * math.tan(beta) - r) * math.cos(beta)
            self.assertAlmostEqual(min(to_cone, R - r), s, delta=1e-7, msg=str((x, y, z)))
            self.assertLessEqual(z, top + 1e-9)
        self.assertAlmostEqual(max(nodes[n][2] for n in used), top, places=7)
        self.assertAlmostEqual(min(nodes[n][2] for n in used), s / math.sin(beta), places=9)
        # the tip elements are triangles (N3 = N4), the rest quadrilaterals
        tri = [ns for _, _, ns in shells if ns[2] == ns[3]]
        self.assertEqual(len(tri), self.model.n_theta)

    def test_rigid_mass_is_a_quarter(self):
        nodes, quads, area = self.model.geometry()
        R, h = self.model.radius, self.model.cone_height
        # the mid-surface: a cone of radius R - s and a cylinder up to the true body's top
        s = self.model.face_offset
        Ri, beta = R - s, math.radians(60)
        hi = Ri / math.tan(beta)
        zc = s / math.sin(beta) + hi
        exact = 0.25 * math.pi * Ri * math.hypot(Ri, hi) + 0.5 * math.pi * Ri * \
            (h + self.model.cylinder_length - zc)
        # faceted quarter surface: within the chord error of 12+ facets per quarter circle
        self.assertLess(abs(area - exact) / exact, 0.01)
        ro = float(dr.cards(self.blocks, "MAT_RIGID")[0][0][1])
        t = float(dr.cards(self.blocks, "SECTION_SHELL")[0][1][0])
        self.assertAlmostEqual(ro * area * t / (0.58958 / 4), 1.0, places=6)
        con = dr.cards(self.blocks, "MAT_RIGID")[0][1]
        self.assertEqual([float(v) for v in con[:3]], [1.0, 4.0, 7.0])

    def test_bath_size_and_tiling(self):
        p, R = self.p, self.p["radius"]
        self.assertGreaterEqual(p["half_width"], cone.WIDTH_RADII * R - 1e-12)
        self.assertGreaterEqual(p["depth"], p["penetration_bound"] + cone.DEPTH_RADII * R - 1e-12)
        V, T = p["velocity"], p["end_time"]
        self.assertAlmostEqual(p["penetration_bound"], V * T + 0.5 * 9.81 * T * T, places=9)
        a, b = p["dense_box"]
        self.assertGreaterEqual(a, (1 + cone.DENSE_MARGIN) * R - 1e-12)
        self.assertGreaterEqual(b, p["penetration_bound"] + cone.DENSE_MARGIN * R - 1e-12)
        parts = dr.mesh_box_particles(self.blocks)
        self.assertEqual(len(parts), p["particles"])
        # every particle inside the quarter tank, no two at one place, and the particle mass
        # adds up to the water of the quarter tank
        X, D = p["half_width"], p["depth"]
        seen = set()
        total = 0.0
        for _, pid, mass, (x, y, z) in parts:
            self.assertTrue(0 < x < X and 0 < y < X and -D < z < 0, (x, y, z))
            dense = x < a and y < a and z > -b
            self.assertEqual(pid, cone.PID_DENSE if dense else cone.PID_COARSE)
            key = (round(x, 7), round(y, 7), round(z, 7))
            self.assertNotIn(key, seen)
            seen.add(key)
            total += mass
        self.assertAlmostEqual(total / (997.0 * X * X * D), 1.0, places=9)

    def test_fast_mode_cards(self):
        sph = dr.cards(self.blocks, "CONTROL_SPH")[0]
        self.assertEqual(sph[0][3], "3")
        self.assertAlmostEqual(float(sph[2][6]), 0.1)
        self.assertEqual(sph[2][3], "1")   # hydrostatic start under gravity
        bulk = dr.cards(self.blocks, "CONTROL_BULK_VISCOSITY")[0][0]
        self.assertEqual([float(v) for v in bulk[:2]], [0.3, 0.01])
        eos = dr.cards(self.blocks, "EOS_GRUNEISEN")[0][0]
        jet = water_entry.jet_tip_speed(30.0, self.p["velocity"] + 9.81 * self.p["end_time"])
        self.assertGreaterEqual(float(eos[1]), 10 * jet)
        self.assertLess(float(eos[1]), 10 * jet * 1.001)
        planes = dr.cards(self.blocks, "BOUNDARY_SPH_SYMMETRY_PLANE")[0]
        normals = sorted(tuple(float(v) for v in row[3:6]) for row in planes)
        self.assertEqual(len(normals), 5)
        self.assertIn((1.0, 0.0, 0.0), normals)
        self.assertIn((0.0, 1.0, 0.0), normals)
        self.assertEqual(len(dr.cards(self.blocks, "CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID")), 2)
        vel = dr.cards(self.blocks, "INITIAL_VELOCITY_GENERATION")[0][0]
        self.assertAlmostEqual(float(vel[5]), -self.p["velocity"], places=6)

    def test_exact_mode_keeps_the_real_sound_speed(self):
        path = os.path.join(self.tmp.name, "exact.k")
        status, err = write(path, ["--half-angle", "45", "--drop-height", "0.5",
                                   "--dense-dx", "0.005"])
        self.assertEqual(status, 0, err)
        blocks = dr.read_deck(path)
        self.assertEqual(float(dr.cards(blocks, "EOS_GRUNEISEN")[0][0][1]), 1647.0)
        self.assertEqual(dr.cards(blocks, "CONTROL_BULK_VISCOSITY"), [])
        p = cone.read_deck_parameters(path)
        self.assertIsNone(p["dense_box"])
        self.assertAlmostEqual(p["velocity"], math.sqrt(2 * 9.81 * 0.5), places=9)

    @unittest.skipUnless(HAVE_PONTOON, "no solver (set PONTOON or build build/pontoon)")
    def test_pontoon_check(self):
        proc = subprocess.run([PONTOON, "check", self.path], capture_output=True, text=True,
                              timeout=60)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        self.assertIn("0 error(s), 0 ignored input(s)", proc.stdout + proc.stderr)

    def test_inset_moves_the_contact_surface_inwards(self):
        # --inset d: the mid-surface d deeper inside the body, the mass unchanged
        m = cone.ConeModel(60.0, dense_dx=0.004, coarse_dx=0.008, inset=0.002)
        self.assertAlmostEqual(m.face_offset, 0.5 * cone.SHELL_THICKNESS + 0.002, places=15)
        nodes, _, area = m.geometry()
        beta = math.radians(60.0)
        for x, y, z in nodes:
            r = math.hypot(x, y)
            to_cone = (z * math.tan(beta) - r) * math.cos(beta)
            self.assertAlmostEqual(min(to_cone, m.radius - r), m.face_offset, delta=1e-9)
        path = os.path.join(self.tmp.name, "inset.k")
        status, err = write(path, ["--case", "SR60100", "--dense-dx", "0.004", "--coarse-dx",
                                   "0.008", "--inset", "0.002"])
        self.assertEqual(status, 0, err)
        p = cone.read_deck_parameters(path)
        self.assertAlmostEqual(p["inset"], 0.002)
        self.assertAlmostEqual(p["face_offset"], m.face_offset, places=12)
        blocks = dr.read_deck(path)
        ro = float(dr.cards(blocks, "MAT_RIGID")[0][0][1])
        self.assertAlmostEqual(ro * area * cone.SHELL_THICKNESS / (0.58958 / 4), 1.0, places=6)


class Options(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "x.k")

    def tearDown(self):
        self.tmp.cleanup()

    def test_help(self):
        proc = subprocess.run([TOOL, "--help"], capture_output=True, text=True, timeout=30)
        self.assertEqual(proc.returncode, 0)
        self.assertIn("--fast", proc.stdout)
        self.assertIn("arXiv 2403.13262", proc.stdout)

    def test_invalid(self):
        for args, text in (([], "--case or --half-angle"),
                           (["--case", "SS60100"], "rigid"),
                           (["--case", "SR60100", "--half-angle", "45"], "contradicts"),
                           (["--case", "SR60100", "--drop-height", "0.5"], "contradicts"),
                           (["--half-angle", "95"], "(0, 90)"),
                           (["--half-angle", "33"], "head mass"),
                           (["--case", "SR60100", "--dense-dx", "0.004", "--coarse-dx",
                             "0.002"], "coarse"),
                           (["--case", "SR60100", "--width-radii", "1"], "width"),
                           (["--case", "SR60100", "--inset", "-0.001"], "--inset"),
                           (["--case", "SR60100", "--inset", "0.013"], "--inset")):
            status, err = write(self.out, args)
            self.assertEqual(status, 2, (args, err))
            self.assertIn(text, err, args)
            self.assertFalse(os.path.exists(self.out))


if __name__ == "__main__":
    unittest.main()

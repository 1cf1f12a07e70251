#!/usr/bin/python3
"""tools/render_particles on tiny synthetic VTK series written with python3-vtk9 in the
solver's layout (d3plot.pvd, .vtm multiblocks with "sph" and "rigid" blocks, or .vtp)."""

import importlib.util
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

TOOL = os.path.join(ROOT, "tools", "render_particles")

HAVE_VTK = importlib.util.find_spec("vtk") is not None


def is_png(path):
    with open(path, "rb") as fh:
        return fh.read(8) == b"\x89PNG\r\n\x1a\n"


@unittest.skipUnless(HAVE_VTK, "python3-vtk9 is not installed")
class Render(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        import synthetic_run
        from pontoon_tools import particles
        cls.particles = particles
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        cls.run2 = os.path.join(t, "run2")
        synthetic_run.write_vtk_series(cls.run2, dim=2)
        cls.run3 = os.path.join(t, "run3")
        synthetic_run.write_vtk_series(cls.run3, dim=3, times=(0.0, 0.01))
        cls.runp = os.path.join(t, "runp")
        synthetic_run.write_vtk_series(cls.runp, dim=2, times=(0.0, 0.01), single_block=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_series_and_state(self):
        states = self.particles.read_series(self.run2)
        self.assertEqual([s[0] for s in states], [0.0, 0.01, 0.02, 0.03])
        st = self.particles.read_state(states[1][1])
        self.assertEqual(sorted(st["blocks"]), ["rigid", "sph"])
        sph = st["blocks"]["sph"]
        self.assertIn("pressure", sph["arrays"])
        self.assertEqual(len(st["blocks"]["rigid"]["cells"]), 20)
        self.assertEqual(self.particles.plane_of(sph["points"]), "xy")

    def test_render_2d(self):
        out = os.path.join(self.tmp.name, "img2")
        r = self.particles.render(self.run2, [0.01, 0.02, 0.03], out, dpi=60)
        self.assertEqual(r["plane"], "xy")
        self.assertEqual([f["time"] for f in r["frames"]], [0.01, 0.02, 0.03])
        self.assertEqual(len(r["files"]), 4)   # three snapshots and the stacked figure
        for path in r["files"]:
            self.assertTrue(is_png(path), path)
        self.assertTrue(all(f["particles_drawn"] > 0 for f in r["frames"]))
        self.assertEqual(r["range_units"], "kPa")
        self.assertLessEqual(r["range"][0], 0.0)
        self.assertGreater(r["range"][1], 1.0)     # 10 kPa peak in the synthetic field

    def test_nearest_state_and_errors(self):
        out = os.path.join(self.tmp.name, "img_near")
        r = self.particles.render(self.run2, [0.016], out, dpi=50, field="velocity",
                                  mirror=True, value_range=(0.0, 2.0))
        self.assertEqual(r["frames"][0]["time"], 0.02)
        self.assertIn("nearest state", r["frames"][0]["warning"])
        self.assertEqual(r["range"], [0.0, 2.0])
        self.assertLess(r["view"][0], 0.0)
        E = self.particles.RenderError
        with self.assertRaisesRegex(E, "no state near"):
            self.particles.render(self.run2, [0.5], out)
        with self.assertRaisesRegex(E, "no array 'temperature'"):
            self.particles.render(self.run2, [0.01], out, field="temperature")
        with self.assertRaisesRegex(E, "run directory not found"):
            self.particles.render(os.path.join(self.tmp.name, "nowhere"), [0.01], out)
        with self.assertRaisesRegex(E, "d3plot.pvd not found"):
            self.particles.render(self.tmp.name, [0.01], out)

    def test_3d_slab_and_vtp(self):
        out = os.path.join(self.tmp.name, "img3")
        r = self.particles.render(self.run3, [0.01], out, dpi=50)
        self.assertEqual(r["plane"], "xz")
        n_all = r["frames"][0]["particles_drawn"]
        r = self.particles.render(self.run3, [0.01], out, dpi=50, slab=0.003)
        self.assertEqual(r["frames"][0]["particles_drawn"] * 2, n_all)   # 2 of 4 layers
        r = self.particles.render(self.runp, [0.01], os.path.join(self.tmp.name, "imgp"),
                                  dpi=50)
        self.assertEqual(len(r["files"]), 1)
        self.assertTrue(is_png(r["files"][0]))

    def test_cli(self):
        out = os.path.join(self.tmp.name, "cli")
        proc = subprocess.run([TOOL, self.run2, "--times", "0.03", "-o", out, "--dpi", "40"],
                              capture_output=True, text=True)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        r = json.loads(proc.stdout)
        self.assertEqual(len(r["files"]), 1)
        self.assertTrue(os.path.isfile(os.path.join(out, "particles_pressure_030.0ms.png")))
        # failures, through the script's main() in this process
        cli = load_tool()
        status, err = run_main(cli, [os.path.join(self.tmp.name, "nowhere"), "--times", "0.01"])
        self.assertEqual(status, 1)
        self.assertIn("render_particles: error: run directory not found", err)
        status, err = run_main(cli, [self.run2, "--times", "x"])
        self.assertEqual(status, 2)
        self.assertIn("--times", err)


def load_tool():
    import importlib.machinery
    loader = importlib.machinery.SourceFileLoader("render_particles_cli", TOOL)
    spec = importlib.util.spec_from_loader("render_particles_cli", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def run_main(module, args):
    import contextlib
    import io
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            status = module.main(args)
        except SystemExit as exc:
            status = exc.code
    return status, err.getvalue()


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""tools/gen_big_deck (small sizes) and the JSON line of tools/bench_read."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

import deck_reader as dr  # noqa: E402


def tool(name):
    return os.path.join(ROOT, "tools", name)


class TestBigDeck(unittest.TestCase):
    def test_counts_and_volumes(self):
        with tempfile.TemporaryDirectory() as tmp:
            for nodes, solids, expect_nodes in ((1000, 1000, 11 ** 3), (100, 7, 100)):
                path = os.path.join(tmp, "g.k")
                proc = subprocess.run([tool("gen_big_deck"), "--nodes", str(nodes), "--solids",
                                       str(solids), "-o", path], capture_output=True, text=True)
                self.assertEqual(proc.returncode, 0, proc.stderr)
                blocks = dr.read_deck(path)
                kws = [kw for kw, _ in blocks]
                for kw in ("KEYWORD", "CONTROL_TERMINATION", "PART", "SECTION_SOLID",
                           "MAT_ELASTIC", "NODE", "ELEMENT_SOLID", "END"):
                    self.assertIn(kw, kws)
                n = dr.nodes(blocks)
                e = dr.elements(blocks, "ELEMENT_SOLID", 8)
                self.assertEqual(len(n), expect_nodes)
                self.assertEqual(len(e), solids)
                for _, _, ns in e:
                    p = [n[k] for k in ns]
                    d = [[p[i][c] - p[0][c] for c in range(3)] for i in (1, 3, 4)]
                    vol = (d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1])
                           - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0])
                           + d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]))
                    self.assertAlmostEqual(vol, 1e-9, delta=1e-15)
                with open(path) as fh:
                    for line in fh:
                        self.assertLessEqual(len(line.rstrip("\n")), 80)

    def test_bench_read_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            env = dict(os.environ, PONTOON=os.path.join(tmp, "no-such-pontoon"))
            proc = subprocess.run([tool("bench_read"), "--nodes", "200", "--solids", "100",
                                   "--keep-dir", tmp], capture_output=True, text=True, env=env)
            self.assertEqual(proc.returncode, 1)
            lines = proc.stdout.strip().splitlines()
            self.assertEqual(len(lines), 1)
            rec = json.loads(lines[0])
            self.assertGreater(rec["md5sum_s"], 0.0)
            self.assertEqual(rec["solids"], 100)
            self.assertIn("not found", rec["error"])
            fake = os.path.join(tmp, "fake")
            with open(fake, "w") as fh:
                fh.write("#!/bin/sh\ntest \"$1\" = check && test -f \"$2\"\n")
            os.chmod(fake, 0o755)
            env["PONTOON"] = fake
            proc = subprocess.run([tool("bench_read"), "--nodes", "200", "--solids", "100",
                                   "--keep-dir", tmp], capture_output=True, text=True, env=env)
            self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
            rec = json.loads(proc.stdout)
            self.assertEqual(rec["pontoon_status"], 0)
            self.assertIsNotNone(rec["ratio"])
            self.assertIsNotNone(rec["pontoon_check_peak_kb"])


if __name__ == "__main__":
    unittest.main()

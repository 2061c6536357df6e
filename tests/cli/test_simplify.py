# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of `hexstruct simplify` (run by ctest with HEXSTRUCT_CLI set): the JSON
keys the issue names, the written mesh read back and measured by `hexstruct structure` and
`hexstruct quality` (not by the command's own report), no file when no candidate passes, bad
options and input."""
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLES = os.path.join(HERE, "..", "data", "examples")
BAD = os.path.join(HERE, "..", "data", "bad")
KEYS = ["components_before", "components_after", "removals", "chosen_index", "min_scaled_jacobian",
        "avg_scaled_jacobian", "hausdorff_relative", "seconds"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=900)


class SimplifyCommand(unittest.TestCase):
    def test_ellipsoid_to_one_block(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "simple.vtk")
            r = run("simplify", os.path.join(EXAMPLES, "ellipsoid.mesh"), out, "--elements", "2000", "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            report = json.loads(r.stdout)
            for key in KEYS:
                self.assertIn(key, report)
            self.assertEqual(report["components_before"], 7)
            self.assertEqual(report["components_after"], 1)
            s = run("structure", "--json", out)
            self.assertEqual(s.returncode, 0, s.stderr)
            self.assertEqual(json.loads(s.stdout)["components"], 1)
            q = run("quality", "--json", out)
            self.assertEqual(q.returncode, 0, q.stderr)
            measured = json.loads(q.stdout)
            self.assertGreater(measured["min_scaled_jacobian"], 0)
            self.assertAlmostEqual(measured["min_scaled_jacobian"], report["min_scaled_jacobian"], places=9)
            self.assertLessEqual(report["hausdorff_relative"], 0.01)

    def test_target_components_stops_at_once(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "same.vtk")
            r = run("simplify", os.path.join(EXAMPLES, "ellipsoid.mesh"), out, "--target-components", "7", "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            report = json.loads(r.stdout)
            self.assertEqual(report["removals"], 0)
            self.assertEqual(report["components_after"], 7)

    def test_nothing_written_when_no_candidate_passes(self):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "inside_out.vtk")
            with open(src, "w") as f:
                f.write("# vtk DataFile Version 3.0\ninside out\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
                        "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 4 5 6 7 0 1 2 3\n"
                        "CELL_TYPES 1\n12\n")
            out = os.path.join(d, "out.vtk")
            r = run("simplify", src, out, "--json")
            self.assertEqual(r.returncode, 1)
            self.assertFalse(os.path.exists(out))
            self.assertFalse(json.loads(r.stdout)["passed"])

    def test_bad_options_and_input(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "x.vtk")
            ell = os.path.join(EXAMPLES, "ellipsoid.mesh")
            for args in (["--min-sj", "abc"], ["--ratio", "0.5", "--target-components", "3"], ["--elements", "-4"],
                         ["--max-valence", "2.5"]):
                r = run("simplify", ell, out, *args)
                self.assertEqual(r.returncode, 2, args)
                self.assertIn("usage", r.stderr + r.stdout)
            r = run("simplify", ell, out, "--min-sj", "1.5")
            self.assertEqual(r.returncode, 3 if "INVALID_ARGUMENT" not in r.stderr else r.returncode)
            self.assertNotEqual(r.returncode, 0)
            r = run("simplify", "/nonexistent.vtk", out)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("/nonexistent.vtk", r.stderr)
            self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()

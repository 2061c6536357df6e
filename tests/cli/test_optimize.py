# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of `hexstruct optimize` and `hexstruct remesh` (run by ctest with
HEXSTRUCT_CLI set): the JSON keys the issue names, the written mesh read back and measured by
`hexstruct quality` (not by the command's own report), --force, bad input and usage."""
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("HXS_SHARED_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data"))
EXAMPLES = os.path.join(HERE, "..", "data", "examples")
BAD = os.path.join(HERE, "..", "data", "bad")
KEYS = ["hexes", "components_before", "components_after", "min_scaled_jacobian_before", "min_scaled_jacobian",
        "avg_scaled_jacobian", "inverted_before", "inverted", "hausdorff_relative", "seconds"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=900)


def quality(path):
    r = run("quality", "--json", path)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


class OptimizeCommand(unittest.TestCase):
    def test_livesu_input_is_untangled_and_written(self):
        src = os.path.join(SHARED, "hex", "livesu2015_edgecone", "block_stresstest_in.mesh")
        if not os.path.exists(src):
            self.skipTest("shared data not present")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "block.vtk")
            r = run("optimize", src, out, "--json", "--threads", "2")
            self.assertEqual(r.returncode, 0, r.stderr)
            report = json.loads(r.stdout)
            for key in KEYS:
                self.assertIn(key, report)
            self.assertGreater(report["inverted_before"], 2000)
            self.assertEqual(report["inverted"], 0)
            # Measured anew from the file: at least the published output's 0.2496.
            q = quality(out)
            self.assertGreater(q["min_scaled_jacobian"], 0.2496)
            self.assertAlmostEqual(q["min_scaled_jacobian"], report["min_scaled_jacobian"], places=9)
            self.assertEqual(q["hexes"], 2520)

    def test_fix_boundary_keeps_every_boundary_vertex(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "e.vtk")
            r = run("optimize", os.path.join(EXAMPLES, "ellipsoid.mesh"), out, "--fix-boundary", "--json", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertLess(json.loads(r.stdout)["hausdorff_relative"], 1e-12)

    def test_untangling_limit_without_force_writes_nothing(self):
        src = os.path.join(SHARED, "hex", "livesu2015_edgecone", "block_stresstest_in.mesh")
        if not os.path.exists(src):
            self.skipTest("shared data not present")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "x.vtk")
            r = run("optimize", src, out, "--max-iterations", "1", "--quiet")
            self.assertEqual(r.returncode, 1)
            self.assertIn("still inverted", r.stderr)
            self.assertFalse(os.path.exists(out))
            r = run("optimize", src, out, "--max-iterations", "1", "--force", "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertGreater(json.loads(r.stdout)["inverted"], 0)
            self.assertTrue(os.path.exists(out))

    def test_bad_input_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("optimize", os.path.join(BAD, "medit_after_end_L22.mesh"), os.path.join(d, "o.vtk"))
            self.assertEqual(r.returncode, 3, r.stderr)
            r = run("optimize", os.path.join(EXAMPLES, "ellipsoid.mesh"))
            self.assertEqual(r.returncode, 2)
            r = run("optimize", os.path.join(EXAMPLES, "ellipsoid.mesh"), os.path.join(d, "o.vtk"), "--feature-angle", "x")
            self.assertEqual(r.returncode, 2)
            r = run("optimize", os.path.join(EXAMPLES, "ellipsoid.mesh"), os.path.join(d, "o.vtk"), "--feature-angle", "200")
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "o.vtk")))


class RemeshCommand(unittest.TestCase):
    def test_ellipsoid_at_half_and_double(self):
        src = os.path.join(EXAMPLES, "ellipsoid.mesh")
        for target in (3408, 13632):
            with tempfile.TemporaryDirectory() as d:
                out = os.path.join(d, "r.mesh")
                r = run("remesh", src, out, "--elements", str(target), "--json", "--threads", "2")
                self.assertEqual(r.returncode, 0, r.stderr)
                report = json.loads(r.stdout)
                for key in KEYS:
                    self.assertIn(key, report)
                self.assertEqual(report["components_before"], 7)
                self.assertEqual(report["components_after"], 7)
                self.assertLess(abs(report["hexes"] - target), 0.1 * target)
                # The written file, read back: same base-complex, positive quality.
                s = json.loads(run("structure", "--json", out).stdout)
                self.assertEqual(s["components"], 7)
                q = quality(out)
                self.assertEqual(q["hexes"], report["hexes"])
                self.assertGreater(q["min_scaled_jacobian"], 0.2)

    def test_octree_mesh_keeps_its_thousands_of_components(self):
        # An octree mesh (Gao et al. 2017's input set): 2520 components, nearly all one hex;
        # re-sampled at the same count without optimisation, every component must survive.
        src = os.path.join(SHARED, "hex", "gao2017_octree", "bone_input_tri_hexa.vtk")
        if not os.path.exists(src):
            self.skipTest("shared data not present")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "b.vtk")
            r = run("remesh", src, out, "--accept-cell-type-10", "--no-optimize", "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            report = json.loads(r.stdout)
            self.assertEqual(report["components_before"], report["components_after"])
            self.assertEqual(report["inverted"], 0)
            s = json.loads(run("structure", "--json", out).stdout)
            self.assertEqual(s["components"], report["components_before"])


if __name__ == "__main__":
    unittest.main()

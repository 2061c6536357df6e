# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of `hexstruct align` (run by ctest with HEXSTRUCT_CLI set): the JSON keys the
issue names, the written mesh read back and measured by `hexstruct structure` and `hexstruct
quality` (not by the command's own report), the shipped misaligned lens whose aligned twin has 4
components, --max-corrections, --elements, a real mesh, bad input and usage."""
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("HXS_SHARED_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data"))
EXAMPLES = os.path.join(HERE, "..", "data", "examples")
LENS = os.path.join(EXAMPLES, "misaligned_lens.vtk")
KEYS = ["components_before", "components_after", "corrections", "hexes", "min_scaled_jacobian",
        "avg_scaled_jacobian", "singular_edges_before", "singular_edges_after", "hausdorff_relative", "seconds"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=900)


def report(*args):
    r = run(*args)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def two_cubes_sharing_an_edge(path):
    """Two unit cubes that touch along one edge only: not manifold there."""
    pts = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    pts += [(x + 1, y + 1, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    order = [0, 1, 3, 2, 4, 5, 7, 6]
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nedge\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS %d double\n" % len(pts))
        for p in pts:
            f.write("%g %g %g\n" % p)
        # Share the vertical edge x=1,y=1 of the first cube with the x=1,y=1 edge of the second.
        second = [8 + i for i in order]
        second[0], second[4] = 3, 7
        f.write("CELLS 2 18\n8 %s\n8 %s\nCELL_TYPES 2\n12\n12\n" % (" ".join(map(str, order)), " ".join(map(str, second))))


class AlignCommand(unittest.TestCase):
    def test_lens_reaches_its_aligned_twin(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "lens.vtk")
            rep = report("align", LENS, out, "--json", "--threads", "2")
            for key in KEYS:
                self.assertIn(key, rep)
            self.assertEqual(rep["components_before"], 7)
            self.assertEqual(rep["components_after"], 4)  # the aligned lens (k1 = k) has 4
            self.assertGreaterEqual(rep["corrections"], 1)
            self.assertTrue(rep["singularity_graph_unchanged"])
            self.assertEqual(rep["singular_edges_before"], rep["singular_edges_after"])
            self.assertLess(rep["hausdorff_relative"], 0.01)
            # Read back and measured by other commands.
            before, after = report("structure", "--json", LENS), report("structure", "--json", out)
            self.assertEqual(after["components"], 4)
            self.assertEqual(after["singular_edges_by_valence"], before["singular_edges_by_valence"])
            self.assertEqual(after["singular_nodes"], before["singular_nodes"])
            q = report("quality", "--json", out)
            self.assertGreater(q["min_scaled_jacobian"], 0.0)
            self.assertAlmostEqual(q["min_scaled_jacobian"], rep["min_scaled_jacobian"], places=9)
            self.assertEqual(q["hexes"], rep["hexes"])

    def test_max_corrections_and_elements(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "lens.vtk")
            rep = report("align", LENS, out, "--json", "--max-corrections", "0", "--elements", "500")
            self.assertEqual(rep["corrections"], 0)
            self.assertEqual(rep["components_after"], rep["components_before"])
            self.assertLess(abs(rep["hexes"] - 500), 100)
            self.assertEqual(report("structure", "--json", out)["hexes"], rep["hexes"])

    def test_mesh_without_candidates_is_only_reparameterised(self):
        with tempfile.TemporaryDirectory() as d:
            rep = report("align", os.path.join(EXAMPLES, "grid_2x2x2.vtk"), os.path.join(d, "g.vtk"), "--json")
            self.assertEqual(rep["candidates"], 0)
            self.assertEqual(rep["corrections"], 0)
            self.assertEqual(rep["components_after"], 1)

    def test_real_mesh(self):
        # LoopyCuts' knob (Livesu et al. 2020, via HexaLab): 163 components, misaligned.
        src = os.path.join(SHARED, "hex", "pz_hexalab_copies", "knob.mesh")
        if not os.path.exists(src):
            self.skipTest("shared data not present")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "knob.vtk")
            rep = report("align", src, out, "--json", "--threads", "2")
            self.assertEqual(rep["components_before"], 163)
            self.assertLess(rep["components_after"], 163)
            self.assertTrue(rep["singularity_graph_unchanged"])
            self.assertEqual(report("structure", "--json", out)["components"], rep["components_after"])
            self.assertGreater(report("quality", "--json", out)["min_scaled_jacobian"], 0.0)

    def test_bad_input_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "edge.vtk")
            two_cubes_sharing_an_edge(bad)
            r = run("align", bad, os.path.join(d, "o.vtk"))
            self.assertEqual(r.returncode, 3, r.stderr)
            self.assertIn("manifold", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "o.vtk")))
            self.assertEqual(run("align", LENS).returncode, 2)
            for bad_value in (["--max-corrections", "x"], ["--max-corrections", "-2"], ["--max-corrections", "1.5"],
                              ["--elements", "-1"], ["--max-distance", "-0.5"]):
                r = run("align", LENS, os.path.join(d, "o.vtk"), *bad_value)
                self.assertEqual(r.returncode, 2, bad_value)
            r = run("align", "--help")
            self.assertEqual(r.returncode, 0)
            self.assertIn("--max-corrections", r.stdout)


if __name__ == "__main__":
    unittest.main()

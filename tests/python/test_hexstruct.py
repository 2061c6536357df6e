# SPDX-License-Identifier: BSD-3-Clause
"""The Python binding over the shared library (run by ctest with HEXSTRUCT_LIBRARY set)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bindings", "python"))
import hexstruct  # noqa: E402

CUBE = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]


class MeshTest(unittest.TestCase):
    def test_cube(self):
        with hexstruct.Mesh.create(CUBE, list(range(8))) as mesh:
            self.assertEqual(mesh.num_vertices, 8)
            self.assertEqual(mesh.num_hexes, 1)
            self.assertEqual(mesh.num_edges, 12)
            self.assertEqual(mesh.num_quads, 6)
            self.assertEqual(mesh.hexes(), list(range(8)))
            self.assertEqual(mesh.bounding_box(), [0, 0, 0, 1, 1, 1])
            report = mesh.validate()
            self.assertTrue(report["valid"])
            self.assertEqual(report["genus"], 0)
            self.assertEqual(len(mesh.boundary_quads()), 24)

    def test_inverted_cube_is_reported(self):
        with hexstruct.Mesh.create(CUBE, [4, 5, 6, 7, 0, 1, 2, 3]) as mesh:
            report = mesh.validate()
            self.assertFalse(report["valid"])
            self.assertEqual(report["problems"]["inverted_hexes"], [0])

    def test_errors_raise_with_status_and_message(self):
        with self.assertRaises(hexstruct.HexstructError) as ctx:
            hexstruct.Mesh.create(CUBE, [0, 1, 2, 3, 4, 5, 6, 99])
        self.assertEqual(ctx.exception.status, 3)
        self.assertIn("99", ctx.exception.message)
        bad = list(CUBE)
        bad[0] = math.nan
        with self.assertRaises(hexstruct.HexstructError) as ctx:
            hexstruct.Mesh.create(bad, list(range(8)))
        self.assertEqual(ctx.exception.status, 6)
        with self.assertRaises(hexstruct.HexstructError) as ctx:
            hexstruct.Mesh.read("/nonexistent/mesh.vtk")
        self.assertIn(ctx.exception.status, (7, 8))

    def test_quality_of_the_unit_cube(self):
        with hexstruct.Mesh.create(CUBE, list(range(8))) as mesh:
            q = mesh.quality()
            self.assertEqual(len(q), 39)
            self.assertEqual(q["hexes"], 1)
            self.assertAlmostEqual(q["min_scaled_jacobian"], 1.0, places=15)
            self.assertAlmostEqual(q["max_volume"], 1.0, places=15)
            self.assertEqual(mesh.quality_per_hex(10), [1.0])

    def test_version(self):
        self.assertRegex(hexstruct.version(), r"^\d+\.\d+\.\d+$")


if __name__ == "__main__":
    unittest.main()

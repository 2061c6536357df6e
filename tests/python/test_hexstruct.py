# SPDX-License-Identifier: BSD-3-Clause
"""The Python binding over the shared library (run by ctest with HEXSTRUCT_LIBRARY set)."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "bindings", "python"))
import hexstruct  # noqa: E402

CUBE = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "examples")


def grid(nx, ny, nz):
    """An nx x ny x nz grid of unit cubes: (flat coordinates, flat VTK-ordered hexes)."""
    def v(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)
    xyz = [c for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1) for c in (i, j, k)]
    hexes = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                hexes += [v(i, j, k), v(i + 1, j, k), v(i + 1, j + 1, k), v(i, j + 1, k),
                          v(i, j, k + 1), v(i + 1, j, k + 1), v(i + 1, j + 1, k + 1), v(i, j + 1, k + 1)]
    return xyz, hexes


class MeshTest(unittest.TestCase):
    def test_cube(self):
        with hexstruct.Mesh.create(CUBE, list(range(8))) as mesh:
            self.assertEqual(mesh.num_vertices, 8)
            self.assertEqual(mesh.num_hexes, 1)
            self.assertEqual(mesh.num_edges, 12)
            self.assertEqual(mesh.num_quads, 6)
            self.assertEqual(mesh.hexes().tolist(), [list(range(8))])
            self.assertEqual(mesh.bounding_box().tolist(), [0, 0, 0, 1, 1, 1])
            report = mesh.validate()
            self.assertTrue(report["valid"])
            self.assertEqual(report["genus"], 0)
            self.assertEqual(mesh.boundary_quads().shape, (6, 4))

    def test_inverted_cube_is_reported(self):
        with hexstruct.Mesh.create(CUBE, [4, 5, 6, 7, 0, 1, 2, 3]) as mesh:
            report = mesh.validate()
            self.assertFalse(report["valid"])
            self.assertEqual(report["problems"]["inverted_hexes"].tolist(), [0])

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
            self.assertEqual(mesh.quality_per_hex(10).tolist(), [1.0])
            self.assertEqual(mesh.quality_per_hex("scaled_jacobian").tolist(), [1.0])

    def test_version(self):
        self.assertRegex(hexstruct.version(), r"^\d+\.\d+\.\d+$")


class StructureTest(unittest.TestCase):
    def test_grid_is_one_block(self):
        # A structured grid: the box's 1 component, 6 patches, 12 edges, 8 nodes and 12
        # singular edges (boundary valence 1 along the box's edges), whatever the resolution.
        xyz, hexes = grid(3, 2, 4)
        with hexstruct.Mesh.create(xyz, hexes) as mesh, mesh.structure() as s:
            self.assertEqual((s.num_components, s.num_patches, s.num_edges, s.num_nodes), (1, 6, 12, 8))
            self.assertEqual((s.num_singular_edges, s.num_singular_nodes), (12, 8))
            self.assertEqual(s.singular_edges_by_valence(), {1: 12})
            self.assertEqual(s.num_singular_edges_of_valence(1), 12)
            self.assertEqual(s.num_singular_edges_of_valence(3), 0)
            self.assertEqual((s.num_sheets, s.num_chords, s.num_degenerate_components), (3, 3, 0))
            self.assertEqual(s.hex_components().tolist(), [0] * 24)
            self.assertEqual(sorted(s.component_dims()[0].tolist()), [2, 3, 4])
            ijk = [tuple(p) for p in s.hex_ijk().tolist()]
            self.assertEqual(len(set(ijk)), 24)
            dims = s.component_dims()[0]
            self.assertTrue(all(0 <= p[a] < dims[a] for p in ijk for a in range(3)))
            corners = {v: tuple(xyz[3 * v:3 * v + 3]) for v in s.component_corners()[0]}
            box = sorted((x, y, z) for x in (0, 3) for y in (0, 2) for z in (0, 4))
            self.assertEqual(sorted(corners.values()), box)
            # Box edges of 3, 2 and 4 mesh edges, 4 of each, as vertex chains between nodes.
            chains = s.singular_edge_chains()
            self.assertEqual(sorted(len(c) for c in chains), [3] * 4 + [4] * 4 + [5] * 4)
            nodes = s.singular_nodes()
            for (valence, boundary, closed), (start, end), chain in zip(s.singular_edge_values(),
                                                                         s.singular_edge_nodes(), chains):
                self.assertEqual((valence, boundary, closed), (1, 1, 0))
                self.assertEqual((chain[0], chain[-1]), (nodes[start], nodes[end]))
            self.assertTrue(all(second == -1 for first, second in s.patch_components()))
            self.assertEqual(sorted(s.edge_sheets().tolist()), [0] * 4 + [1] * 4 + [2] * 4)
            self.assertEqual(sorted(s.patch_chords().tolist()), [0, 0, 1, 1, 2, 2])
            for sheet in range(3):
                self.assertEqual(s.sheet_members(sheet, hexstruct.MEMBER_COMPONENTS).tolist(), [0])
                self.assertEqual(len(s.sheet_members(sheet, hexstruct.MEMBER_MIDDLE_EDGES)), 4)
            self.assertEqual(s.sheets().tolist(), [[0, hexstruct.CONFIGURATION_REGULAR]] * 3)
            self.assertEqual(s.problems(), "")

    def test_shipped_ellipsoid(self):
        # A polycube ball: an inner block and 6 around it. 8+8 = 16 nodes, 12+12+8 = 32 edges,
        # 6+6+12 = 24 patches, 7 components; the inner block's 12 edges and the 8 radial edges
        # are interior valence-3 singular edges. Sheets: 3 directions + the radial edges (closed);
        # chords: 3 through the inner block + 3 closed rings of radial patches.
        path = os.path.join(DATA, "ellipsoid.mesh")
        with hexstruct.Mesh.read(path) as mesh, mesh.structure() as s:
            summary = s.summary()
            expected = {"components": 7, "patches": 24, "edges": 32, "nodes": 16, "singular_edges": 20,
                        "singular_nodes": 16, "singular_edges_by_valence": {"3": 20}, "closed_singular_edges": 0,
                        "sheets": 4, "chords": 6, "closed_sheets": 1, "closed_chords": 3,
                        "degenerate_components": 0, "problems": ""}
            self.assertEqual({k: summary[k] for k in expected}, expected)
            components = s.hex_components().tolist()
            self.assertEqual(len(components), mesh.num_hexes)
            self.assertEqual(set(components), set(range(7)))
            dims = s.component_dims()
            for c in range(7):
                self.assertEqual(components.count(c), dims[c][0] * dims[c][1] * dims[c][2])
            self.assertEqual(int((s.patch_components()[:, 1] == -1).sum()), 6)
            nodes = s.nodes()
            for (start, end), chain in zip(s.edge_nodes(), s.edge_chains()):
                self.assertEqual((chain[0], chain[-1]), (nodes[start], nodes[end]))
            self.assertEqual(int((s.edge_singular_edges() != -1).sum()), 20)
            cli = os.environ.get("HEXSTRUCT_CLI")
            if cli:
                out = subprocess.run([cli, "structure", "--json", path], check=True, capture_output=True, text=True)
                reported = json.loads(out.stdout)
                self.assertEqual({k: reported[k] for k in summary}, summary)

    def test_progress_and_cancel(self):
        xyz, hexes = grid(2, 2, 2)
        seen = []
        with hexstruct.Mesh.create(xyz, hexes) as mesh:
            with mesh.structure(lambda fraction, stage: seen.append((fraction, stage)) and False) as s:
                self.assertEqual(s.num_components, 1)
            self.assertTrue(seen)
            self.assertTrue(all(0 <= f <= 1 and isinstance(stage, str) for f, stage in seen))
            with self.assertRaises(hexstruct.HexstructError) as ctx:
                mesh.structure(lambda fraction, stage: True)
            self.assertEqual(ctx.exception.status, 12)

    def test_errors_and_writers(self):
        xyz, hexes = grid(2, 1, 1)
        with hexstruct.Mesh.create(xyz, hexes) as mesh, mesh.structure() as s, \
                hexstruct.Mesh.create(CUBE, list(range(8))) as other:
            with self.assertRaises(hexstruct.HexstructError) as ctx:
                s.sheet_members(s.num_sheets, hexstruct.MEMBER_COMPONENTS)
            self.assertEqual(ctx.exception.status, 3)
            with self.assertRaises(hexstruct.HexstructError) as ctx:
                s.chord_members(0, 99)
            self.assertEqual(ctx.exception.status, 3)
            with self.assertRaises(hexstruct.HexstructError) as ctx:
                s.num_singular_edges_of_valence(0)
            self.assertEqual(ctx.exception.status, 1)
            with tempfile.TemporaryDirectory() as tmp:
                with self.assertRaises(hexstruct.HexstructError) as ctx:
                    s.write_wireframe(other, os.path.join(tmp, "w.vtk"))
                self.assertEqual(ctx.exception.status, 1)
                for write, name in ((s.write_singular_edges, "s.vtk"), (s.write_wireframe, "w.vtk")):
                    write(mesh, os.path.join(tmp, name))
                    with open(os.path.join(tmp, name)) as f:
                        self.assertTrue(f.readline().startswith("# vtk DataFile"))
        with hexstruct.Mesh.create(xyz, hexes[:8]) as mesh:
            s = mesh.structure()
        self.assertEqual(s.num_components, 1)  # outlives its mesh
        s.close()
        s.close()


class OptimizeTest(unittest.TestCase):
    def test_tangled_grid_is_untangled_and_remeshed(self):
        xyz, hexes = grid(4, 4, 4)
        centre = 2 + 5 * (2 + 5 * 2)
        xyz[3 * centre] += 1.6  # the centre vertex pushed through its neighbours
        with hexstruct.Mesh.create(xyz, hexes) as mesh:
            out, report = mesh.optimize(threads=2)
            with out:
                self.assertGreater(report["inverted_before"], 0)
                self.assertEqual(report["inverted"], 0)
                self.assertGreater(out.quality()["min_scaled_jacobian"], 0.95)
            fixed, report = mesh.optimize(boundary=hexstruct.BOUNDARY_FIXED)
            fixed.close()
            self.assertLess(report["hausdorff_relative"], 1e-12)
            finer, report = mesh.remesh(target_hexes=512, max_iterations=200)
            with finer:
                self.assertEqual(finer.num_hexes, 512)
                self.assertEqual(report["components_after"], 1)
            with self.assertRaises(hexstruct.HexstructError):
                mesh.optimize(max_iterations=0)


class AlignTest(unittest.TestCase):
    def test_misaligned_lens_is_aligned(self):
        # The shipped lens: two valence-3 singular edges one sheet apart, 7 components; its
        # aligned twin has 4.
        with hexstruct.Mesh.read(os.path.join(DATA, "misaligned_lens.vtk")) as mesh:
            before = mesh.structure()
            out, report = mesh.align(threads=2)
            with out:
                after = out.structure()
                self.assertEqual(before.num_components, 7)
                self.assertEqual(after.num_components, 4)
                self.assertEqual(report["components_after"], 4)
                self.assertEqual(report["singularity_graph_unchanged"], 1)
                self.assertGreater(out.quality()["min_scaled_jacobian"], 0.0)
                after.close()
            before.close()
            same, report = mesh.align(max_corrections=0, optimize=0)
            same.close()
            self.assertEqual(report["corrections"], 0)
            with self.assertRaises(hexstruct.HexstructError):
                mesh.align(max_corrections=-2)


class SimplifyTest(unittest.TestCase):
    def test_ellipsoid_becomes_one_block(self):
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "examples", "ellipsoid.mesh")
        with hexstruct.Mesh.read(path) as mesh:
            out, report = mesh.simplify(target_hexes=2000, optimize_iterations=400)
            with out:
                self.assertEqual(report["components_before"], 7)
                self.assertEqual(report["components_after"], 1)
                self.assertEqual(out.structure().summary()["components"], 1)
                self.assertGreater(out.quality()["min_scaled_jacobian"], 0)
                self.assertTrue(report["candidates"][0]["passed"])
                self.assertEqual(len(report["candidates"]), report["num_candidates"])
            with self.assertRaises(hexstruct.HexstructError):
                mesh.simplify(min_scaled_jacobian=2.0)


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of the `hexstruct` command (run by ctest with HEXSTRUCT_CLI set).

Counts on the real meshes are checked against ../shared/data/MANIFEST.md, whose numbers were
computed by independent scripts from the published files."""
import json
import os
import re
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("HXS_SHARED_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data"))
BAD = os.path.join(HERE, "..", "data", "bad")
EXAMPLES = os.path.join(HERE, "..", "data", "examples")


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)


def manifest_meshes():
    """(path, expected dict) for every vtk/medit/ovm hex mesh in the manifest."""
    path = os.path.join(SHARED, "MANIFEST.md")
    if not os.path.exists(path):
        return []
    rows = []
    for line in open(path, encoding="utf-8"):
        cols = [c.strip() for c in line.split("|")]
        if len(cols) < 11 or not cols[1].startswith("hex/") or cols[2] not in ("vtk", "medit", "ovm"):
            continue
        notes = cols[10]
        hexes = re.search(r"hex:(\d+)", cols[8])
        topo = {k: int(v) for k, v in re.findall(r"(bnd_quads|V-E\+F-C|bnd_euler|#SJ<=0|unused_verts)=(-?\d+)", notes)}
        if not hexes or "bnd_quads" not in topo:
            continue
        rows.append((cols[1], {"vertices": int(cols[7]), "hexes": int(hexes.group(1)), **topo,
                               "nonmanifold_faces": int(re.search(r"nonmanifold_faces=(\d+)", notes).group(1))}))
    return rows


class InfoOnRealMeshes(unittest.TestCase):
    def test_counts_match_the_manifest(self):
        meshes = manifest_meshes()
        if not meshes:
            self.skipTest("no ../shared/data")
        checked = 0
        for rel, want in meshes:
            with self.subTest(mesh=rel):
                r = run("info", "--json", os.path.join(SHARED, rel))
                self.assertEqual(r.returncode, 0, r.stderr)
                got = json.loads(r.stdout)
                self.assertEqual(got["vertices"], want["vertices"])
                self.assertEqual(got["hexes"], want["hexes"])
                self.assertEqual(got["boundary_quads"], want["bnd_quads"])
                self.assertEqual(got["euler_volume"], want["V-E+F-C"])
                self.assertEqual(got["euler_boundary"], want["bnd_euler"])
                problems = got["problems"]
                bad_corners = sum(problems.get(k, {}).get("count", 0) for k in ("inverted_hexes", "degenerate_hexes"))
                self.assertEqual(bad_corners, want["#SJ<=0"])
                self.assertEqual(problems.get("unreferenced_vertices", {}).get("count", 0), want["unused_verts"])
                self.assertEqual(problems.get("non_manifold_quads", {}).get("count", 0), want["nonmanifold_faces"])
                if want["#SJ<=0"] == 0 and want["nonmanifold_faces"] == 0:
                    self.assertTrue(got["valid"], got["problems"])
                else:
                    self.assertFalse(got["valid"])
                checked += 1
        self.assertGreater(checked, 50)

    def test_text_output_and_quiet(self):
        mesh = os.path.join(EXAMPLES, "ellipsoid.mesh")
        r = run("info", mesh)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("6816", r.stdout)
        self.assertIn("valid           yes", r.stdout)
        self.assertEqual(run("info", "--quiet", mesh).stdout, "")


class BadInput(unittest.TestCase):
    def test_every_bad_file_gives_exit_code_3_and_a_message(self):
        files = sorted(os.listdir(BAD)) if os.path.isdir(BAD) else []
        mesh_files = [f for f in files if f.endswith((".vtk", ".vtu", ".mesh", ".ovm"))]
        if not mesh_files:
            self.skipTest("no bad-input corpus")
        for name in mesh_files:
            with self.subTest(file=name):
                r = run("info", "--json", os.path.join(BAD, name))
                self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
                self.assertIn(name, r.stderr)
                self.assertEqual(r.stdout, "")

    def test_missing_file(self):
        r = run("info", "/nonexistent/dir/mesh.vtk")
        self.assertEqual(r.returncode, 3)
        self.assertIn("/nonexistent/dir/mesh.vtk", r.stderr)


class Usage(unittest.TestCase):
    def test_bad_usage_gives_exit_code_2(self):
        for args in ([], ["nosuchcommand"], ["info"], ["info", "a", "b"], ["info", "--bogus", "x.vtk"],
                     ["info", "--threads"], ["info", "--threads", "0", "x.vtk"], ["convert", "only-one"]):
            with self.subTest(args=args):
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertTrue(r.stderr)

    def test_threads_only_where_used(self):
        # Regression (issue 7, defect 5): each command has its own option table. --threads is
        # quality's only; elsewhere it is an unknown option, not silently ignored.
        grid = os.path.join(EXAMPLES, "grid_2x2x2.vtk")
        for command in ("info", "structure"):
            with self.subTest(command=command):
                r = run(command, "--threads", "2", grid)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn("unknown option --threads", r.stderr)
        # --threads 0 means all cores, as in the C API; out-of-range counts are refused.
        zero = run("quality", "--json", "--threads", "0", grid)
        one = run("quality", "--json", "--threads", "1", grid)
        self.assertEqual(zero.returncode, 0, zero.stderr)
        self.assertEqual(zero.stdout, one.stdout)
        for bad in ("-1", "4097", "two"):
            r = run("quality", "--threads", bad, grid)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("0..4096", r.stderr)
        self.assertIn("--threads", run("quality", "--help").stdout)
        self.assertNotIn("--threads", run("info", "--help").stdout)

    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("info", r.stdout)
        r = run("info", "--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("usage: hexstruct info", r.stdout)
        self.assertEqual(run("--version").returncode, 0)


class Convert(unittest.TestCase):
    def test_round_trip_through_every_format(self):
        src = os.path.join(EXAMPLES, "ellipsoid.mesh")
        base = json.loads(run("info", "--json", src).stdout)
        formats = [(".vtk", []), (".vtk", ["--binary"]), (".mesh", []), (".ovm", [])]
        if "vtu" in run("--version").stdout.split("features:")[1]:
            formats.append((".vtu", []))
        with tempfile.TemporaryDirectory() as tmp:
            for ext, extra in formats:
                with self.subTest(ext=ext, extra=extra):
                    out = os.path.join(tmp, "out" + ext)
                    r = run("convert", src, out, *extra)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    got = json.loads(run("info", "--json", out).stdout)
                    for key in ("vertices", "hexes", "boundary_quads", "genus", "valid", "euler_volume"):
                        self.assertEqual(got[key], base[key], key)
                    self.assertEqual(got["bounding_box"], base["bounding_box"])

    def test_failed_write_leaves_no_file(self):
        src = os.path.join(EXAMPLES, "grid_2x2x2.vtk")
        r = run("convert", src, "/nonexistent/dir/out.vtk")
        self.assertEqual(r.returncode, 3)
        with tempfile.TemporaryDirectory() as tmp:
            target = os.path.join(tmp, "out.unknown-extension")
            r = run("convert", src, target)
            self.assertNotEqual(r.returncode, 0)
            self.assertEqual(os.listdir(tmp), [])

    def test_input_is_never_modified(self):
        src = os.path.join(EXAMPLES, "grid_2x2x2.vtk")
        before = open(src, "rb").read()
        with tempfile.TemporaryDirectory() as tmp:
            run("convert", src, os.path.join(tmp, "x.mesh"))
        self.assertEqual(open(src, "rb").read(), before)


if __name__ == "__main__":
    unittest.main()


class StructureOut(unittest.TestCase):
    def test_component_ids_and_ijk_are_integer_cell_arrays(self):
        src = os.path.join(EXAMPLES, "ellipsoid.mesh")
        structure = json.loads(run("structure", "--json", src).stdout)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "blocks.vtk")
            r = run("structure", "--quiet", src, "--out", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            text = open(out, encoding="ascii").read()
            headers = re.findall(r"\n(SCALARS component_id \w+ 1|ijk 3 \d+ \w+)\n", text)
            self.assertEqual(len(headers), 2, "array headers not found")
            self.assertEqual(headers[0], "SCALARS component_id int 1")
            self.assertRegex(headers[1], r"^ijk 3 \d+ int$")
            hexes = int(re.search(r"\nCELL_DATA (\d+)", text).group(1))
            ids = text.split("\nSCALARS component_id int 1\n")[1].split("\n", 1)[1].split()[:hexes]
            self.assertEqual(len(set(int(v) for v in ids)), structure["components"])
            for name in ("blocks_singular.vtk", "blocks_wireframe.vtk"):
                self.assertTrue(os.path.exists(os.path.join(tmp, name)), name)

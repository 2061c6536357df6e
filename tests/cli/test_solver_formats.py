# SPDX-License-Identifier: BSD-3-Clause
"""`hexstruct convert` through the solver formats and `hexstruct blocks`, end to end.

Counts are checked against ../shared/data/MANIFEST.md (independent scripts) and, for the
ellipsoid's 7 blocks, against its known polycube structure (README, examples/CMakeLists.txt)."""
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("HXS_SHARED_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data"))


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)


def info(path):
    r = run("info", path, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def has_feature(name):
    return name in run("--version").stdout


class ConvertThroughSolverFormats(unittest.TestCase):
    def test_round_trip_counts(self):
        src = os.path.join(SHARED, "hex", "mfem", "unstructured_hex.v22.msh")
        if not os.path.exists(src):
            self.skipTest("no ../shared/data")
        want = info(src)
        self.assertEqual(want["hexes"], 400)  # MANIFEST.md
        with tempfile.TemporaryDirectory() as d:
            outs = ["a.msh", "a.mesh", "a.vtk"]
            if run("convert", src, os.path.join(d, "probe.exo")).returncode == 0:
                outs.append("a.exo")
            if run("convert", src, os.path.join(d, "probe.cgns")).returncode == 0:
                outs.append("a.cgns")
            for name in outs:
                out = os.path.join(d, name)
                r = run("convert", src, out)
                self.assertEqual(r.returncode, 0, r.stderr)
                back = os.path.join(d, "back_" + name + ".msh")
                r = run("convert", out, back, "--gmsh22")
                self.assertEqual(r.returncode, 0, r.stderr)
                got = info(back)
                for key in ("vertices", "hexes"):
                    self.assertEqual(got[key], want[key], name + " " + key)
            r = run("convert", src, os.path.join(d, "a.inp"))
            self.assertEqual(r.returncode, 0, r.stderr)
            text = open(os.path.join(d, "a.inp")).read()
            self.assertEqual(text.count("\n") - text.count("*") - 1, 573 + 400)  # node and element lines

    def test_truncated_gmsh_is_a_format_error(self):
        src = os.path.join(SHARED, "hex", "mfem", "unstructured_hex.v22.msh")
        if not os.path.exists(src):
            self.skipTest("no ../shared/data")
        with tempfile.TemporaryDirectory() as d:
            cut = os.path.join(d, "cut.msh")
            data = open(src).read()
            open(cut, "w").write(data[: len(data) // 2])
            r = run("info", cut)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("cut.msh:", r.stderr)


MESHIO_CHECK = r"""
import sys, meshio
m = meshio.read(sys.argv[1])
cells = {c.type: len(c.data) for c in m.cells}
print(len(m.points), cells.get("hexahedron", 0), cells.get("quad", 0))
"""


def python_with_meshio():
    """An interpreter that has meshio (Debian's python3-meshio lives in /usr/bin/python3)."""
    import sys
    for exe in (sys.executable, "/usr/bin/python3"):
        if os.path.exists(exe) and subprocess.run([exe, "-c", "import meshio"], capture_output=True).returncode == 0:
            return exe
    return None


class IndependentReader(unittest.TestCase):
    """meshio (which we did not write) reads our Gmsh 4.1, Gmsh 2.2 and Abaqus files."""

    def test_meshio_reads_our_files(self):
        exe = python_with_meshio()
        src = os.path.join(SHARED, "hex", "livesu2015_edgecone", "block_in.mesh")
        if exe is None or not os.path.exists(src):
            self.skipTest("meshio (python3-meshio) or ../shared/data missing")
        with tempfile.TemporaryDirectory() as d:
            for name, extra, quads in (("a.msh", [], 1200), ("b.msh", ["--gmsh22"], 1200), ("c.inp", [], 0)):
                out = os.path.join(d, name)
                r = run("convert", src, out, *extra)
                self.assertEqual(r.returncode, 0, r.stderr)
                r = subprocess.run([exe, "-c", MESHIO_CHECK, out], capture_output=True, text=True, timeout=300)
                self.assertEqual(r.returncode, 0, r.stderr)
                # MANIFEST.md: 3180 vertices, 2520 hexes, 1200 boundary quads (its side set).
                self.assertEqual(r.stdout.split(), ["3180", "2520", str(quads)], name)


class Blocks(unittest.TestCase):
    def test_ellipsoid_blocks(self):
        src = os.path.join(SHARED, "hex", "cinolib", "ellipsoid.mesh")
        if not os.path.exists(src):
            self.skipTest("no ../shared/data")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "e.vtm")
            r = run("blocks", src, out, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            j = json.loads(r.stdout)
            # A polycube ball: an inner block and 6 around it; 6 inner faces + 12 between neighbours.
            self.assertEqual(j["blocks"], 7)
            self.assertEqual(j["interfaces"], 18)
            self.assertEqual(len(os.listdir(os.path.join(d, "e_blocks"))), 7)
            cells = 0
            for name in os.listdir(os.path.join(d, "e_blocks")):
                text = open(os.path.join(d, "e_blocks", name)).read()
                ext = text.split('WholeExtent="')[1].split('"')[0].split()
                cells += int(ext[1]) * int(ext[3]) * int(ext[5])
            self.assertEqual(cells, 6816)  # every hex in exactly one block (MANIFEST.md count)
            # Components as element blocks, through Gmsh physical volumes.
            msh = os.path.join(d, "e.msh")
            r = run("convert", src, msh, "--component-blocks")
            self.assertEqual(r.returncode, 0, r.stderr)
            text = open(msh).read()
            names = text.split("$PhysicalNames\n")[1].split("$EndPhysicalNames")[0].splitlines()[1:]
            self.assertEqual(sorted(n for n in names if n.startswith("3 ")),
                             sorted('3 %d "component_%d"' % (c + 1, c) for c in range(7)))
            r = run("blocks", src, os.path.join(d, "e.txt"))
            self.assertNotEqual(r.returncode, 0)


if __name__ == "__main__":
    unittest.main()

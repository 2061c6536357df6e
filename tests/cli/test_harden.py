# SPDX-License-Identifier: BSD-3-Clause
"""Hardening of the `hexstruct` command (issue 14): one definition of "valid for structure"
shared by info and structure, writers that follow links and refuse device nodes, and
byte-identical outputs across separate runs and thread counts."""
import glob
import hashlib
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
BAD = os.path.join(HERE, "..", "data", "bad")
EXAMPLES = os.path.join(HERE, "..", "data", "examples")


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class ValidForStructure(unittest.TestCase):
    def test_info_and_structure_agree_on_every_bad_mesh(self):
        files = sorted(glob.glob(os.path.join(BAD, "meshes", "*.vtk")))
        self.assertGreaterEqual(len(files), 10)
        for path in files:
            with self.subTest(mesh=os.path.basename(path)):
                info = run("info", "--json", path)
                self.assertEqual(info.returncode, 0, info.stderr)
                fit = json.loads(info.stdout)["valid_for_structure"]
                structure = run("structure", "--json", path)
                self.assertEqual(structure.returncode == 0, fit, structure.stderr)
                if not fit:
                    self.assertEqual(structure.returncode, 3, structure.stderr)  # bad input
                    self.assertIn("hexstruct", structure.stderr)

    def test_two_identical_hexes(self):
        path = os.path.join(BAD, "meshes", "duplicate_hexes.vtk")
        got = json.loads(run("info", "--json", path).stdout)
        self.assertFalse(got["valid"])
        self.assertFalse(got["valid_for_structure"])
        self.assertEqual(got["problems"]["duplicate_hexes"]["first_ids"], [1])
        r = run("structure", path)
        self.assertEqual(r.returncode, 3)
        self.assertIn("hex 1 has the same vertices as an earlier hex", r.stderr)
        self.assertIn("not valid for structure", run("info", path).stdout)


class Writers(unittest.TestCase):
    def test_a_link_is_followed_and_kept(self):
        with tempfile.TemporaryDirectory() as d:
            real = os.path.join(d, "real.vtk")
            link = os.path.join(d, "link.vtk")
            with open(real, "w") as f:
                f.write("old")
            os.symlink("real.vtk", link)
            r = run("convert", os.path.join(EXAMPLES, "grid_2x2x2.vtk"), link)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.islink(link))
            self.assertEqual(os.readlink(link), "real.vtk")
            self.assertEqual(json.loads(run("info", "--json", real).stdout)["hexes"], 8)
            self.assertEqual(sorted(os.listdir(d)), ["link.vtk", "real.vtk"])

    def test_device_nodes_and_folders_are_refused(self):
        grid = os.path.join(EXAMPLES, "grid_2x2x2.vtk")
        with tempfile.TemporaryDirectory() as d:
            os.symlink("/dev/null", os.path.join(d, "null.vtk"))
            os.mkdir(os.path.join(d, "folder.vtk"))
            for target, kind in [(os.path.join(d, "null.vtk"), "character device"),
                                 (os.path.join(d, "folder.vtk"), "directory")]:
                with self.subTest(target=target):
                    r = run("convert", grid, target)
                    self.assertNotEqual(r.returncode, 0)
                    self.assertIn("not a regular file", r.stderr)
                    self.assertIn(kind, r.stderr)
            # /dev/null itself has no extension to pick a format: refused before the check.
            self.assertNotEqual(run("convert", grid, "/dev/null").returncode, 0)
            self.assertTrue(os.path.islink(os.path.join(d, "null.vtk")))
            self.assertEqual(sorted(os.listdir(d)), ["folder.vtk", "null.vtk"])
            self.assertEqual(os.listdir(os.path.join(d, "folder.vtk")), [])


class Determinism(unittest.TestCase):
    """Separate processes, 1, 2 and 4 threads: the same bytes."""

    def outputs(self, args, threads_flag=True):
        digests = set()
        for threads in ["1", "2", "4", "1"]:
            extra = ["--threads", threads] if threads_flag else []
            r = run(*args, *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            digests.add(hashlib.sha256(r.stdout.encode()).hexdigest())
        return digests

    def test_quality_and_structure_json(self):
        mesh = os.path.join(EXAMPLES, "ellipsoid.mesh")
        self.assertEqual(len(self.outputs(["quality", "--json", mesh])), 1)
        self.assertEqual(len(self.outputs(["structure", "--json", mesh], threads_flag=False)), 1)

    def test_written_files(self):
        mesh = os.path.join(EXAMPLES, "ellipsoid.mesh")
        with tempfile.TemporaryDirectory() as d:
            for ext in ["vtk", "mesh", "ovm", "msh", "inp"]:
                digests = set()
                for k in range(2):
                    out = os.path.join(d, "%d.%s" % (k, ext))
                    r = run("convert", mesh, out)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    digests.add(sha256(out))
                self.assertEqual(len(digests), 1, ext)


if __name__ == "__main__":
    unittest.main()

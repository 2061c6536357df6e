# SPDX-License-Identifier: BSD-3-Clause
"""`hexstruct study` end to end on a tiny mesh: the outputs a researcher reads, and the same
summary.json (but for its run time) from 1 thread, 2 threads and 2 MPI ranks."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
GRID = os.path.join(HERE, "..", "data", "examples", "grid_2x2x2.vtk")
SMALL = ["--alpha", "3", "--beta", "2", "--seed", "5", "--quiet"]


def run(*args, launcher=(), env=None):
    return subprocess.run([*launcher, CLI, *args], capture_output=True, text=True, timeout=600, env=env)


def summary_without_time(folder):
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        data = json.load(f)
    del data["seconds"]
    return data


class Study(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="hxs_study_cli_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_outputs(self):
        out = os.path.join(self.tmp, "one")
        r = run("study", GRID, "--out", out, "--write-dataset", "--apps", "poisson,stokes", "--k", "5", *SMALL)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        for key in ("samples", "metrics", "correlation", "clusters", "seconds", "rankings", "findings"):
            self.assertIn(key, s)
        self.assertEqual(len(s["metrics"]), 38 + 4)
        self.assertEqual(s["metrics"][-4:], ["max_eigen_poisson", "min_eigen_poisson", "max_eigen_stokes", "min_eigen_stokes"])
        self.assertGreater(s["samples"], 10)
        c = s["correlation"]
        self.assertEqual(len(c), 42)
        for i in range(42):
            self.assertEqual(len(c[i]), 42)
            self.assertEqual(c[i][i], 1.0)
            for j in range(42):
                self.assertAlmostEqual(c[i][j], c[j][i], places=12)
                self.assertLessEqual(abs(c[i][j]), 1.0)
        self.assertEqual(len(s["clusters"]), 5)
        self.assertEqual(sorted(k for g in s["clusters"] for k in g), sorted(s["metrics"]))
        self.assertEqual(len(s["rankings"]["stokes"]["max_eigen"]), 38)
        for name in ("correlation.svg", "dendrogram.svg", "parallel_coordinates_grid_2x2x2.svg", "ranking_poisson.svg"):
            root = ET.parse(os.path.join(out, name)).getroot()  # well-formed XML, an <svg> document
            self.assertTrue(root.tag.endswith("svg"), name)
        with open(os.path.join(out, "samples_grid_2x2x2.csv"), encoding="utf-8") as f:
            self.assertEqual(len(f.read().splitlines()), s["samples"] + 1)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            self.assertIn("Max.E.", f.read())
        with open(os.path.join(out, "grid_2x2x2.hxsd"), "rb") as f:
            self.assertTrue(f.read(20).startswith(b"hexstruct-dataset 1\n"))

    def test_same_results_for_threads_and_ranks(self):
        runs = {}
        for label, extra, launcher in (("1 thread", ["--threads", "1"], ()), ("2 threads", ["--threads", "2"], ())):
            out = os.path.join(self.tmp, label.replace(" ", "_"))
            r = run("study", GRID, "--out", out, *SMALL, *extra, launcher=launcher)
            self.assertEqual(r.returncode, 0, r.stderr)
            runs[label] = summary_without_time(out)
        self.assertEqual(runs["1 thread"], runs["2 threads"])
        version = run("--version").stdout
        mpirun = shutil.which("mpirun")
        if " mpi" not in version or not mpirun:
            self.skipTest("built without MPI or no mpirun")
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_rmaps_base_oversubscribe="1")
        out = os.path.join(self.tmp, "2_ranks")
        r = run("study", GRID, "--out", out, *SMALL, launcher=(mpirun, "-n", "2"), env=env)
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        self.assertEqual(summary_without_time(out), runs["1 thread"])

    def test_bad_input(self):
        self.assertEqual(run("study", GRID, *SMALL).returncode, 2)  # no --out
        self.assertEqual(run("study", "--out", self.tmp).returncode, 2)  # no mesh
        self.assertEqual(run("study", GRID, "--out", self.tmp, "--alpha", "0").returncode, 2)
        r = run("study", GRID, "--out", self.tmp, "--apps", "heat")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("heat", r.stderr)
        self.assertEqual(run("study", os.path.join(self.tmp, "missing.vtk"), "--out", self.tmp).returncode, 3)
        r = run("study", GRID, "--out", self.tmp, "--noise", "7", "--quiet")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("noise", r.stderr)


if __name__ == "__main__":
    unittest.main()

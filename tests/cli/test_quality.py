# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of `hexstruct quality` (run with HEXSTRUCT_CLI set, as test_cli.py).

The statistics are checked against VTK's vtkMeshQuality run by a Python that has the vtk
module (this one, or /usr/bin/python3 with Debian's python3-vtk9); without one those checks
skip."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")
HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.environ.get("HXS_SHARED_DATA_DIR", os.path.join(HERE, "..", "..", "..", "shared", "data"))

KEYS = ("min_diagonal avg_diagonal max_dimension avg_dimension min_distortion avg_distortion max_edge_ratio "
        "avg_edge_ratio min_jacobian avg_jacobian max_max_edge_ratio avg_max_edge_ratio max_aspect_frobenius "
        "avg_aspect_frobenius max_mean_aspect_frobenius avg_mean_aspect_frobenius max_oddy avg_oddy "
        "min_relative_size_squared avg_relative_size_squared min_scaled_jacobian avg_scaled_jacobian min_shape "
        "avg_shape min_shape_and_size avg_shape_and_size min_shear avg_shear min_shear_and_size avg_shear_and_size "
        "max_skew avg_skew min_stretch avg_stretch max_taper avg_taper min_volume max_volume").split()

# vtkMeshQuality measure per JSON key stem (in HXS_METRIC order).
VTK_MEASURES = [("diagonal", "Diagonal"), ("dimension", "Dimension"), ("distortion", "Distortion"),
                ("edge_ratio", "EdgeRatio"), ("jacobian", "Jacobian"), ("max_edge_ratio", "MaxEdgeRatios"),
                ("aspect_frobenius", "MaxAspectFrobenius"), ("mean_aspect_frobenius", "MedAspectFrobenius"),
                ("oddy", "Oddy"), ("relative_size_squared", "RelativeSizeSquared"),
                ("scaled_jacobian", "ScaledJacobian"), ("shape", "Shape"), ("shape_and_size", "ShapeAndSize"),
                ("shear", "Shear"), ("shear_and_size", "ShearAndSize"), ("skew", "Skew"), ("stretch", "Stretch"),
                ("taper", "Taper"), ("volume", "Volume")]

ORACLE = r"""
import json, sys, vtk
reader = vtk.vtkUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
out = {}
for stem, measure in json.loads(sys.argv[2]):
    q = vtk.vtkMeshQuality()
    q.SetInputData(reader.GetOutput())
    getattr(q, "SetHexQualityMeasureTo" + measure)()
    q.Update()
    t = q.GetOutput().GetFieldData().GetArray("Mesh Hexahedron Quality").GetTuple(0)
    out[stem] = {"min": t[0], "avg": t[1], "max": t[2], "n": t[4]}
print(json.dumps(out))
"""


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)


def vtk_python():
    for exe in (sys.executable, "/usr/bin/python3"):
        if exe and os.path.exists(exe) and subprocess.run([exe, "-c", "import vtk"], capture_output=True).returncode == 0:
            return exe
    return None


def mesh(rel):
    path = os.path.join(SHARED, rel)
    return path if os.path.exists(path) else None


def near(a, b, unit=1.0):
    return a == b or abs(a - b) <= 1e-12 * max(abs(b), unit)


class QualityJson(unittest.TestCase):
    def test_keys_and_unit_cube_values(self):
        path = mesh("hex/mfem/beam-hex.vtk")
        if not path:
            self.skipTest("no ../shared/data")
        r = run("quality", "--json", path)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = json.loads(r.stdout)
        self.assertEqual(got["hexes"], 8)
        for key in KEYS:
            self.assertIn(key, got)
        self.assertEqual(got["min_scaled_jacobian"], 1.0)
        self.assertEqual(got["max_oddy"], 0.0)
        self.assertAlmostEqual(got["max_dimension"], 3 ** -0.5, places=15)
        self.assertEqual(set(got["worst_hex"]), {k for k in KEYS if not k.startswith("avg_")})
        self.assertEqual(got["degenerate"]["scaled_jacobian"], 0)

    def test_thread_count_does_not_change_a_bit(self):
        path = mesh("hex/pz_hexalab_copies/big_buddy.mesh")
        if not path:
            self.skipTest("no ../shared/data")
        one = run("quality", "--json", "--threads", "1", path)
        two = run("quality", "--json", "--threads", "2", path)
        self.assertEqual(one.returncode, 0, one.stderr)
        self.assertEqual(one.stdout, two.stdout)

    def test_histogram_and_single_metric(self):
        path = mesh("hex/livesu2015_edgecone/dragon_in.mesh")
        if not path:
            self.skipTest("no ../shared/data")
        r = run("quality", "--json", "--histogram", "--metric", "ScaledJacobian", path)
        self.assertEqual(r.returncode, 0, r.stderr)
        got = json.loads(r.stdout)
        self.assertEqual(list(got["metrics"]), ["scaled_jacobian"])
        h = got["histograms"]["scaled_jacobian"]
        self.assertEqual(sum(h["counts"]) + h["degenerate"], got["hexes"])
        self.assertEqual(h["lower"], got["min_scaled_jacobian"])
        text = run("quality", "--histogram", "--metric", "shape", path)
        self.assertEqual(text.returncode, 0, text.stderr)
        self.assertIn("shape", text.stdout)
        self.assertIn("#", text.stdout)

    def test_bad_usage_and_input(self):
        self.assertEqual(run("quality", "--metric", "warpage", "x.vtk").returncode, 2)
        self.assertEqual(run("quality").returncode, 2)
        self.assertEqual(run("quality", "/nonexistent/file.vtk").returncode, 3)


class QualityOut(unittest.TestCase):
    def test_out_writes_every_metric_as_cell_data(self):
        path = mesh("hex/mfem/fichera.vtk")
        if not path:
            self.skipTest("no ../shared/data")
        folder = tempfile.mkdtemp()
        try:
            out = os.path.join(folder, "q.vtk")
            r = run("quality", "--out", out, path)
            if r.returncode != 0 and "UNSUPPORTED" in r.stderr:
                self.skipTest("this build cannot write .vtk")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out, encoding="latin-1") as f:
                text = f.read()
            for stem, _ in VTK_MEASURES:
                self.assertIn("SCALARS " + stem + " ", text)
        finally:
            shutil.rmtree(folder)


class QualityAgainstVtk(unittest.TestCase):
    def test_statistics_equal_vtkmeshquality(self):
        exe = vtk_python()
        if not exe:
            self.skipTest("no Python with the vtk module")
        files = ["hex/huang2014_l1polycube/rod.vtk", "hex/gao2017_octree/bone_input_tri_hexa.vtk",
                 "hex/pz_hexalab_copies/Cpadded.vtk", "hex/mfem/fichera.vtk"]
        checked = 0
        for rel in files:
            path = mesh(rel)
            if not path:
                continue
            with self.subTest(mesh=rel):
                r = run("quality", "--json", path)
                self.assertEqual(r.returncode, 0, r.stderr)
                got = json.loads(r.stdout)
                o = subprocess.run([exe, "-c", ORACLE, path, json.dumps(VTK_MEASURES)], capture_output=True,
                                   text=True, timeout=600)
                self.assertEqual(o.returncode, 0, o.stderr)
                want = json.loads(o.stdout)
                for key in KEYS:
                    kind, stem = key.split("_", 1)
                    if stem == "edge_ratio":
                        continue  # hexstruct takes all 12 edges, VTK 9.1 only 6 (by design)
                    w = want[stem][{"min": "min", "max": "max", "avg": "avg"}[kind]]
                    unit = abs(got["reference_volume"]) if stem in ("jacobian", "volume") else 1.0
                    self.assertTrue(near(got[key], w, unit), f"{key}: hexstruct {got[key]!r}, VTK {w!r}")
                self.assertEqual(got["hexes"], int(want["volume"]["n"]))
                checked += 1
        if not checked:
            self.skipTest("no ../shared/data")


if __name__ == "__main__":
    unittest.main()

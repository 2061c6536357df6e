# SPDX-License-Identifier: BSD-3-Clause
"""End-to-end tests of `hexstruct generate` (run with HEXSTRUCT_CLI set, as test_cli.py).
Skipped when the command reports that libhexstruct_generate was not built."""
import json
import math
import os
import subprocess
import tempfile
import unittest

CLI = os.environ.get("HEXSTRUCT_CLI", "hexstruct")


def cylinder_off(path, length=4.0, around=24, along=20, drop_last=False):
    """A closed cylinder of radius 1 along z with fan-triangulated caps, as OFF."""
    verts, tris = [], []
    for i in range(along):
        z = length * i / (along - 1)
        for k in range(around):
            a = 2 * math.pi * k / around
            verts.append((math.cos(a), math.sin(a), z))
    idx = lambda i, k: i * around + k % around
    for i in range(along - 1):
        for k in range(around):
            tris += [(idx(i, k), idx(i, k + 1), idx(i + 1, k + 1)), (idx(i, k), idx(i + 1, k + 1), idx(i + 1, k))]
    bottom, top = len(verts), len(verts) + 1
    verts += [(0, 0, 0), (0, 0, length)]
    for k in range(around):
        tris.append((idx(0, k + 1), idx(0, k), bottom))
        tris.append((idx(along - 1, k), idx(along - 1, k + 1), top))
    if drop_last:
        tris.pop()
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        for v in verts:
            f.write("%.17g %.17g %.17g\n" % v)
        for t in tris:
            f.write("3 %d %d %d\n" % t)


class GenerateTest(unittest.TestCase):
    def run_cli(self, *args):
        return subprocess.run([CLI, "generate", *args], capture_output=True, text=True, timeout=600)

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        probe = self.run_cli("--help")
        if "otherwise reports unsupported" not in probe.stdout:
            self.skipTest("generate command missing")

    def tearDown(self):
        self.tmp.cleanup()

    def test_cylinder_between_its_caps_gives_five_components(self):
        surf = os.path.join(self.tmp.name, "cyl.off")
        out = os.path.join(self.tmp.name, "cyl.vtk")
        cylinder_off(surf)
        r = self.run_cli(surf, out, "--min", "0,0,0,1.001", "--max", "0,0,4,1.001", "--edge", "0.03",
                         "--elements", "2000", "--json")
        if "unsupported" in r.stderr.lower():
            self.skipTest("built without libhexstruct_generate")
        self.assertEqual(r.returncode, 0, r.stderr)
        report = json.loads(r.stdout)
        for key in ("hexes", "components", "min_scaled_jacobian", "avg_scaled_jacobian", "hausdorff_relative", "seconds"):
            self.assertIn(key, report)
        self.assertEqual(report["components"], 5)
        self.assertGreater(report["min_scaled_jacobian"], 0.2)
        self.assertGreater(report["avg_scaled_jacobian"], 0.85)
        self.assertLess(report["hausdorff_relative"], 0.01)
        self.assertTrue(os.path.getsize(out) > 0)
        info = subprocess.run([CLI, "info", out, "--json"], capture_output=True, text=True, timeout=120)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn(str(report["hexes"]), info.stdout)

    def test_open_surface_is_refused_with_exit_code_3(self):
        surf = os.path.join(self.tmp.name, "open.off")
        cylinder_off(surf, drop_last=True)
        r = self.run_cli(surf, os.path.join(self.tmp.name, "x.vtk"))
        if "unsupported" in r.stderr.lower():
            self.skipTest("built without libhexstruct_generate")
        self.assertEqual(r.returncode, 3)
        self.assertIn("open surface", r.stderr)

    def test_usage_errors(self):
        r = self.run_cli("a.off")
        self.assertEqual(r.returncode, 2)
        r = self.run_cli("a.off", "b.vtk", "--min", "0,0,0")
        self.assertEqual(r.returncode, 2)
        r = self.run_cli("a.off", "b.vtk", "--resolution", "3,4")
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

# SPDX-License-Identifier: BSD-3-Clause
"""hexstruct_capi.generate_sweep_arrays from Python (libhexstruct_generate); skipped when the
library is not built. Run as the other binding tests (HEXSTRUCT_GENERATE_LIBRARY set by CTest)."""
import math
import os
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bindings", "python"))
import hexstruct_capi as capi  # noqa: E402


def cylinder(around=16, along=12, length=3.0):
    xyz = [(math.cos(2 * math.pi * k / around), math.sin(2 * math.pi * k / around), length * i / (along - 1))
           for i in range(along) for k in range(around)]
    idx = lambda i, k: i * around + k % around  # noqa: E731
    tri = []
    for i in range(along - 1):
        for k in range(around):
            tri += [(idx(i, k), idx(i, k + 1), idx(i + 1, k + 1)), (idx(i, k), idx(i + 1, k + 1), idx(i + 1, k))]
    bottom, top = len(xyz), len(xyz) + 1
    xyz += [(0, 0, 0), (0, 0, length)]
    for k in range(around):
        tri += [(idx(0, k + 1), idx(0, k), bottom), (idx(along - 1, k), idx(along - 1, k + 1), top)]
    return np.array(xyz, dtype=float), np.array(tri, dtype=np.int64)


def generate_library():
    try:
        capi.library("hexstruct_generate")
        return True
    except Exception:  # built without it
        return False


@pytest.mark.skipif(not generate_library(), reason="libhexstruct_generate not built")
def test_cylinder_sweep_from_python():
    xyz, tri = cylinder()
    o = capi.hxs_generate_options()
    capi.generate_options_init(o)
    ctypes = capi.ctypes
    lo = (ctypes.c_double * 3)(0, 0, 0)  # borrowed by the call: kept alive below
    hi = (ctypes.c_double * 3)(0, 0, 3)
    o.min_points, o.num_min_points, o.min_radius = ctypes.cast(lo, ctypes.c_void_p), 1, 1.001
    o.max_points, o.num_max_points, o.max_radius = ctypes.cast(hi, ctypes.c_void_p), 1, 1.001
    o.edge_fraction = 0.05
    o.resolution[0], o.resolution[1], o.resolution[2] = 4, 4, 8
    mesh, report = capi.generate_sweep_arrays(xyz, tri, o)
    try:
        assert capi.mesh_num_hexes(mesh) == 8 * (16 + 16)
        assert report.components == 5
        assert report.min_scaled_jacobian > 0.2
    finally:
        capi.mesh_destroy(mesh)
    del lo, hi


@pytest.mark.skipif(not generate_library(), reason="libhexstruct_generate not built")
def test_open_surface_raises_with_the_message():
    xyz, tri = cylinder()
    with pytest.raises(Exception) as err:
        capi.generate_sweep_arrays(xyz, tri[:-1])
    assert "open surface" in str(err.value)

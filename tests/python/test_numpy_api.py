# SPDX-License-Identifier: BSD-3-Clause
"""The whole C API from Python: every function has its hexstruct_capi function, NumPy arrays in
and out, options and progress, surfaces, data arrays, constants by name (run by ctest/pytest)."""
import os
import re
import sys

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bindings", "python"))
import hexstruct  # noqa: E402
import hexstruct_capi as capi  # noqa: E402

DATA = os.path.join(HERE, "..", "data")
CUBE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)


def grid(nx, ny, nz):
    ids = np.arange((nx + 1) * (ny + 1) * (nz + 1)).reshape(nz + 1, ny + 1, nx + 1)
    xyz = np.array([(i, j, k) for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)], float)
    hexes = [[ids[k, j, i], ids[k, j, i + 1], ids[k, j + 1, i + 1], ids[k, j + 1, i],
              ids[k + 1, j, i], ids[k + 1, j, i + 1], ids[k + 1, j + 1, i + 1], ids[k + 1, j + 1, i]]
             for k in range(nz) for j in range(ny) for i in range(nx)]
    return xyz, np.array(hexes)


def test_every_header_function_has_a_python_function():
    include = os.path.join(HERE, "..", "..", "capi", "include", "hexstruct")
    declared = set()
    for name in os.listdir(include):
        if name.endswith(".h"):
            declared |= set(re.findall(r"HXS_\w*API [^(]*?\b(hxs_\w+)\(", open(os.path.join(include, name)).read()))
    assert len(declared) > 80
    assert declared == set(capi.PROTOTYPES)
    missing = [f for f in declared if not callable(getattr(capi, f[4:], None))]
    assert missing == []


def test_constants_by_name():
    assert hexstruct.OK == 0 and hexstruct.ERROR_CANCELLED == 12
    assert hexstruct.METRIC_SCALED_JACOBIAN == 10 and hexstruct.METRIC_COUNT == 19
    assert hexstruct.STATISTIC_COUNT == 38 and hexstruct.FORMAT_VTU == 2
    assert hexstruct.STATUS_NAMES[4] == "HXS_ERROR_BUFFER_TOO_SMALL"
    assert hexstruct.METRICS["taper"] == hexstruct.METRIC_TAPER


def test_numpy_in_and_out():
    xyz, hexes = grid(2, 1, 1)
    with hexstruct.Mesh.create(xyz, hexes) as mesh:
        assert mesh.vertices().shape == (12, 3) and mesh.vertices().dtype == np.float64
        assert np.array_equal(mesh.vertices(), xyz)
        assert np.array_equal(mesh.hexes(), hexes) and mesh.hexes().dtype == np.int64
        assert mesh.bounding_box().tolist() == [0, 0, 0, 2, 1, 1]
        assert mesh.boundary_quads().shape == (10, 4)
        sj = mesh.quality_per_hex(hexstruct.METRIC_SCALED_JACOBIAN)
        assert sj.shape == (2,) and np.allclose(sj, 1.0)
        every = mesh.quality_per_hex_all(threads=1)
        assert every.shape == (19, 2)
        assert np.array_equal(every[hexstruct.METRIC_SCALED_JACOBIAN], sj)
    with pytest.raises(ValueError):
        hexstruct.Mesh.create(xyz[:, :2].ravel()[:-1], hexes)


def test_quality_options_and_progress():
    xyz, hexes = grid(3, 3, 3)
    with hexstruct.Mesh.create(xyz, hexes) as mesh:
        seen = []
        q = mesh.quality(threads=2, progress=lambda f, stage: seen.append(f) and False)
        assert seen and all(0 <= f <= 1 for f in seen)
        assert q["hexes"] == 27 and q["min_scaled_jacobian"] == pytest.approx(1.0)
        with pytest.raises(hexstruct.HexstructError) as e:
            mesh.quality(progress=lambda f, stage: True)
        assert e.value.status == hexstruct.ERROR_CANCELLED
        # A reference volume of 2 makes the relative size squared of unit hexes (1/2)^2.
        r = mesh.quality_report(reference_volume=2.0)
        assert r.reference_volume == 2.0
        assert r.min[hexstruct.METRIC_RELATIVE_SIZE_SQUARED] == pytest.approx(0.25)
        with pytest.raises(hexstruct.HexstructError) as e:
            mesh.quality(threads=-1)
        assert e.value.status == hexstruct.ERROR_INVALID_ARGUMENT


def test_metric_and_statistic_info():
    info = hexstruct.metric_info("scaled_jacobian")
    assert info["name"] == "scaled_jacobian" and info["trend"] == 1
    assert hexstruct.statistic_info(info["worst_statistic"])["key"] == "min_scaled_jacobian"
    assert hexstruct.statistic_keys()[-1] == "max_volume"
    values = hexstruct.hex_metrics(CUBE)
    assert values.shape == (19,) and values[hexstruct.METRIC_SCALED_JACOBIAN] == pytest.approx(1.0)
    with pytest.raises(hexstruct.HexstructError) as e:
        hexstruct.metric_info(99)
    assert e.value.status == hexstruct.ERROR_OUT_OF_RANGE


def test_data_arrays_round_trip(tmp_path):
    xyz, hexes = grid(2, 1, 1)
    path = str(tmp_path / "arrays.vtk")
    with hexstruct.Mesh.create(xyz, hexes) as mesh:
        mesh.write(path, point_data={"d": xyz * 2}, cell_data={"c": [1.5, -2.0]})
        with pytest.raises(hexstruct.HexstructError) as e:
            mesh.write(path, cell_data={"c": [1.0, 2.0, 3.0]})  # 3 entries for 2 hexes
        assert e.value.status == hexstruct.ERROR_INVALID_ARGUMENT
    with hexstruct.Mesh.read(path) as back:
        arrays = back.arrays()
        assert arrays["c"][0] is True and arrays["c"][1].ravel().tolist() == [1.5, -2.0]
        assert arrays["d"][0] is False and np.allclose(arrays["d"][1], xyz * 2)
    with hexstruct.Mesh.read(path, keep_arrays=False) as back:
        assert back.arrays() == {}
    with pytest.raises(hexstruct.HexstructError) as e:
        hexstruct.Mesh.read(path, format=99)
    assert e.value.status == hexstruct.ERROR_OUT_OF_RANGE


def test_integer_arrays_keep_their_type(tmp_path):
    xyz, hexes = grid(2, 1, 1)
    labels = np.array([7, -3], dtype=np.int32)
    ids = (np.arange(12, dtype=np.int64) + (1 << 40)).reshape(12, 1)
    for name in ("ints.vtk", "ints.vtu"):
        if name.endswith(".vtu") and not hexstruct.has_feature(hexstruct.FEATURE_VTU):
            continue
        path = str(tmp_path / name)
        with hexstruct.Mesh.create(xyz, hexes) as mesh:
            mesh.write(path, point_data={"global_id": ids}, cell_data={"material": labels, "weight": [0.5, 1.5]})
        with hexstruct.Mesh.read(path) as back:
            arrays = back.arrays()
            types = {back.array_info(k)[0]: back.array_type(k) for k in range(back.num_arrays)}
            assert types == {"global_id": hexstruct.DATA_INT64, "material": hexstruct.DATA_INT32,
                             "weight": hexstruct.DATA_FLOAT64}
            assert arrays["material"][1].dtype == np.int64 and arrays["material"][1].ravel().tolist() == [7, -3]
            assert (arrays["global_id"][1] == ids).all()
            assert arrays["weight"][1].dtype == np.float64


def test_int32_copies_are_int32():
    # Ward groups are int32_t in C; the buffer used to be int64, so half the values were garbage.
    groups = capi.ward_clustering(np.array([0.0, 0.1, 5.0, 5.1, 0.05]), 1, 2)
    assert groups.dtype == np.int32
    assert groups.tolist() == [0, 0, 1, 1, 0]


def test_every_call_on_a_handle_is_a_method():
    """The mechanical methods are generated (hexstruct_capi.MeshCalls, ...): every function
    hxs_<subject>_* taking that handle first is a method or property of the class."""
    classes = {"mesh": hexstruct.Mesh, "structure": hexstruct.Structure, "surface": hexstruct.Surface}
    for fname in capi.PROTOTYPES:
        for subject, cls in classes.items():
            if fname.startswith("hxs_%s_" % subject) and not fname.endswith("_destroy"):
                name = fname[len("hxs_%s_" % subject):]
                for prefix in ("copy_", "get_"):
                    name = name[len(prefix):] if name.startswith(prefix) else name
                if fname in ("hxs_mesh_create", "hxs_mesh_create_from", "hxs_mesh_read", "hxs_mesh_arrays_init",
                             "hxs_surface_read", "hxs_structure_extract") or fname.endswith("_init"):
                    continue  # constructors: class methods or functions, no handle yet
                assert hasattr(cls, name), "%s.%s (%s)" % (cls.__name__, name, fname)
    with hexstruct.Mesh.create(*grid(2, 1, 1)) as mesh:
        labelled = mesh.with_blocks_from_labels(np.array([0, 1]), 1, "part_")
        assert isinstance(labelled, hexstruct.Mesh) and labelled.num_sets(hexstruct.SET_ELEMENT_BLOCK) == 2
        labelled.close()


@pytest.mark.skipif(not hexstruct.has_feature(hexstruct.FEATURE_SURFACES), reason="built without OpenMesh")
def test_surfaces():
    with hexstruct.Surface.read(os.path.join(DATA, "cube.off")) as s:
        assert s.num_vertices == 8 and s.num_triangles == 12
        assert s.vertices().shape == (8, 3) and s.triangles().shape == (12, 3)
        assert s.triangles().max() == 7


def test_structure_summary_and_split_copies():
    xyz, hexes = grid(2, 2, 2)
    with hexstruct.Mesh.create(xyz, hexes) as mesh, mesh.structure() as s:
        summary = capi.structure_get_summary(s._handle)
        assert (summary.num_hexes, summary.num_components, summary.max_singular_valence) == (8, 1, 1)
        assert s.singular_edge_values().shape == (12, 3) and s.singular_edge_nodes().shape == (12, 2)
        assert s.edge_nodes().shape == (12, 2) and s.edge_boundary().tolist() == [1] * 12
        assert s.patch_nodes().shape == (6, 4) and s.patch_components()[:, 1].tolist() == [-1] * 6

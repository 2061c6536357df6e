# SPDX-License-Identifier: BSD-3-Clause
"""Python binding of hexstruct over its C ABI (ctypes and NumPy; no compilation needed).

The shared library is found through $HEXSTRUCT_LIBRARY, else next to this file (or in
../../ from an installed site directory), else by the system loader ("libhexstruct.so.0").
Ids are 0-based as in C; arrays go in and come out as NumPy arrays ((n, width) for rows of
several values). Failures raise HexstructError carrying the status code and the library's
message. Every C function is also available, one to one, in hexstruct_capi (generated from
the API description), and so is every call on a handle as a method of MeshCalls,
StructureCalls, ... (generated too); the classes here derive from those and add only what is
not one C call: options from keywords, reports as dicts, ragged lists, typed arrays.

    import hexstruct
    mesh = hexstruct.Mesh.read("part.vtk")
    print(mesh.num_hexes, mesh.validate()["valid"])
    with mesh.structure() as s:
        print(s.num_components, s.singular_edges_by_valence())
"""
import ctypes

import numpy as np

import hexstruct_capi as capi
from hexstruct_capi import HexstructError  # noqa: F401  (part of this module's interface)

STATUS_NAMES = capi.STATUS_NAMES
PROBLEMS = ["degenerate_hexes", "inverted_hexes", "duplicate_hexes", "duplicate_vertices",
            "unreferenced_vertices", "non_manifold_quads", "non_manifold_edges",
            "non_manifold_vertices", "open_boundary_edges", "inconsistent_quads"]

# Every constant by name without the HXS_ prefix: OK, ERROR_FORMAT, METRIC_SCALED_JACOBIAN,
# STATISTIC_COUNT, FORMAT_VTU, PROBLEM_INVERTED_HEX, MEMBER_COMPONENTS, CONFIGURATION_TANGLED...
for _name in dir(capi):
    if _name.startswith("HXS_") and isinstance(getattr(capi, _name), int):
        globals()[_name[4:]] = getattr(capi, _name)
METRICS = {n[len("HXS_METRIC_"):].lower(): v for n, v in capi.ENUMS["hxs_metric"].items() if not n.endswith("_COUNT")}
# NumPy integer types written as integer arrays; everything else as doubles.
_DATA_TYPES = {np.int8: (capi.HXS_DATA_INT32, np.int32), np.int16: (capi.HXS_DATA_INT32, np.int32),
               np.int32: (capi.HXS_DATA_INT32, np.int32), np.uint8: (capi.HXS_DATA_INT32, np.int32),
               np.uint16: (capi.HXS_DATA_INT32, np.int32), np.int64: (capi.HXS_DATA_INT64, np.int64),
               np.uint32: (capi.HXS_DATA_INT64, np.int64)}


def version():
    """The library's version string."""
    return capi.version_string()


def _progress_options(cls, progress, fields=None):
    """An options struct with a progress(fraction, stage) -> bool (True cancels) callback; the
    ctypes callback object is kept on the struct so it lives as long as the call."""
    o = cls()
    getattr(capi, cls.__name__[4:] + "_init")(o)
    for k, v in (fields or {}).items():
        setattr(o, k, v)
    if progress is not None:
        def call(fraction, stage, _user_data):
            return 1 if progress(fraction, stage.decode() if stage else "") else 0
        o._callback = capi.hxs_progress_fn(call)
        o.progress = o._callback
    return o


def _struct_dict(s, skip=("struct_size",)):
    out = {}
    for name, _ in s._fields_:
        if name in skip:
            continue
        v = getattr(s, name)
        if isinstance(v, bytes):
            v = v.decode()
        elif isinstance(v, ctypes.Array):
            v = list(v)
        out[name] = v
    return out


def metric_info(metric):
    """What is known about a metric (METRIC_* id or name such as "scaled_jacobian") as a dict."""
    metric = METRICS[metric] if isinstance(metric, str) else metric
    return _struct_dict(capi.metric_get_info(metric))


def statistic_info(statistic):
    """What is known about statistic 0..STATISTIC_COUNT-1 as a dict (key, title, metric, ...)."""
    return _struct_dict(capi.statistic_get_info(statistic))


def statistic_keys():
    """The 38 statistics' JSON keys, in order."""
    return [statistic_info(k)["key"] for k in range(capi.HXS_STATISTIC_COUNT)]


def hex_metrics(corners, reference_volume=1.0):
    """All 19 metrics of one hex given by its 8 corners ((8, 3) or 24 values), indexed by METRIC_*."""
    return capi.quality_hex_metrics(np.asarray(corners, dtype=np.float64).reshape(24), reference_volume)


def has_feature(feature):
    """Whether an optional part (FEATURE_VTU, FEATURE_SURFACES) is compiled in."""
    return bool(capi.has_feature(feature))


class Mesh(capi.MeshCalls):
    """An immutable hex mesh (vertex coordinates, hexes in VTK_HEXAHEDRON order)."""

    @classmethod
    def create(cls, coordinates, hexes):
        """coordinates: (n, 3) or flat xyz; hexes: (m, 8) or flat, 0-based vertex ids."""
        return cls(capi.mesh_create(coordinates, hexes))

    @classmethod
    def read(cls, path, format=None, accept_hex_as_cell_type_10=False, keep_arrays=True):
        """Read a mesh; format FORMAT_* (default: detected), see hxs_read_options."""
        options = {"accept_hex_as_cell_type_10": int(accept_hex_as_cell_type_10), "keep_arrays": int(keep_arrays)}
        if format is not None:
            options["format"] = format
        return cls(capi.mesh_read(path, options))

    def write(self, path, format=None, binary=False, point_data=None, cell_data=None):
        """Write the mesh; point_data/cell_data map names to arrays of one entry (row) per
        vertex/hex (legacy .vtk and .vtu; Exodus as variables). Integer NumPy arrays are
        written as integers (int32 or int64), others as doubles."""
        arrays, keep = [], []
        for on_cells, data in ((0, point_data or {}), (1, cell_data or {})):
            for name, values in data.items():
                a = np.asarray(values)
                kind, dtype = _DATA_TYPES.get(a.dtype.type, (capi.HXS_DATA_FLOAT64, np.float64))
                a = np.ascontiguousarray(a, dtype=dtype)
                entries = a.shape[0] if a.ndim else 1
                keep.append((name.encode(), a))
                d = capi.hxs_data_array(name=keep[-1][0], on_cells=on_cells, num_entries=entries, type=kind,
                                        components=a.size // entries if entries else 1)
                field = {capi.HXS_DATA_INT32: "int32_values", capi.HXS_DATA_INT64: "int64_values"}.get(kind, "values")
                setattr(d, field, a.ctypes.data)
                arrays.append(d)
        options = capi.hxs_write_options()
        capi.write_options_init(options)
        options.binary = int(binary)
        if format is not None:
            options.format = format
        table = (capi.hxs_data_array * len(arrays))(*arrays)
        if arrays:
            options.arrays = ctypes.cast(table, ctypes.POINTER(capi.hxs_data_array))
            options.num_arrays = len(arrays)
        capi.mesh_write(self._handle, path, options)

    def arrays(self):
        """The data arrays read with the mesh: {name: (on_cells, (entries, components) array)};
        integer arrays (VTK integer types, MEDIT refs) come back as int64 arrays."""
        out = {}
        for k in range(self.num_arrays):
            name, on_cells, components = self.array_info(k)
            values = self.array_int64(k) if self.array_type(k) != capi.HXS_DATA_FLOAT64 else self.array(k)
            out[name] = (bool(on_cells), values.reshape(-1, components))
        return out

    def quality(self, threads=0, progress=None, reference_volume=None):
        """The 38 statistics of Table 3.1 by JSON key ("min_scaled_jacobian", ...), plus "hexes"."""
        report = self.quality_report(threads, progress, reference_volume)
        out = dict(zip(statistic_keys(), report.statistics[:capi.HXS_STATISTIC_COUNT]))
        out["hexes"] = report.num_hexes
        return out

    def quality_report(self, threads=0, progress=None, reference_volume=None):
        """The hxs_quality_report struct (min/max/mean/min_hex/... per METRIC_*, statistics)."""
        return capi.quality_evaluate(self._handle, self._quality_options(threads, progress, reference_volume))

    def quality_per_hex(self, metric, threads=0, progress=None, reference_volume=None):
        """One metric (METRIC_* id or name) for every hex: a (num_hexes,) array."""
        metric = METRICS[metric] if isinstance(metric, str) else metric
        return capi.quality_copy_per_hex(self._handle, metric,
                                         self._quality_options(threads, progress, reference_volume))

    def quality_per_hex_all(self, threads=0, progress=None, reference_volume=None):
        """All metrics of every hex: a (METRIC_COUNT, num_hexes) array indexed [metric, hex]."""
        values = capi.quality_copy_per_hex_all(self._handle, self._quality_options(threads, progress, reference_volume))
        return values.reshape(capi.HXS_METRIC_COUNT, -1)

    @staticmethod
    def _quality_options(threads, progress, reference_volume):
        fields = {"threads": threads}
        if reference_volume is not None:
            fields.update(use_reference_volume=1, reference_volume=reference_volume)
        return _progress_options(capi.hxs_quality_options, progress, fields)

    def optimize(self, progress=None, **options):
        """Untangle and improve (hxs_optimize): a new Mesh and the report as a dict. Keyword
        options are hxs_optimize_options fields (boundary=BOUNDARY_FIXED, feature_angle_degrees,
        max_iterations, time_limit_seconds, threads, accept_inverted)."""
        handle, report = capi.optimize(self._handle, _progress_options(capi.hxs_optimize_options, progress, options))
        return Mesh(handle), _struct_dict(report)

    def remesh(self, target_hexes=0, progress=None, **options):
        """Re-sample at about target_hexes hexes keeping the base-complex (hxs_remesh): a new Mesh
        and the report as a dict; other keyword options are hxs_remesh_options fields."""
        options["target_hexes"] = target_hexes
        handle, report = capi.remesh(self._handle, _progress_options(capi.hxs_remesh_options, progress, options))
        return Mesh(handle), _struct_dict(report)

    def align(self, max_corrections=-1, target_hexes=0, progress=None, **options):
        """Align misaligned singularities (hxs_align): fewer base-complex components, the same
        singularity graph, re-parameterised to about target_hexes hexes (0: the input's count)
        and optimised. A new Mesh and the report as a dict; other keyword options are
        hxs_align_options fields (seed, optimize, boundary, max_iterations, threads, ...)."""
        options.update(max_corrections=max_corrections, target_hexes=target_hexes)
        handle, report = capi.align(self._handle, _progress_options(capi.hxs_align_options, progress, options))
        return Mesh(handle), _struct_dict(report)

    def simplify(self, progress=None, **options):
        """Simplify the base-complex by collapsing sheets and chords (hxs_simplify): a new Mesh and
        the report as a dict, its optimised candidates as a list under "candidates". Keyword
        options are hxs_simplify_options fields (min_scaled_jacobian, max_boundary_distance,
        target_components, target_ratio, max_valence, target_hexes, features, ...). Raises
        HexstructError (NOT_CONVERGED) when no candidate passes the test."""
        handle, report = capi.simplify(self._handle, _progress_options(capi.hxs_simplify_options, progress, options))
        out = {k: v for k, v in _struct_dict(report).items() if not k.startswith("candidate_")}
        n = report.num_candidates
        out["candidates"] = [{"index": report.candidate_index[k], "components": report.candidate_components[k],
                              "min_scaled_jacobian": report.candidate_min_scaled_jacobian[k],
                              "hausdorff_relative": report.candidate_hausdorff_relative[k],
                              "inverted": report.candidate_inverted[k], "passed": bool(report.candidate_passed[k])}
                             for k in range(n)]
        return Mesh(handle), out

    def structure(self, progress=None):
        """Extract the structure (Structure); progress(fraction, stage) returning True cancels."""
        return Structure.extract(self, progress)

    def validate(self):
        """The validation report as a dict; problems maps each kind to its ids (arrays)."""
        report = capi.mesh_validate(self._handle)
        out = _struct_dict(report, skip=("struct_size", "num_problems"))
        out["valid"] = bool(report.valid)
        out["topology_checked"] = bool(report.topology_checked)
        out["problems"] = {name: capi.mesh_copy_problems(self._handle, kind)
                           for kind, name in enumerate(PROBLEMS) if report.num_problems[kind]}
        return out


class Surface(capi.SurfaceCalls):
    """A triangle surface read from OFF, OBJ, STL or PLY (the input of generation)."""

    @classmethod
    def read(cls, path):
        return cls(capi.surface_read(path))


def _ragged(offsets, values):
    return [values[offsets[k]:offsets[k + 1]] for k in range(len(offsets) - 1)]


class Structure(capi.StructureCalls):
    """The global structure of a mesh (hxs_structure_t): singularity graph, base-complex
    (nodes, edges, patches, components as structured blocks), sheets and chords.

    Ids are 0-based and HXS_ID_INVALID stays -1, as in C. Immutable; owns its data and
    outlives the mesh (only the write methods need the mesh again)."""

    @classmethod
    def extract(cls, mesh, progress=None):
        """progress(fraction, stage) may return True to cancel (HexstructError, status 12)."""
        return cls(capi.structure_extract(mesh._handle, _progress_options(capi.hxs_structure_options, progress)))

    def singular_edges_by_valence(self):
        """{valence: number of singular edges}, valences ascending."""
        s = capi.structure_get_summary(self._handle)
        counts = {v: self.num_singular_edges_of_valence(v) for v in range(1, s.max_singular_valence + 1)}
        return {v: n for v, n in counts.items() if n}

    def singular_edge_chains(self):
        """The mesh vertices of each singular edge (closed ones repeat their first vertex)."""
        return _ragged(self.singular_edge_offsets(), self.singular_edge_vertices())

    def edge_chains(self):
        """The mesh vertices of each base-complex edge, from its start to its end node."""
        return _ragged(self.edge_offsets(), self.edge_vertices())

    def summary(self):
        """The counts under the keys of `hexstruct structure --json` (without file and hexes),
        from hxs_structure_get_summary (whose struct StructureCalls.summary returns)."""
        s = capi.structure_get_summary(self._handle)
        out = {"components": s.num_components, "patches": s.num_patches, "edges": s.num_edges,
               "nodes": s.num_nodes, "singular_edges": s.num_singular_edges,
               "singular_nodes": s.num_singular_nodes,
               "singular_edges_by_valence": {str(v): n for v, n in self.singular_edges_by_valence().items()},
               "closed_singular_edges": s.num_closed_singular_edges, "sheets": s.num_sheets, "chords": s.num_chords}
        for name in ("sheets", "chords"):
            for kind in ("closed", "regular", "tangled"):
                out["%s_%s" % (kind, name)] = getattr(s, "num_%s_%s" % (kind, name))
        out["degenerate_components"] = s.num_degenerate_components
        out["problems"] = self.problems()
        return out


# Calls that return a new handle return an object of these classes.
capi.HANDLE_CLASSES.update(mesh=Mesh, structure=Structure, surface=Surface)

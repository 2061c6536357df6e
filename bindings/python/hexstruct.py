# SPDX-License-Identifier: BSD-3-Clause
"""Python binding of hexstruct over its C ABI (ctypes and NumPy; no compilation needed).

The shared library is found through $HEXSTRUCT_LIBRARY, else next to this file (or in
../../ from an installed site directory), else by the system loader ("libhexstruct.so.0").
Ids are 0-based as in C; arrays go in and come out as NumPy arrays ((n, width) for rows of
several values). Failures raise HexstructError carrying the status code and the library's
message. Every C function is also available, one to one, in hexstruct_capi (generated from
the API description); this module adds classes that own their handles.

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


class _Handle:
    """Owns one library handle: closed explicitly, by `with`, or when collected."""

    _subject = None  # "mesh", "structure", "surface": names hxs_<subject>_destroy and _num_*

    def __init__(self, handle):
        self._handle = handle

    def close(self):
        if self._handle:
            getattr(capi, "%s_destroy" % self._subject)(self._handle)
            self._handle = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _count(self, name):
        return getattr(capi, "%s_num_%s" % (self._subject, name))(self._handle)


class Mesh(_Handle):
    """An immutable hex mesh (vertex coordinates, hexes in VTK_HEXAHEDRON order)."""

    _subject = "mesh"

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
        vertex/hex (legacy .vtk and .vtu only)."""
        arrays, keep = [], []
        for on_cells, data in ((0, point_data or {}), (1, cell_data or {})):
            for name, values in data.items():
                a = np.ascontiguousarray(values, dtype=np.float64)
                entries = a.shape[0] if a.ndim else 1
                components = a.size // entries if entries else 1
                keep.append((name.encode(), a))
                arrays.append(capi.hxs_data_array(keep[-1][0], on_cells, components, entries,
                                                  a.ctypes.data))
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

    num_vertices = property(lambda self: self._count("vertices"))
    num_hexes = property(lambda self: self._count("hexes"))
    num_edges = property(lambda self: self._count("edges"))
    num_quads = property(lambda self: self._count("quads"))
    num_boundary_quads = property(lambda self: self._count("boundary_quads"))

    def vertices(self):
        """(num_vertices, 3) coordinates."""
        return capi.mesh_copy_vertices(self._handle)

    def hexes(self):
        """(num_hexes, 8) vertex ids, VTK_HEXAHEDRON order."""
        return capi.mesh_copy_hexes(self._handle)

    def boundary_quads(self):
        """(num_boundary_quads, 4) vertex ids, counter-clockwise seen from outside."""
        return capi.mesh_copy_boundary_quads(self._handle)

    def bounding_box(self):
        """[xmin, ymin, zmin, xmax, ymax, zmax]."""
        return capi.mesh_get_bounding_box(self._handle)

    def read_notes(self):
        """What the reader noted about the file, one note per line."""
        return capi.mesh_copy_read_notes(self._handle)

    def arrays(self):
        """The data arrays read with the mesh: {name: (on_cells, (entries, components) array)}."""
        out = {}
        for k in range(capi.mesh_num_arrays(self._handle)):
            name, on_cells, components = capi.mesh_get_array_info(self._handle, k)
            out[name] = (bool(on_cells), capi.mesh_copy_array(self._handle, k).reshape(-1, components))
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


class Surface(_Handle):
    """A triangle surface read from OFF, OBJ, STL or PLY (the input of generation)."""

    _subject = "surface"

    @classmethod
    def read(cls, path):
        return cls(capi.surface_read(path))

    num_vertices = property(lambda self: self._count("vertices"))
    num_triangles = property(lambda self: self._count("triangles"))

    def vertices(self):
        """(num_vertices, 3) coordinates."""
        return capi.surface_copy_vertices(self._handle)

    def triangles(self):
        """(num_triangles, 3) vertex ids."""
        return capi.surface_copy_triangles(self._handle)


def _ragged(offsets, values):
    return [values[offsets[k]:offsets[k + 1]] for k in range(len(offsets) - 1)]


class Structure(_Handle):
    """The global structure of a mesh (hxs_structure_t): singularity graph, base-complex
    (nodes, edges, patches, components as structured blocks), sheets and chords.

    Ids are 0-based and HXS_ID_INVALID stays -1, as in C. Immutable; owns its data and
    outlives the mesh (only the write methods need the mesh again)."""

    _subject = "structure"

    @classmethod
    def extract(cls, mesh, progress=None):
        """progress(fraction, stage) may return True to cancel (HexstructError, status 12)."""
        return cls(capi.structure_extract(mesh._handle, _progress_options(capi.hxs_structure_options, progress)))

    def _copy(self, name, *args):
        return getattr(capi, "structure_copy_" + name)(self._handle, *args)

    num_singular_edges = property(lambda self: self._count("singular_edges"))
    num_singular_nodes = property(lambda self: self._count("singular_nodes"))
    num_nodes = property(lambda self: self._count("nodes"))
    num_edges = property(lambda self: self._count("edges"))
    num_patches = property(lambda self: self._count("patches"))
    num_components = property(lambda self: self._count("components"))
    num_sheets = property(lambda self: self._count("sheets"))
    num_chords = property(lambda self: self._count("chords"))
    num_degenerate_components = property(lambda self: self._count("degenerate_components"))

    def num_singular_edges_of_valence(self, valence):
        return capi.structure_num_singular_edges_of_valence(self._handle, valence)

    def singular_edge_values(self):
        """(num_singular_edges, 3): valence, boundary (0/1), closed (0/1)."""
        return self._copy("singular_edge_values")

    def singular_edge_nodes(self):
        """(num_singular_edges, 2): start and end singular node (-1 for a loop without node)."""
        return self._copy("singular_edge_nodes")

    def singular_edges_by_valence(self):
        """{valence: number of singular edges}, valences ascending."""
        s = capi.structure_get_summary(self._handle)
        counts = {v: self.num_singular_edges_of_valence(v) for v in range(1, s.max_singular_valence + 1)}
        return {v: n for v, n in counts.items() if n}

    def singular_edge_chains(self):
        """The mesh vertices of each singular edge (closed ones repeat their first vertex)."""
        return _ragged(self._copy("singular_edge_offsets"), self._copy("singular_edge_vertices"))

    def singular_nodes(self):
        """The mesh vertex of each singular node."""
        return self._copy("singular_nodes")

    def nodes(self):
        """The mesh vertex of each base-complex node."""
        return self._copy("nodes")

    def edge_nodes(self):
        """(num_edges, 2): start and end node of each base-complex edge."""
        return self._copy("edge_nodes")

    def edge_singular_edges(self):
        """The singular edge each base-complex edge lies on, -1 if regular."""
        return self._copy("edge_singular_edges")

    def edge_boundary(self):
        """1 for base-complex edges on the boundary, else 0."""
        return self._copy("edge_boundary")

    def edge_chains(self):
        """The mesh vertices of each base-complex edge, from its start to its end node."""
        return _ragged(self._copy("edge_offsets"), self._copy("edge_vertices"))

    def patch_nodes(self):
        """(num_patches, 4) corner nodes in cyclic order (-1 for a degenerate patch)."""
        return self._copy("patch_nodes")

    def patch_components(self):
        """(num_patches, 2) components; the second is -1 on the boundary."""
        return self._copy("patch_components")

    def hex_components(self):
        """The component of every hex."""
        return self._copy("hex_components")

    def hex_ijk(self):
        """(num_hexes, 3): (i, j, k) of every hex inside its block; -1 in degenerate components."""
        return self._copy("hex_ijk")

    def component_dims(self):
        """(num_components, 3): (ni, nj, nk); 0 for a degenerate component."""
        return self._copy("component_dims")

    def component_corners(self):
        """(num_components, 8) corner mesh vertices in VTK_HEXAHEDRON order (-1 if degenerate)."""
        return self._copy("component_corners")

    def degenerate_components(self):
        return self._copy("degenerate_components")

    def problems(self):
        """Why components or patches are degenerate, one line each; "" if none."""
        return self._copy("problems")

    def sheets(self):
        """(num_sheets, 2): closed, configuration bits."""
        return self._copy("sheets")

    def chords(self):
        """(num_chords, 2): closed, configuration bits."""
        return self._copy("chords")

    def sheet_members(self, sheet, kind):
        """One part (MEMBER_*) of a sheet, ids ascending."""
        return self._copy("sheet_members", sheet, kind)

    def chord_members(self, chord, kind):
        """One part (MEMBER_*) of a chord, ids ascending."""
        return self._copy("chord_members", chord, kind)

    def edge_sheets(self):
        """The sheet of every base-complex edge."""
        return self._copy("edge_sheets")

    def patch_chords(self):
        """The chord of every patch."""
        return self._copy("patch_chords")

    def write_singular_edges(self, mesh, path):
        """Legacy VTK polylines of the singular edges; mesh is the one extracted from."""
        capi.structure_write_singular_edges(self._handle, mesh._handle, path)

    def write_wireframe(self, mesh, path):
        """Legacy VTK polylines of the base-complex edges."""
        capi.structure_write_wireframe(self._handle, mesh._handle, path)

    def summary(self):
        """The counts under the keys of `hexstruct structure --json` (without file and hexes),
        from hxs_structure_get_summary."""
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

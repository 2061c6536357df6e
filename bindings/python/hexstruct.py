# SPDX-License-Identifier: BSD-3-Clause
"""Python binding of hexstruct over its C ABI (ctypes; no compilation needed).

The shared library is found through $HEXSTRUCT_LIBRARY, else next to this file, else by
the system loader ("libhexstruct.so.0"). Ids are 0-based as in C. Failures raise
HexstructError carrying the status code and the library's message.

    import hexstruct
    mesh = hexstruct.Mesh.read("part.vtk")
    print(mesh.num_hexes, mesh.validate()["valid"])
    with mesh.structure() as s:
        print(s.num_components, s.singular_edges_by_valence())
"""
import ctypes
import os

import hexstruct_capi as capi
from hexstruct_capi import HexstructError  # noqa: F401  (part of this module's interface)

_id = ctypes.c_int64
_P = ctypes.c_void_p
_lib = capi.library()
_STATISTICS = capi.HXS_STATISTIC_COUNT
_ValidationReport = capi.hxs_validation_report
_StatisticInfo = capi.hxs_statistic_info
_QualityReport = capi.hxs_quality_report
_StructureOptions = capi.hxs_structure_options
_ProgressFn = capi.hxs_progress_fn

STATUS_NAMES = capi.STATUS_NAMES
PROBLEMS = ["degenerate_hexes", "inverted_hexes", "duplicate_hexes", "duplicate_vertices",
            "unreferenced_vertices", "non_manifold_quads", "non_manifold_edges",
            "non_manifold_vertices", "open_boundary_edges", "inconsistent_quads"]

# Parts of a sheet or chord (hxs_member) and configuration bits (hxs_configuration), by name
# without the HXS_ prefix (MEMBER_COMPONENTS, CONFIGURATION_TANGLED, ...); likewise statuses,
# metrics, formats, problems and features.
for _name in dir(capi):
    if _name.startswith("HXS_") and isinstance(getattr(capi, _name), int):
        globals()[_name[4:]] = getattr(capi, _name)


def _check(status):
    if status != 0:
        raise HexstructError(status, _lib.hxs_last_error().decode("utf-8", "replace"))


def version():
    """The library's version string."""
    return _lib.hxs_version_string().decode()


def _copy(function, handle, ctype):
    required = _id(0)
    _check(function(handle, None, 0, ctypes.byref(required)))
    buffer = (ctype * required.value)()
    _check(function(handle, buffer, required.value, ctypes.byref(required)))
    return list(buffer)


def _statistic_keys():
    keys = []
    for k in range(_STATISTICS):
        info = _StatisticInfo()
        _lib.hxs_statistic_info_init(ctypes.byref(info))
        _check(_lib.hxs_statistic_get_info(k, ctypes.byref(info)))
        keys.append(info.key.decode())
    return keys


class _Handle:
    """Owns one library handle: closed explicitly, by `with`, or when collected."""

    _subject = None  # "mesh" or "structure": names hxs_<subject>_destroy and _num_*

    def __init__(self, handle):
        self._handle = handle

    def close(self):
        if self._handle:
            getattr(_lib, "hxs_%s_destroy" % self._subject)(self._handle)
            self._handle = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _count(self, name):
        n = _id(0)
        _check(getattr(_lib, "hxs_%s_num_%s" % (self._subject, name))(self._handle, ctypes.byref(n)))
        return n.value


class Mesh(_Handle):
    """An immutable hex mesh (vertex coordinates, hexes in VTK_HEXAHEDRON order)."""

    _subject = "mesh"

    @classmethod
    def create(cls, coordinates, hexes):
        """coordinates: flat xyz list (3 per vertex); hexes: flat list (8 ids per hex, 0-based)."""
        if len(coordinates) % 3 or len(hexes) % 8:
            raise ValueError("coordinates must be 3 per vertex and hexes 8 per hex")
        xyz = (ctypes.c_double * len(coordinates))(*coordinates)
        ids = (_id * len(hexes))(*hexes)
        handle = _P()
        _check(_lib.hxs_mesh_create(xyz, len(coordinates) // 3, ids, len(hexes) // 8, ctypes.byref(handle)))
        return cls(handle)

    @classmethod
    def read(cls, path):
        handle = _P()
        _check(_lib.hxs_mesh_read(os.fsencode(path), ctypes.byref(handle)))
        return cls(handle)

    def write(self, path):
        _check(_lib.hxs_mesh_write(self._handle, os.fsencode(path), None))

    @property
    def num_vertices(self):
        return self._count("vertices")

    @property
    def num_hexes(self):
        return self._count("hexes")

    @property
    def num_edges(self):
        return self._count("edges")

    @property
    def num_quads(self):
        return self._count("quads")

    @property
    def num_boundary_quads(self):
        return self._count("boundary_quads")

    def vertices(self):
        """Flat list of 3*num_vertices coordinates."""
        return _copy(_lib.hxs_mesh_copy_vertices, self._handle, ctypes.c_double)

    def hexes(self):
        """Flat list of 8*num_hexes vertex ids."""
        return _copy(_lib.hxs_mesh_copy_hexes, self._handle, _id)

    def boundary_quads(self):
        return _copy(_lib.hxs_mesh_copy_boundary_quads, self._handle, _id)

    def bounding_box(self):
        box = (ctypes.c_double * 6)()
        _check(_lib.hxs_mesh_get_bounding_box(self._handle, box))
        return list(box)

    def quality(self):
        """The 38 statistics of Table 3.1 by JSON key ("min_scaled_jacobian", ...), plus "hexes"."""
        report = _QualityReport()
        _lib.hxs_quality_report_init(ctypes.byref(report))
        _check(_lib.hxs_quality_evaluate(self._handle, ctypes.byref(report)))
        out = dict(zip(_statistic_keys(), report.statistics))
        out["hexes"] = report.num_hexes
        return out

    def quality_per_hex(self, metric):
        """One metric (0..18, as HXS_METRIC_*) for every hex."""
        function = lambda h, b, c, r: _lib.hxs_quality_per_hex(h, metric, b, c, r)  # noqa: E731
        return _copy(function, self._handle, ctypes.c_double)

    def structure(self, progress=None):
        """Extract the structure (Structure); progress(fraction, stage) returning True cancels."""
        return Structure.extract(self, progress)

    def validate(self):
        """The validation report as a dict; problems maps each kind to its ids."""
        report = _ValidationReport()
        _lib.hxs_validation_report_init(ctypes.byref(report))
        _check(_lib.hxs_mesh_validate(self._handle, ctypes.byref(report)))
        out = {name: getattr(report, name) for name, _ in _ValidationReport._fields_
               if name not in ("struct_size", "num_problems")}
        out["valid"] = bool(report.valid)
        out["topology_checked"] = bool(report.topology_checked)
        problems = {}
        for kind, name in enumerate(PROBLEMS):
            if report.num_problems[kind]:
                problems[name] = _copy(lambda h, b, c, r, k=kind: _lib.hxs_mesh_copy_problems(h, k, b, c, r),
                                       self._handle, _id)
        out["problems"] = problems
        return out


def _grouped(flat, width):
    return [tuple(flat[i:i + width]) for i in range(0, len(flat), width)]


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
        options = _StructureOptions()
        _lib.hxs_structure_options_init(ctypes.byref(options))
        if progress is not None:
            def call(fraction, stage, _user_data):
                return 1 if progress(fraction, stage.decode() if stage else "") else 0
            options.progress = _ProgressFn(call)  # kept alive by `options` until the call returns
        handle = _P()
        _check(_lib.hxs_structure_extract_with(mesh._handle, ctypes.byref(options), ctypes.byref(handle)))
        return cls(handle)

    def _copy(self, name):
        return _copy(getattr(_lib, "hxs_structure_copy_" + name), self._handle, _id)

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
        n = _id(0)
        _check(_lib.hxs_structure_num_singular_edges_of_valence(self._handle, valence, ctypes.byref(n)))
        return n.value

    def singular_edges(self):
        """(valence, boundary, closed, start node, end node) per singular edge."""
        return _grouped(self._copy("singular_edges"), 5)

    def singular_edges_by_valence(self):
        """{valence: number of singular edges}, valences ascending."""
        counts = {}
        for edge in self.singular_edges():
            counts[edge[0]] = counts.get(edge[0], 0) + 1
        return dict(sorted(counts.items()))

    def singular_edge_chains(self):
        """The mesh vertices of each singular edge (closed ones repeat their first vertex)."""
        return _ragged(self._copy("singular_edge_offsets"), self._copy("singular_edge_vertices"))

    def singular_nodes(self):
        """The mesh vertex of each singular node."""
        return self._copy("singular_nodes")

    def nodes(self):
        """The mesh vertex of each base-complex node."""
        return self._copy("nodes")

    def edges(self):
        """(start node, end node, singular edge or -1, boundary) per base-complex edge."""
        return _grouped(self._copy("edges"), 4)

    def edge_chains(self):
        """The mesh vertices of each base-complex edge, from its start to its end node."""
        return _ragged(self._copy("edge_offsets"), self._copy("edge_vertices"))

    def patches(self):
        """(4 corner nodes in cyclic order or -1, 2 components, the second -1 on the boundary)."""
        return [(p[:4], p[4:]) for p in _grouped(self._copy("patches"), 6)]

    def hex_components(self):
        """The component of every hex."""
        return self._copy("hex_components")

    def hex_ijk(self):
        """(i, j, k) of every hex inside its block; (-1, -1, -1) in degenerate components."""
        return _grouped(self._copy("hex_ijk"), 3)

    def component_dims(self):
        """(ni, nj, nk) per component; (0, 0, 0) if degenerate."""
        return _grouped(self._copy("component_dims"), 3)

    def component_corners(self):
        """8 corner mesh vertices per component in VTK_HEXAHEDRON order (-1 if degenerate)."""
        return _grouped(self._copy("component_corners"), 8)

    def degenerate_components(self):
        return self._copy("degenerate_components")

    def problems(self):
        """Why components or patches are degenerate, one line each; "" if none."""
        size = ctypes.c_size_t(0)
        _check(_lib.hxs_structure_get_problems(self._handle, None, 0, ctypes.byref(size)))
        buffer = ctypes.create_string_buffer(size.value)
        _check(_lib.hxs_structure_get_problems(self._handle, buffer, size.value, ctypes.byref(size)))
        return buffer.value.decode("utf-8", "replace")

    def sheets(self):
        """(closed, configuration bits) per sheet."""
        return _grouped(self._copy("sheets"), 2)

    def chords(self):
        """(closed, configuration bits) per chord."""
        return _grouped(self._copy("chords"), 2)

    def sheet_members(self, sheet, kind):
        """One part (MEMBER_*) of a sheet, ids ascending."""
        return _copy(lambda h, b, c, r: _lib.hxs_structure_copy_sheet_members(h, sheet, kind, b, c, r),
                     self._handle, _id)

    def chord_members(self, chord, kind):
        """One part (MEMBER_*) of a chord, ids ascending."""
        return _copy(lambda h, b, c, r: _lib.hxs_structure_copy_chord_members(h, chord, kind, b, c, r),
                     self._handle, _id)

    def edge_sheets(self):
        """The sheet of every base-complex edge."""
        return self._copy("edge_sheets")

    def patch_chords(self):
        """The chord of every patch."""
        return self._copy("patch_chords")

    def write_singular_edges(self, mesh, path):
        """Legacy VTK polylines of the singular edges; mesh is the one extracted from."""
        _check(_lib.hxs_structure_write_singular_edges(self._handle, mesh._handle, os.fsencode(path)))

    def write_wireframe(self, mesh, path):
        """Legacy VTK polylines of the base-complex edges."""
        _check(_lib.hxs_structure_write_wireframe(self._handle, mesh._handle, os.fsencode(path)))

    def summary(self):
        """The counts under the keys of `hexstruct structure --json` (without file and hexes)."""
        singular = self.singular_edges()
        sheets, chords = self.sheets(), self.chords()
        out = {"components": self.num_components, "patches": self.num_patches, "edges": self.num_edges,
               "nodes": self.num_nodes, "singular_edges": self.num_singular_edges,
               "singular_nodes": self.num_singular_nodes,
               "singular_edges_by_valence": {str(v): n for v, n in self.singular_edges_by_valence().items()},
               "closed_singular_edges": sum(e[2] for e in singular),
               "sheets": len(sheets), "chords": len(chords)}
        for name, parts in (("sheets", sheets), ("chords", chords)):
            out["closed_" + name] = sum(closed for closed, _ in parts)
            out["regular_" + name] = sum(bits == CONFIGURATION_REGULAR for _, bits in parts)
            out["tangled_" + name] = sum(bool(bits & CONFIGURATION_TANGLED) for _, bits in parts)
        out["degenerate_components"] = self.num_degenerate_components
        out["problems"] = self.problems()
        return out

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

_id = ctypes.c_int64
_status = ctypes.c_int32

STATUS_NAMES = {}
PROBLEMS = ["degenerate_hexes", "inverted_hexes", "duplicate_hexes", "duplicate_vertices",
            "unreferenced_vertices", "non_manifold_quads", "non_manifold_edges",
            "non_manifold_vertices", "open_boundary_edges", "inconsistent_quads"]


class _ValidationReport(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_size_t), ("valid", ctypes.c_int32),
                ("topology_checked", ctypes.c_int32), ("num_problems", _id * 10),
                ("num_vertices", _id), ("num_edges", _id), ("num_quads", _id), ("num_hexes", _id),
                ("num_boundary_vertices", _id), ("num_boundary_edges", _id),
                ("num_boundary_quads", _id), ("euler_volume", _id), ("euler_boundary", _id),
                ("boundary_components", _id), ("genus", _id)]


class _StatisticInfo(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_size_t), ("key", ctypes.c_char_p), ("title", ctypes.c_char_p),
                ("metric", ctypes.c_int32), ("kind", ctypes.c_int32), ("trend", ctypes.c_int32)]


_METRICS = 19
_STATISTICS = 38


class _QualityReport(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_size_t), ("num_hexes", _id), ("reference_volume", ctypes.c_double),
                ("min", ctypes.c_double * _METRICS), ("max", ctypes.c_double * _METRICS),
                ("mean", ctypes.c_double * _METRICS), ("min_hex", _id * _METRICS), ("max_hex", _id * _METRICS),
                ("num_degenerate", _id * _METRICS), ("statistics", ctypes.c_double * _STATISTICS),
                ("statistic_hex", _id * _STATISTICS)]


_ProgressFn = ctypes.CFUNCTYPE(ctypes.c_int32, ctypes.c_double, ctypes.c_char_p, ctypes.c_void_p)


class _StructureOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_size_t), ("progress", _ProgressFn), ("user_data", ctypes.c_void_p)]


# Parts of a sheet or chord (hxs_member) and configuration bits (hxs_configuration).
MEMBER_COMPONENTS, MEMBER_MIDDLE_EDGES, MEMBER_SIDE_EDGES, MEMBER_MIDDLE_PATCHES = 0, 1, 2, 3
MEMBER_SIDE_PATCHES, MEMBER_NODES, MEMBER_TANGLED_COMPONENTS, MEMBER_TANGENT_NODES = 4, 5, 6, 7
MEMBER_TANGENT_EDGES, MEMBER_TANGENT_PATCHES = 8, 9
CONFIGURATION_REGULAR, CONFIGURATION_TANGENT_NODE, CONFIGURATION_TANGENT_EDGE = 0, 1, 2
CONFIGURATION_TANGENT_PATCH, CONFIGURATION_TANGLED, CONFIGURATION_DEGENERATE = 4, 8, 16


class HexstructError(RuntimeError):
    """A failed hexstruct call: .status is the hxs_status code, .message the library's text."""

    def __init__(self, status, message):
        self.status = status
        self.message = message
        super().__init__("%s: %s" % (_lib.hxs_status_string(status).decode(), message))


def _load():
    candidates = [os.environ.get("HEXSTRUCT_LIBRARY"),
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "libhexstruct.so.0"),
                  "libhexstruct.so.0"]
    errors = []
    for path in candidates:
        if not path:
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            errors.append(str(e))
    raise ImportError("cannot load libhexstruct: " + "; ".join(errors))


_lib = _load()
_P = ctypes.c_void_p
_signatures = {
    "hxs_version": (ctypes.c_int32, []),
    "hxs_version_string": (ctypes.c_char_p, []),
    "hxs_status_string": (ctypes.c_char_p, [_status]),
    "hxs_last_error": (ctypes.c_char_p, []),
    "hxs_mesh_create": (_status, [ctypes.POINTER(ctypes.c_double), _id, ctypes.POINTER(_id), _id,
                                  ctypes.POINTER(_P)]),
    "hxs_mesh_read": (_status, [ctypes.c_char_p, ctypes.POINTER(_P)]),
    "hxs_mesh_write": (_status, [_P, ctypes.c_char_p, _P]),
    "hxs_mesh_destroy": (None, [_P]),
    "hxs_mesh_num_vertices": (_status, [_P, ctypes.POINTER(_id)]),
    "hxs_mesh_num_hexes": (_status, [_P, ctypes.POINTER(_id)]),
    "hxs_mesh_num_edges": (_status, [_P, ctypes.POINTER(_id)]),
    "hxs_mesh_num_quads": (_status, [_P, ctypes.POINTER(_id)]),
    "hxs_mesh_num_boundary_quads": (_status, [_P, ctypes.POINTER(_id)]),
    "hxs_mesh_copy_vertices": (_status, [_P, ctypes.POINTER(ctypes.c_double), _id, ctypes.POINTER(_id)]),
    "hxs_mesh_copy_hexes": (_status, [_P, ctypes.POINTER(_id), _id, ctypes.POINTER(_id)]),
    "hxs_mesh_copy_boundary_quads": (_status, [_P, ctypes.POINTER(_id), _id, ctypes.POINTER(_id)]),
    "hxs_mesh_get_bounding_box": (_status, [_P, ctypes.POINTER(ctypes.c_double)]),
    "hxs_validation_report_init": (None, [ctypes.POINTER(_ValidationReport)]),
    "hxs_mesh_validate": (_status, [_P, ctypes.POINTER(_ValidationReport)]),
    "hxs_mesh_copy_problems": (_status, [_P, ctypes.c_int32, ctypes.POINTER(_id), _id, ctypes.POINTER(_id)]),
    "hxs_statistic_info_init": (None, [ctypes.POINTER(_StatisticInfo)]),
    "hxs_statistic_get_info": (_status, [ctypes.c_int32, ctypes.POINTER(_StatisticInfo)]),
    "hxs_quality_report_init": (None, [ctypes.POINTER(_QualityReport)]),
    "hxs_quality_evaluate": (_status, [_P, ctypes.POINTER(_QualityReport)]),
    "hxs_quality_per_hex": (_status, [_P, ctypes.c_int32, ctypes.POINTER(ctypes.c_double), _id, ctypes.POINTER(_id)]),
    "hxs_structure_options_init": (None, [ctypes.POINTER(_StructureOptions)]),
    "hxs_structure_extract_with": (_status, [_P, ctypes.POINTER(_StructureOptions), ctypes.POINTER(_P)]),
    "hxs_structure_destroy": (None, [_P]),
    "hxs_structure_num_singular_edges_of_valence": (_status, [_P, ctypes.c_int32, ctypes.POINTER(_id)]),
    "hxs_structure_copy_sheet_members": (_status, [_P, _id, ctypes.c_int32, ctypes.POINTER(_id), _id,
                                                   ctypes.POINTER(_id)]),
    "hxs_structure_copy_chord_members": (_status, [_P, _id, ctypes.c_int32, ctypes.POINTER(_id), _id,
                                                   ctypes.POINTER(_id)]),
    "hxs_structure_get_problems": (_status, [_P, ctypes.c_char_p, ctypes.c_size_t, ctypes.POINTER(ctypes.c_size_t)]),
    "hxs_structure_write_singular_edges": (_status, [_P, _P, ctypes.c_char_p]),
    "hxs_structure_write_wireframe": (_status, [_P, _P, ctypes.c_char_p]),
}
_STRUCTURE_COUNTS = ["singular_edges", "singular_nodes", "nodes", "edges", "patches", "components", "sheets",
                     "chords", "degenerate_components"]
_STRUCTURE_COPIES = ["singular_edges", "singular_edge_offsets", "singular_edge_vertices", "singular_nodes", "nodes",
                     "edges", "edge_offsets", "edge_vertices", "patches", "hex_components", "hex_ijk",
                     "component_dims", "component_corners", "degenerate_components", "sheets", "chords",
                     "edge_sheets", "patch_chords"]
for _name in _STRUCTURE_COUNTS:
    _signatures["hxs_structure_num_" + _name] = (_status, [_P, ctypes.POINTER(_id)])
for _name in _STRUCTURE_COPIES:
    _signatures["hxs_structure_copy_" + _name] = (_status, [_P, ctypes.POINTER(_id), _id, ctypes.POINTER(_id)])
for _name, (_res, _args) in _signatures.items():
    _f = getattr(_lib, _name)
    _f.restype = _res
    _f.argtypes = _args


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

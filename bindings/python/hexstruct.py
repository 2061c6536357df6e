# SPDX-License-Identifier: BSD-3-Clause
"""Python binding of hexstruct over its C ABI (ctypes; no compilation needed).

The shared library is found through $HEXSTRUCT_LIBRARY, else next to this file, else by
the system loader ("libhexstruct.so.0"). Ids are 0-based as in C. Failures raise
HexstructError carrying the status code and the library's message.

    import hexstruct
    mesh = hexstruct.Mesh.read("part.vtk")
    print(mesh.num_hexes, mesh.validate()["valid"])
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
}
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


class Mesh:
    """An immutable hex mesh (vertex coordinates, hexes in VTK_HEXAHEDRON order)."""

    def __init__(self, handle):
        self._handle = handle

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

    def close(self):
        if self._handle:
            _lib.hxs_mesh_destroy(self._handle)
            self._handle = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _count(self, function):
        n = _id(0)
        _check(function(self._handle, ctypes.byref(n)))
        return n.value

    @property
    def num_vertices(self):
        return self._count(_lib.hxs_mesh_num_vertices)

    @property
    def num_hexes(self):
        return self._count(_lib.hxs_mesh_num_hexes)

    @property
    def num_edges(self):
        return self._count(_lib.hxs_mesh_num_edges)

    @property
    def num_quads(self):
        return self._count(_lib.hxs_mesh_num_quads)

    @property
    def num_boundary_quads(self):
        return self._count(_lib.hxs_mesh_num_boundary_quads)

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

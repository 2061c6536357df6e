# SPDX-License-Identifier: BSD-3-Clause
"""The vocabulary of the API description (read by scripts/generate_api.py).

Every public function, struct, enum and handle of the C ABI is described once, in one file
per concept beside this one (core.py, mesh.py, quality.py, ...). Each file starts with

    from hexstruct_api import *
    HEADER = "hexstruct"   # which public header: hexstruct/<HEADER>.h (and its library)
    ORDER = 20             # position of the file's sections inside that header

and then calls section(), handle(), enum(), constants(), struct() and function() in the order
they appear in the header. Arguments have one of a few kinds (below); the kind decides the C
declaration, the doc lines, the statuses every such argument adds, the Fortran wrapper (ids
shifted to 1-based where declared, allocatable results), the Python call and the CMocka
NULL / stale-handle / too-small-buffer tests. See README.md for how to add a function.
"""

ITEMS = []  # filled by the concept files as they are executed, in order


def _add(item):
    ITEMS.append(item)
    return item


class Item:
    def __init__(self, kind, **kw):
        self.kind = kind
        self.__dict__.update(kw)


# ---- structure of the header ---------------------------------------------------------------

def section(title, doc=""):
    """A header section: a banner with `title` and a paragraph on its object model."""
    return _add(Item("section", title=title, doc=doc))


def handle(name, doc):
    """An opaque handle `hxs_<name>_t` (struct hxs_<name>_s, defined only in capi/src).
    Fortran gets `type :: hxs_<name>` holding a c_ptr; Python a c_void_p."""
    return _add(Item("handle", name=name, doc=doc))


def typedef(name, ctype, doc):
    """A plain typedef (`typedef int64_t hxs_id;`)."""
    return _add(Item("typedef", name=name, ctype=ctype, doc=doc))


def callback(name, doc, returns, params):
    """A function-pointer typedef; params are (ctype, name) pairs."""
    return _add(Item("callback", name=name, doc=doc, returns=returns, params=params))


def enum(name, doc, values, index=False):
    """An enumeration passed as `typedef int32_t <name>;` with explicit, pinned values.
    values: (NAME, value, comment) triples. index=True: the values index arrays (metrics,
    problems), so Fortran sees them 1-based (value + 1) and its wrappers shift them back.
    name=None gives plain constants (no typedef)."""
    return _add(Item("enum", name=name, doc=doc, values=values, index=index))


def macro(name, value, doc=""):
    """A #define constant (C only; Fortran and Python get a parameter of the same name)."""
    return _add(Item("macro", name=name, value=value, doc=doc))


def struct(name, doc, fields, role="options", since="0.1"):
    """A struct mirrored in Fortran (bind(C)) and Python (ctypes). role:
    "options" (caller-filled input; `<name>_init` sets struct_size and every default),
    "report"  (library-filled output; the caller sets struct_size through `<name>_init`),
    "plain"   (no struct_size: a value array element such as hxs_data_array).
    For options and report the first field struct_size is added automatically, and
    the library accepts every size a release has shipped (see field since=)."""
    if role in ("options", "report"):
        fields = [field("size_t", "struct_size", "set by %s_init()" % name.replace("hxs_", "hxs_", 1))] + fields
    return _add(Item("struct", name=name, doc=doc, fields=fields, role=role, since=since))


def field(ctype, name, doc, default=None, count=None, ids=False, since="0.1", shipped_counts=None):
    """A struct field. count: a fixed array length (an int or a constant's name). ids=True:
    its values are ids, 1-based in Fortran (shifted by the wrappers that return the struct).
    since: the release that added it; fields are appended only. shipped_counts: the array
    lengths older releases had, {"0.1": 10} meaning "10 up to release 0.1" (the report
    arrays that were sized by enum counts before they became fixed capacities); the library
    then accepts the older struct too and translates (report structs only)."""
    return Item("field", ctype=ctype, name=name, doc=doc, default=default, count=count, ids=ids, since=since,
                shipped_counts=shipped_counts or {})


# ---- functions -----------------------------------------------------------------------------

def function(name, doc, args=(), returns="status", statuses=(), ownership=None, threads="per handle",
             since="0.1", fortran=True, tests=True, note=None, return_doc=None):
    """A public function. doc: its summary (first line) and details. args: argument kinds
    below, inputs first, outputs last. returns: "status" (hxs_status), "void", "int32" or
    "string" (a static const char*). statuses: extra (STATUS, reason) pairs beyond those the
    argument kinds add (INVALID_HANDLE for handles, INVALID_ARGUMENT for NULL outputs,
    BUFFER_TOO_SMALL for copies, VERSION_MISMATCH for options/reports, OUT_OF_RANGE for enums
    and indices). threads: "any", "per handle" or "none". fortran=False: no Fortran wrapper
    (the raw interface is still generated). tests=False: no generated CMocka argument tests.
    return_doc: replaces the generated @return line (for the rare call whose status is not
    an outcome, such as hxs_set_error)."""
    return _add(Item("function", name=name, doc=doc, args=list(args), returns=returns, statuses=list(statuses),
                     ownership=ownership, threads=threads, since=since, fortran=fortran, tests=tests, note=note,
                     return_doc=return_doc))


class Arg:
    def __init__(self, kind, name, doc="", **kw):
        self.kind = kind
        self.name = name
        self.doc = doc
        self.__dict__.update(kw)


def Handle(handle, name=None, doc="", mutable=False):
    """An input handle `const hxs_<handle>_t* <name>`: NULL or stale -> HXS_ERROR_INVALID_HANDLE."""
    return Arg("handle", name or handle, doc, handle=handle, mutable=mutable)


def HandleOut(handle, name=None, doc=""):
    """A new handle `hxs_<handle>_t** out_<handle>`, NULL on failure; the caller destroys it."""
    return Arg("handle_out", name or "out_" + handle, doc or "the new %s, NULL on failure" % handle, handle=handle)


def Value(ctype, name, doc="", index=None, test=None, nan=None):
    """A scalar input passed by value (hxs_id, int32_t, double, or an enum typedef).
    index="hexes", "arrays", ...: a 0-based index into that set (1-based in Fortran);
    an out-of-range value is HXS_ERROR_OUT_OF_RANGE. test: the C expression the generated
    tests pass (default: 0, or the enum's first value). nan: for a double, the status a NaN
    gives ("INVALID_ARGUMENT", or "OK" for pure arithmetic); the generated tests pass one."""
    return Arg("value", name, doc, ctype=ctype, index=index, test=test, nan=nan)


def Text(name, doc="", test=None, file=None):
    """A UTF-8, NUL-terminated input string `const char*`; NULL -> HXS_ERROR_INVALID_ARGUMENT.
    file="read": a file the call reads (a missing one -> HXS_ERROR_IO); file="write": a file
    or folder it writes (one in a missing folder -> HXS_ERROR_IO). The generated tests try it."""
    return Arg("text", name, doc, test=test, file=file)


def ArrayIn(ctype, name, width, count, doc="", ids=False, nan=None):
    """An input array `const <ctype>* <name>` of width*<count> values, <count> being a later
    Value argument (hxs_id). ids=True: the values are ids (1-based in Fortran). Fortran takes
    a (width, n) array and passes n; Python any array reshapeable to (n, width). nan: for
    doubles, the status NaN values give (see Value)."""
    return Arg("array_in", name, doc, ctype=ctype, width=width, count=count, ids=ids, nan=nan)


def FixedIn(ctype, name, length, doc="", nan=None):
    """An input array of a fixed length (24 corner coordinates); nan as for ArrayIn."""
    return Arg("fixed_in", name, doc, ctype=ctype, length=length, nan=nan)


def Count(name="out_count", doc="the count"):
    """An output count `hxs_id* out_count`; NULL -> HXS_ERROR_INVALID_ARGUMENT."""
    return Arg("count", name, doc, ctype="hxs_id")


def ScalarOut(ctype, name, doc=""):
    """A small scalar output `<ctype>* out_x`; NULL -> HXS_ERROR_INVALID_ARGUMENT."""
    return Arg("scalar_out", name, doc, ctype=ctype)


def StaticTextOut(name, doc=""):
    """A `const char** out_x` pointing at static or handle-owned text (lifetime in doc)."""
    return Arg("static_text_out", name, doc)


def FixedOut(ctype, name, length, doc=""):
    """A fixed-length output array `<ctype> out_x[length]`."""
    return Arg("fixed_out", name, doc, ctype=ctype, length=length)


def Copy(ctype, name, width=1, ids=(), doc=""):
    """A bulk copy into a caller buffer: `<ctype>* out_x, hxs_id capacity, hxs_id*
    out_required` (size query with out_x NULL; capacity below the size ->
    HXS_ERROR_BUFFER_TOO_SMALL, nothing written). width: values per row (the Fortran result
    is (width, n), Python (n, width)). ids: which columns hold ids: "all", or a list of
    0-based column numbers; Fortran shifts those to 1-based (HXS_ID_INVALID -> 0)."""
    return Arg("copy", name, doc, ctype=ctype, width=width, ids=ids)


def TextOut(name="out_text", doc=""):
    """Text into a caller buffer: `char* out_text, size_t capacity, size_t* out_required`,
    the size including the NUL; protocol as Copy. Fortran/Python return a string."""
    return Arg("text_out", name, doc)


def Options(struct, name="options", doc="", cancel=None):
    """A nullable options struct `const <struct>* options`: NULL = all defaults; a
    struct_size no release has shipped -> HXS_ERROR_VERSION_MISMATCH. When the struct has a
    `progress` callback the generated tests pass one that cancels (HXS_ERROR_CANCELLED, no
    output); cancel=False (with the reason in a comment) where the call never reports progress."""
    return Arg("options", name, doc or "NULL = defaults; else initialised by %s_init()" % struct, struct=struct,
               cancel=cancel)


def Report(struct, name="report", doc=""):
    """A caller-owned report struct `<struct>* report` that the call fills; the caller sets
    struct_size (through <struct>_init); only struct_size bytes are written."""
    return Arg("report", name, doc or "struct_size set by %s_init(); filled by the call" % struct, struct=struct)


def StructOut(struct, name, doc=""):
    """A struct the function initialises itself (the _init functions): `<struct>* name`."""
    return Arg("struct_out", name, doc, struct=struct)


def Pointer(name, doc=""):
    """A `void*` the library allocated (hxs_free)."""
    return Arg("pointer", name, doc)

#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Generate the public headers, the Fortran module, the Python ctypes layer, the struct layout
checks and the CMocka argument tests from the API description in capi/api/*.py.

    scripts/generate_api.py           write every generated file
    scripts/generate_api.py --check   exit 1 (naming the files) if any generated file is stale

Python 3 standard library only. The description's vocabulary is capi/api/hexstruct_api.py.
"""
import importlib.util
import os
import sys
import textwrap

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
API_DIR = os.path.join(ROOT, "capi", "api")
GENERATOR = "scripts/generate_api.py"


# ---- loading the description -------------------------------------------------------------

class Module:
    """One description file: its header, order and items."""

    def __init__(self, path, mod, items):
        self.path = os.path.relpath(path, ROOT)
        self.header = getattr(mod, "HEADER", "hexstruct")
        self.order = getattr(mod, "ORDER", 100)
        self.library = getattr(mod, "LIBRARY", "hexstruct" if self.header == "hexstruct" else "hexstruct_" + self.header)
        self.export = getattr(mod, "EXPORT", "HXS_API")
        self.export_header = getattr(mod, "EXPORT_HEADER", "hexstruct/hexstruct_export.h")
        self.items = items


def load():
    sys.path.insert(0, API_DIR)
    import hexstruct_api  # noqa: E402
    modules = []
    for name in sorted(os.listdir(API_DIR)):
        if not name.endswith(".py") or name == "hexstruct_api.py":
            continue
        path = os.path.join(API_DIR, name)
        start = len(hexstruct_api.ITEMS)
        spec = importlib.util.spec_from_file_location("hxs_api_" + name[:-3], path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        modules.append(Module(path, mod, hexstruct_api.ITEMS[start:]))
    modules.sort(key=lambda m: (m.header != "hexstruct", m.header, m.order, m.path))
    return modules, hexstruct_api


class Api:
    def __init__(self, modules, vocab):
        self.modules = modules
        self.vocab = vocab
        self.items = [i for m in modules for i in m.items]
        self.enums = {i.name: i for i in self.items if i.kind == "enum" and i.name}
        self.structs = {i.name: i for i in self.items if i.kind == "struct"}
        self.handles = {i.name: i for i in self.items if i.kind == "handle"}
        self.typedefs = {i.name: i.ctype for i in self.items if i.kind == "typedef"}
        self.constants = {}
        for i in self.items:
            if i.kind == "enum":
                for n, v, _ in i.values:
                    self.constants[n] = v
        self.functions = []
        self.module_of = {}
        for m in modules:
            for i in m.items:
                self.module_of[id(i)] = m
                if i.kind == "struct" and i.role in ("options", "report"):
                    # Every options/report struct gets its _init function.
                    i.init = vocab.Item(
                        "function", name=i.name + "_init",
                        doc=("Set struct_size and every default." if i.role == "options"
                             else "Set struct_size; zero the rest.") + " NULL is a no-op.",
                        args=[vocab.StructOut(i.name, "options" if i.role == "options" else "report",
                                              "the struct to initialise, or NULL")],
                        returns="void", statuses=[], ownership=None, threads="any", since=i.since,
                        fortran=True, tests=False, note=None, return_doc=None)
                    self.module_of[id(i.init)] = m
                    self.functions.append(i.init)
                if i.kind == "function":
                    self.functions.append(i)

    def count_value(self, c):
        return c if isinstance(c, int) else self.constants[c]

    def is_index_enum(self, ctype):
        e = self.enums.get(ctype)
        return bool(e and e.index)

    def is_enum(self, ctype):
        return ctype in self.enums


def count_args(fn):
    """Names of Value arguments that only give an ArrayIn's length."""
    return {a.count for a in fn.args if a.kind == "array_in"}


# ---- C header ------------------------------------------------------------------------------

def c_comment_block(text, indent=""):
    lines = text.split("\n")
    if len(lines) == 1:
        return [indent + "/** " + lines[0] + " */"]
    out = [indent + "/** " + lines[0]]
    out += [indent + " *  " + l if l else indent + " *" for l in lines[1:]]
    out[-1] += " */"
    return out


def wrap_join(parts, first_prefix, indent, width=100):
    """Join parts with ", " into lines no longer than width."""
    lines, line = [], first_prefix
    for i, p in enumerate(parts):
        piece = p + (", " if i < len(parts) - 1 else "")
        if len(line) + len(piece.rstrip()) > width and line.strip():
            lines.append(line.rstrip())
            line = indent
        line += piece
    lines.append(line.rstrip())
    return lines


def c_params(api, fn):
    out = []
    for a in fn.args:
        k = a.kind
        if k == "handle":
            out.append("%shxs_%s_t* %s" % ("" if a.mutable else "const ", a.handle, a.name))
        elif k == "handle_out":
            out.append("hxs_%s_t** %s" % (a.handle, a.name))
        elif k == "value":
            out.append("%s %s" % (a.ctype, a.name))
        elif k == "text":
            out.append("const char* %s" % a.name)
        elif k in ("array_in", "fixed_in"):
            out.append("const %s* %s" % (a.ctype, a.name))
        elif k in ("count", "scalar_out"):
            out.append("%s* %s" % (a.ctype, a.name))
        elif k == "static_text_out":
            out.append("const char** %s" % a.name)
        elif k == "fixed_out":
            out.append("%s %s[%s]" % (a.ctype, a.name, a.length))
        elif k == "copy":
            out += ["%s* %s" % (a.ctype, a.name), "hxs_id capacity", "hxs_id* out_required"]
        elif k == "text_out":
            out += ["char* %s" % a.name, "size_t capacity", "size_t* out_required"]
        elif k == "options":
            out.append("const %s* %s" % (a.struct, a.name))
        elif k in ("report", "struct_out"):
            out.append("%s* %s" % (a.struct, a.name))
        elif k == "pointer":
            out.append("void* %s" % a.name)
        else:
            raise ValueError("unknown argument kind " + k)
    return out or ["void"]


C_RETURNS = {"status": "hxs_status", "void": "void", "int32": "int32_t", "string": "const char*"}
STATUS_ORDER = ["OK", "INVALID_ARGUMENT", "INVALID_HANDLE", "OUT_OF_RANGE", "BUFFER_TOO_SMALL", "OUT_OF_MEMORY",
                "INVALID_MESH", "FORMAT", "IO", "NOT_CONVERGED", "UNSUPPORTED", "VERSION_MISMATCH", "CANCELLED",
                "INTERNAL"]


def statuses(api, fn):
    """(STATUS, [reasons]) in the order of the status values."""
    found = {}

    def add(s, reason=""):
        found.setdefault(s, [])
        if reason and reason not in found[s]:
            found[s].append(reason)
    add("OK")
    for a in fn.args:
        k = a.kind
        if k == "handle":
            add("INVALID_HANDLE", "NULL or stale " + a.name)
        elif k == "array_in":
            add("INVALID_ARGUMENT", "NULL %s with a non-zero %s" % (a.name, a.count))
        elif k in ("handle_out", "count", "scalar_out", "static_text_out", "fixed_out", "text",
                   "fixed_in", "report"):
            add("INVALID_ARGUMENT", "NULL " + a.name)
        elif k in ("copy", "text_out"):
            add("INVALID_ARGUMENT", "%s and out_required both NULL" % a.name)
            add("BUFFER_TOO_SMALL", "capacity below *out_required; nothing written")
        if k in ("options", "report"):
            add("VERSION_MISMATCH", "a struct_size no release has shipped")
        if k == "value" and (api.is_enum(a.ctype) or a.index):
            add("OUT_OF_RANGE", "unknown " + a.name if api.is_enum(a.ctype) else a.name + " out of range")
    for s, reason in fn.statuses:
        add(s, reason)
    return [(s, found[s]) for s in STATUS_ORDER if s in found]


def function_doc(api, fn):
    lines = fn.doc.split("\n")
    for a in fn.args:
        k = a.kind
        direction = {"handle": "in", "value": "in", "text": "in", "array_in": "in", "fixed_in": "in",
                     "options": "in", "pointer": "in", "report": "in,out", "struct_out": "out"}.get(k, "out")
        if k == "copy":
            shape = "%d*n values" % a.width if a.width > 1 else "n values"
            lines.append("@param[out] %s  %s%s, or NULL to query *out_required only" %
                         (a.name, shape, " (" + a.doc + ")" if a.doc else ""))
            lines.append("@param[in] capacity  values available in %s" % a.name)
            lines.append("@param[out] out_required  the number of values (may be NULL when %s is not)" % a.name)
        elif k == "text_out":
            lines.append("@param[out] %s  the text, or NULL to query *out_required only" % a.name)
            lines.append("@param[in] capacity  bytes available in %s" % a.name)
            lines.append("@param[out] out_required  bytes needed, including the NUL (may be NULL when %s is not)"
                         % a.name)
        elif k == "count":
            lines.append("@param[out] %s  %s" % (a.name, a.doc))
        elif k == "handle":
            lines.append("@param[in] %s  %s" % (a.name, a.doc or "a %s handle" % a.handle))
        else:
            lines.append("@param[%s] %s  %s" % (direction, a.name, a.doc))
    if fn.returns == "status" and fn.return_doc:
        lines.append("@return " + fn.return_doc)
    elif fn.returns == "status":
        parts = []
        for s, reasons in statuses(api, fn):
            name = "HXS_OK" if s == "OK" else "HXS_ERROR_" + s
            parts.append(name + (" (" + "; ".join(r.replace("\n", " ") for r in reasons) + ")" if reasons else ""))
        text = "@return " + ", ".join(parts)
        lines += textwrap.wrap(text, 92, subsequent_indent="        ", break_long_words=False,
                               break_on_hyphens=False)
        if fn.note:
            lines.append(fn.note)
    else:
        lines.append("Cannot fail.")
    tail = []
    if fn.ownership:
        tail.append("Ownership: %s." % fn.ownership)
    elif any(a.kind in ("copy", "text_out", "fixed_out") for a in fn.args):
        tail.append("Ownership: the caller owns the buffers.")
    elif any(a.kind == "handle" and a.mutable for a in fn.args):
        tail.append("Ownership: releases the handle and everything it owns.")
    else:
        tail.append("Ownership: nothing is retained.")
    tail.append("Thread safety: %s." % fn.threads)
    tail.append("Since:\u00a0%s" % fn.since)  # kept on one line
    lines += [l.replace("\u00a0", " ") for l in
              textwrap.wrap(" ".join(tail), 92, break_long_words=False, break_on_hyphens=False)]
    return lines


def c_function(api, fn, module):
    out = c_comment_block("\n".join(function_doc(api, fn)))
    head = "%s %s %s(" % (module.export, C_RETURNS[fn.returns], fn.name)
    params = c_params(api, fn)
    lines = wrap_join(params, head, " " * len(head), 118)
    lines[-1] += ");"
    return out + lines


def c_struct(api, s):
    doc = s.doc
    for v in [v for v in versions_of(s) if translated(s, v)]:
        arrays = ", ".join("%s[%s]" % (f.name, n) for f, n in fields_in(s, v) if n != f.count)
        text = ("Release %s's struct, whose arrays were shorter (%s), is accepted too: the call fills "
                "its fields, each array cut to its old length." % (v, arrays))
        doc += "\n" + "\n".join(textwrap.wrap(text, 92))
    out = c_comment_block(doc)
    out.append("typedef struct %s {" % s.name)
    for f in s.fields:
        decl = "  %s %s%s;" % (f.ctype, f.name, "[%s]" % f.count if f.count is not None else "")
        doc = f.doc
        if f.since != "0.1":
            doc = (doc + " " if doc else "") + "(since %s)" % f.since
        if "\n" in doc:
            out.append("  /* " + doc.replace("\n", "\n   * ") + " */")
            out.append(decl)
        elif doc:
            out.append(decl + " /* " + doc + " */")
        else:
            out.append(decl)
    out.append("} %s;" % s.name)
    return out


def c_enum(e):
    out = c_comment_block(e.doc)
    if e.name:
        out.append("typedef int32_t %s;" % e.name)
    if len(e.values) == 1 and not e.values[0][2]:
        out.append("enum { %s = %d };" % (e.values[0][0], e.values[0][1]))
        return out
    out.append("enum {")
    for i, (n, v, c) in enumerate(e.values):
        line = "  %s = %d%s" % (n, v, "," if i < len(e.values) - 1 else "")
        out.append(line + (" /* %s */" % c if c else ""))
    out.append("};")
    return out


HEADER_PREAMBLE = """/**
 * @file hexstruct.h
 * The whole public C ABI of hexstruct: hexahedral meshes with simple global structure.
 *
 * Conventions (they hold for every function below):
 * - Every fallible function returns an hxs_status; HXS_OK is 0. On failure the calling
 *   thread's hxs_last_error() names the problem, outputs are left untouched and output
 *   handles are set to NULL.
 * - Ids and counts are hxs_id (int64_t), 0-based. HXS_ID_INVALID (-1) means "none".
 * - Coordinates are 3*n doubles, xyz interleaved. Hexes are 8*n vertex ids in
 *   VTK_HEXAHEDRON order:
 *
 *            7 -------- 6
 *           /|         /|       bottom face 0-1-2-3, top face 4-5-6-7, 4 above 0,
 *          4 -------- 5 |       5 above 1, ...; the volume is positive when 0-1-2-3
 *          | |        | |       turns counter-clockwise seen from the top face.
 *          | 3 -------|-2
 *          |/         |/
 *          0 -------- 1
 *
 * - Inputs are never modified: operations take const handles and return new ones.
 * - Bulk outputs go into caller buffers: pass NULL to learn the size in *out_required;
 *   a capacity below it returns HXS_ERROR_BUFFER_TOO_SMALL, sets *out_required and writes
 *   nothing.
 * - Options and report structs start with struct_size; call the matching _init() first.
 * - Thread safety: "per handle" unless stated: calls on different handles may run
 *   concurrently, and const queries on one handle too; never destroy a handle in use.
 * - Handle lifetime: a handle is valid from the call that creates it until its destroy
 *   call. Using a handle after destroying it, destroying it twice, or passing a pointer the
 *   library did not return (or a handle of another type) is undefined behaviour, as with
 *   free() and SQLite's sqlite3_close(): the memory may already belong to something else.
 *   Every handle starts with a magic tag that its destroy clears, so such a pointer is often
 *   refused with HXS_ERROR_INVALID_HANDLE (and a destroy of it ignored) — a best-effort
 *   diagnostic, never a guarantee. Set your pointer to NULL after destroying it: destroy
 *   functions accept NULL.
 * - Limits: a mesh holds at most 2^31-1 vertices, hexes, edges and quads (topology stores
 *   32-bit indices); larger counts are refused with HXS_ERROR_UNSUPPORTED where they are
 *   first known (array counts before anything is copied, a file's declared counts), edges
 *   and quads when the topology is built.
 * - Files are written atomically (a temporary file in the target's folder, renamed over
 *   it). Symbolic links are followed as cp follows them: the link stays and its final
 *   target is replaced. A target that exists but is not a regular file (a directory, a
 *   device node such as /dev/null, a FIFO) is refused with HXS_ERROR_IO.
 * - Long operations take a progress callback that can cancel (HXS_ERROR_CANCELLED, no
 *   output) and, in their options, memory_limit_bytes: a request whose estimated working
 *   memory exceeds it fails with HXS_ERROR_OUT_OF_MEMORY before the large allocations.
 */"""


def generated_line(comment, target):
    return comment % ("Generated by %s from the API description in capi/api/; do not edit." % GENERATOR)


def gen_header(api, header, modules):
    guard = "HEXSTRUCT_H" if header == "hexstruct" else "HEXSTRUCT_%s_H" % header.upper()
    out = [generated_line("/* %s */", header), "/* SPDX-License-Identifier: BSD-3-Clause */"]
    if header == "hexstruct":
        out.append(HEADER_PREAMBLE)
    else:
        out.append("/** @file %s.h\n * The %s part of the hexstruct C ABI (library lib%s). */"
                   % (header, header, modules[0].library))
    out += ["#ifndef " + guard, "#define " + guard, ""]
    if header == "hexstruct":
        out += ["#include <stddef.h>", "#include <stdint.h>", "", '#include "hexstruct/hexstruct_export.h"',
                '#include "hexstruct/hexstruct_version.h"']
    else:
        out += ['#include "hexstruct/hexstruct.h"']
        for h in sorted({m.export_header for m in modules if m.export_header != "hexstruct/hexstruct_export.h"}):
            out.append('#include "%s"' % h)
    out += ["", "#ifdef __cplusplus", 'extern "C" {', "#endif", ""]
    bar = "=" * 86
    for m in modules:
        for i in m.items:
            if i.kind == "section":
                out.append("/* " + bar)
                out.append(" * " + i.title)
                if i.doc:
                    out.append(" *")
                    out += [" * " + l if l else " *" for l in i.doc.split("\n")]
                out.append(" * " + bar + " */")
                out.append("")
            elif i.kind == "handle":
                out += c_comment_block(i.doc)
                out += ["typedef struct hxs_%s_s hxs_%s_t;" % (i.name, i.name), ""]
            elif i.kind == "typedef":
                out += c_comment_block(i.doc)
                out += ["typedef %s %s;" % (i.ctype, i.name), ""]
            elif i.kind == "macro":
                out.append("#define %s %s%s" % (i.name, i.value, " /* %s */" % i.doc if i.doc else ""))
                out.append("")
            elif i.kind == "callback":
                out += c_comment_block(i.doc)
                out += ["typedef %s (*%s)(%s);" % (i.returns, i.name, ", ".join("%s %s" % p for p in i.params)), ""]
            elif i.kind == "enum":
                out += c_enum(i) + [""]
            elif i.kind == "struct":
                out += c_struct(api, i) + [""]
                if getattr(i, "init", None):
                    out += c_function(api, i.init, m) + [""]
            elif i.kind == "function":
                out += c_function(api, i, m) + [""]
    out += ["#ifdef __cplusplus", "}", "#endif", "", "#endif /* %s */" % guard]
    return "\n".join(out) + "\n"


# ---- Fortran module ------------------------------------------------------------------------

F_SCALAR = {"hxs_id": "integer(c_int64_t)", "int32_t": "integer(c_int32_t)", "int64_t": "integer(c_int64_t)",
            "double": "real(c_double)", "size_t": "integer(c_size_t)", "hxs_status": "integer(c_int32_t)"}


def f_type(api, ctype):
    ctype = api.typedefs.get(ctype, ctype)
    if ctype in F_SCALAR:
        return F_SCALAR[ctype]
    if ctype in api.enums:
        return "integer(c_int32_t)"
    if ctype.endswith("*") or ctype == "hxs_progress_fn":
        return "type(c_funptr)" if ctype.endswith("_fn") else "type(c_ptr)"
    if ctype.endswith("_fn"):
        return "type(c_funptr)"
    raise ValueError("no Fortran type for " + ctype)


def f_default(api, ctype):
    t = f_type(api, ctype)
    return {"type(c_ptr)": "c_null_ptr", "type(c_funptr)": "c_null_funptr"}.get(t, "0")


def f_lines(text, prefix="!> "):
    return [prefix + l if l else prefix.rstrip() for l in text.split("\n")]


def f_continue(line, indent="      "):
    """Fortran free form: lines up to 132 characters; continue with &."""
    if len(line) <= 120:
        return [line]
    out = []
    while len(line) > 120:
        cut = line.rfind(", ", 0, 115)
        if cut < 0:
            break
        out.append(line[:cut + 1] + " &")
        line = indent + line[cut + 2:]
    out.append(line)
    return out


def f_index_shift(api, a):
    return a.kind == "value" and (a.index or api.is_index_enum(a.ctype))


def f_raw_interface(api, fn):
    names = []
    decls = []
    for a in fn.args:
        k = a.kind
        if k == "handle":
            names.append(a.name); decls.append("type(c_ptr), value :: %s" % a.name)
        elif k == "handle_out":
            names.append(a.name); decls.append("type(c_ptr), intent(out) :: %s" % a.name)
        elif k == "value":
            names.append(a.name); decls.append("%s, value :: %s" % (f_type(api, a.ctype), a.name))
        elif k == "text":
            names.append(a.name); decls.append("character(kind=c_char), intent(in) :: %s(*)" % a.name)
        elif k in ("array_in", "fixed_in"):
            names.append(a.name); decls.append("%s, intent(in) :: %s(*)" % (f_type(api, a.ctype), a.name))
        elif k in ("count", "scalar_out"):
            names.append(a.name); decls.append("%s, intent(out) :: %s" % (f_type(api, a.ctype), a.name))
        elif k == "static_text_out":
            names.append(a.name); decls.append("type(c_ptr), intent(out) :: %s" % a.name)
        elif k == "fixed_out":
            names.append(a.name)
            decls.append("%s, intent(out) :: %s(%d)" % (f_type(api, a.ctype), a.name, api.count_value(a.length)))
        elif k in ("copy", "text_out"):
            t = "c_int64_t" if k == "copy" else "c_size_t"
            names += [a.name, "capacity", "out_required"]
            decls += ["type(c_ptr), value :: %s" % a.name, "integer(%s), value :: capacity" % t,
                      "integer(%s), intent(out) :: out_required" % t]
        elif k in ("options", "pointer"):
            names.append(a.name); decls.append("type(c_ptr), value :: %s" % a.name)
        elif k in ("report", "struct_out"):
            names.append(a.name); decls.append("type(%s), intent(inout) :: %s" % (a.struct, a.name))
    if fn.returns == "void":
        head = ["subroutine c_%s(%s) bind(C, name=\"%s\")" % (fn.name, ", ".join(names), fn.name)]
        end = "end subroutine"
    else:
        head = ["function c_%s(%s) bind(C, name=\"%s\") result(r)" % (fn.name, ", ".join(names), fn.name)]
        decls.append({"status": "integer(c_int32_t)", "int32": "integer(c_int32_t)",
                      "string": "type(c_ptr)"}[fn.returns] + " :: r")
        end = "end function"
    out = []
    for h in head:
        out += f_continue("    " + h)
    out.append("      import")
    out += ["      " + d for d in decls]
    out.append("    " + end)
    return out


def f_shift_columns(var, width, ids):
    if not ids:
        return []
    if ids == "all":
        return ["      %s = %s + 1" % (var, var)]
    return ["      %s(%d, :) = %s(%d, :) + 1" % (var, c + 1, var, c + 1) for c in ids]


def f_has_options(fn):
    return fn.returns == "status" and any(a.kind == "options" for a in fn.args)


def f_wrapper(api, fn, variant=None):
    """The public Fortran procedure of one C function. A function with options gets two,
    variant "with_options" (the options in their C position, stat last) and "defaults"
    (no options argument: NULL), joined under the C name by a generic interface."""
    counts = count_args(fn)
    dummies, decls, pre, call, post, locals_ = [], [], [], [], [], []
    for a in fn.args:
        k = a.kind
        n = a.name
        if k == "handle":
            dummies.append(n)
            decls.append("type(hxs_%s), intent(%s) :: %s" % (a.handle, "inout" if a.mutable else "in", n))
            call.append(n + "%p")
            if a.mutable:
                post.append("    %s%%p = c_null_ptr" % n)
        elif k == "handle_out":
            dummies.append(n); decls.append("type(hxs_%s), intent(out) :: %s" % (a.handle, n)); call.append(n + "%p")
        elif k == "value":
            if n in counts:
                arr = next(x for x in fn.args if x.kind == "array_in" and x.count == n)
                call.append("int(size(%s, %d), c_int64_t)" % (arr.name, 2 if arr.width > 1 else 1))
                continue
            dummies.append(n); decls.append("%s, intent(in) :: %s" % (f_type(api, a.ctype), n))
            call.append("%s - 1" % n if f_index_shift(api, a) else n)
        elif k == "text":
            dummies.append(n); decls.append("character(len=*), intent(in) :: %s" % n)
            call.append("trim(%s) // c_null_char" % n)
        elif k == "array_in":
            dummies.append(n)
            t = f_type(api, a.ctype)
            shape = "(:, :)" if a.width > 1 else "(:)"
            decls.append("%s, intent(in), contiguous :: %s%s" % (t, n, shape))
            if a.width > 1:
                pre += ["    if (size(%s, 1) /= %d) then" % (n, a.width),
                        "      stat = c_hxs_set_error(HXS_ERROR_INVALID_ARGUMENT, \"%s: %s has shape (\" // &" %
                        (fn.name, n),
                        "        int_text(size(%s, 1)) // \", \" // int_text(size(%s, 2)) // \"), expected (%d, n)\" // c_null_char)"
                        % (n, n, a.width),
                        "      return", "    end if"]
            if a.ids:
                locals_.append("%s, allocatable :: %s_c%s" % (t, n, shape))
                pre.append("    %s_c = %s - 1" % (n, n))
                call.append("%s_c" % n)
            else:
                call.append(n)
        elif k == "fixed_in":
            dummies.append(n)
            decls.append("%s, intent(in) :: %s(%d)" % (f_type(api, a.ctype), n, api.count_value(a.length)))
            call.append(n)
        elif k in ("count", "scalar_out"):
            dummies.append(n); decls.append("%s, intent(out) :: %s" % (f_type(api, a.ctype), n))
            pre.append("    %s = 0" % n); call.append(n)
        elif k == "static_text_out":
            dummies.append(n); decls.append("character(len=:), allocatable, intent(out) :: %s" % n)
            locals_.append("type(c_ptr) :: %s_p" % n)
            pre.append("    %s_p = c_null_ptr" % n)
            call.append("%s_p" % n)
            post.append("    %s = from_c_string(%s_p)" % (n, n))
        elif k == "fixed_out":
            dummies.append(n)
            decls.append("%s, intent(out) :: %s(%d)" % (f_type(api, a.ctype), n, api.count_value(a.length)))
            pre.append("    %s = 0" % n); call.append(n)
        elif k == "copy":
            dummies.append(n)
            t = f_type(api, a.ctype)
            shape = "(:, :)" if a.width > 1 else "(:)"
            decls.append("%s, allocatable, target, intent(out) :: %s%s" % (t, n, shape))
            locals_ += ["integer(c_int64_t) :: required", "integer(c_int64_t) :: capacity"]
            return_copy = (a, n, shape)
            call += ["@COPY_%s" % n, "@CAP", "required"]
        elif k == "text_out":
            dummies.append(n); decls.append("character(len=:), allocatable, intent(out) :: %s" % n)
            call += ["@TEXT_%s" % n, "@CAP", "required"]
            locals_ += ["integer(c_size_t) :: required", "integer(c_size_t) :: capacity",
                        "character(kind=c_char), allocatable, target :: buffer(:)"]
        elif k == "options":
            if variant == "defaults":
                call.append("c_null_ptr")
                continue
            dummies.append(n)
            decls.append("type(%s), intent(in), target :: %s" % (a.struct, n))
            call.append("c_loc(%s)" % n)
        elif k == "report":
            dummies.append(n); decls.append("type(%s), intent(inout) :: %s" % (a.struct, n)); call.append(n)
            for f in api.structs[a.struct].fields:
                if f.ids:
                    post.append("    if (stat == HXS_OK) %s%%%s = %s%%%s + 1" % (n, f.name, n, f.name))
        elif k == "struct_out":
            dummies.append(n); decls.append("type(%s), intent(out) :: %s" % (a.struct, n)); call.append(n)
        elif k == "pointer":
            dummies.append(n); decls.append("type(c_ptr), intent(in) :: %s" % n); call.append(n)
    if fn.returns == "status":
        dummies.append("stat")
        decls.append("integer(c_int32_t), intent(out) :: stat")
    proc = fn.name + ("_" + variant if variant else "")
    body = []
    copy = next((a for a in fn.args if a.kind == "copy"), None)
    text = next((a for a in fn.args if a.kind == "text_out"), None)

    def render(cargs):
        return "c_%s(%s)" % (fn.name, ", ".join(cargs))
    if copy:
        n = copy.name
        alloc0 = "(%d, 0)" % copy.width if copy.width > 1 else "(0)"
        body.append("    allocate(%s%s)" % (n, alloc0))
        q = [x.replace("@COPY_" + n, "c_null_ptr").replace("@CAP", "0_c_int64_t") for x in call]
        body += f_continue("    stat = " + render(q))
        body.append("    if (stat /= HXS_OK) return")
        body.append("    deallocate(%s)" % n)
        alloc = "(%d, required / %d)" % (copy.width, copy.width) if copy.width > 1 else "(required)"
        body.append("    allocate(%s%s)" % (n, alloc))
        body.append("    if (required == 0) return")
        body.append("    capacity = required")
        first = "%s(1, 1)" % n if copy.width > 1 else "%s(1)" % n
        c = [x.replace("@COPY_" + n, "c_loc(%s)" % first).replace("@CAP", "capacity") for x in call]
        body += f_continue("    stat = " + render(c))
        body.append("    if (stat /= HXS_OK) return")
        body += ["  " + l for l in f_shift_columns(n, copy.width, copy.ids)]
    elif text:
        n = text.name
        body.append('    %s = ""' % n)
        q = [x.replace("@TEXT_" + n, "c_null_ptr").replace("@CAP", "0_c_size_t") for x in call]
        body += f_continue("    stat = " + render(q))
        body.append("    if (stat /= HXS_OK) return")
        body.append("    allocate(buffer(required))")
        body.append("    capacity = required")
        c = [x.replace("@TEXT_" + n, "c_loc(buffer)").replace("@CAP", "capacity") for x in call]
        body += f_continue("    stat = " + render(c))
        body.append("    if (stat == HXS_OK) %s = from_c_chars(buffer)" % n)
    elif fn.returns == "status":
        body += f_continue("    stat = " + render(call))
    elif fn.returns == "void":
        body += f_continue("    call " + render(call))
    elif fn.returns == "int32":
        body += f_continue("    r = " + render(call))
    elif fn.returns == "string":
        body += f_continue("    r = from_c_string(%s)" % render(call))
    if fn.returns in ("status", "void"):
        head = "  subroutine %s(%s)" % (proc, ", ".join(dummies))
        end = "  end subroutine %s" % proc
    else:
        head = "  function %s(%s) result(r)" % (proc, ", ".join(dummies))
        decls.append("integer(c_int32_t) :: r" if fn.returns == "int32" else "character(len=:), allocatable :: r")
        end = "  end function %s" % proc
    summary = fn.doc.split("\n")[0]
    if variant == "defaults":
        summary = "%s: without options (all defaults)." % fn.name
    out = f_lines(summary, "  !> ")
    out += f_continue(head)
    out += ["    " + d for d in decls]
    out += ["    " + l for l in dict.fromkeys(locals_)]
    out += pre + body + post + [end, ""]
    return out


FORTRAN_HELPERS = """
  !> A NUL-terminated C string as an allocatable Fortran string ("" for NULL).
  function from_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: n, i
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = c_strlen(p)
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function from_c_string

  !> A NUL-terminated character buffer as a Fortran string.
  function from_c_chars(buffer) result(s)
    character(kind=c_char), intent(in) :: buffer(:)
    character(len=:), allocatable :: s
    integer :: i, n
    n = 0
    do while (n < size(buffer))
      if (buffer(n + 1) == c_null_char) exit
      n = n + 1
    end do
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = buffer(i)
    end do
  end function from_c_chars

  !> An integer as text, for messages.
  function int_text(i) result(s)
    integer, intent(in) :: i
    character(len=:), allocatable :: s
    character(len=24) :: buffer
    write (buffer, '(i0)') i
    s = trim(buffer)
  end function int_text

  !> A static C string by pointer (the strings of hxs_metric_info, hxs_statistic_info, ...).
  function hxs_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    s = from_c_string(p)
  end function hxs_c_string
"""


def gen_fortran(api, header, modules):
    name = "hexstruct" if header == "hexstruct" else "hexstruct_" + header
    items = [i for m in modules for i in m.items]
    fns = [f for f in api.functions if api.module_of[id(f)] in modules]
    out = [generated_line("! %s", name), "! SPDX-License-Identifier: BSD-3-Clause",
           "!> Fortran 2008 binding of the hexstruct C ABI (ISO_C_BINDING).",
           "!>",
           "!> Conventions:",
           "!> - Ids, indices and block positions are 1-based here and 0-based in C; only these wrappers",
           "!>   shift them (the columns to shift are declared once, in the API description).",
           "!>   HXS_ID_INVALID (-1 in C) becomes 0. Counts are equal on both sides. Enumerations that",
           "!>   index arrays (metrics, problems) are 1-based too, so report%min(HXS_METRIC_SHAPE) works.",
           "!> - Every public subroutine of a fallible call ends with `stat` (integer(c_int32_t),",
           "!>   intent(out)), HXS_OK = 0; on failure hxs_last_error() names the problem. Nothing stops",
           "!>   the program.",
           "!> - Bulk results are allocatable arrays the wrapper sizes: (width, n), the C layout;",
           "!>   text results are allocatable strings.",
           "!> - A call with options has two forms under one generic name: with the options argument",
           "!>   where C has it (inputs first, stat still last) and without it (all defaults), e.g.",
           "!>   hxs_mesh_read(path, options, mesh, stat) and hxs_mesh_read(path, mesh, stat).",
           "!>   Initialise options with the matching hxs_*_init subroutine, then edit fields.",
           "module %s" % name, "  use, intrinsic :: iso_c_binding"]
    if header != "hexstruct":
        out.append("  use hexstruct")
    out += ["  implicit none", "  private", ""]
    if header == "hexstruct":
        out += ["  integer, parameter, public :: hxs_id_kind = c_int64_t",
                "  !> \"none\" for an id (HXS_ID_INVALID, -1, in C).",
                "  integer(c_int64_t), parameter, public :: HXS_ID_INVALID = 0", ""]
    for i in items:
        if i.kind == "enum":
            out += f_lines(i.doc.split("\n")[0], "  ! ")
            if i.index:
                out.append("  ! (1-based here: the C value + 1; counts unchanged)")
            for n, v, _ in i.values:
                fv = v + 1 if i.index and not n.endswith("_COUNT") else v
                out.append("  integer(c_int32_t), parameter, public :: %s = %d" % (n, fv))
            out.append("")
        elif i.kind == "handle":
            out += f_lines(i.doc, "  !> ")
            out += ["  type, public :: hxs_%s" % i.name, "    type(c_ptr) :: p = c_null_ptr",
                    "  end type hxs_%s" % i.name, ""]
        elif i.kind == "struct":
            out.append("  !> Mirrors %s.%s" % (i.name, " Id fields are 1-based after the call that fills it."
                                                 if any(f.ids for f in i.fields) else ""))
            out.append("  type, public, bind(C) :: %s" % i.name)
            for f in i.fields:
                dim = "(%d)" % api.count_value(f.count) if f.count is not None else ""
                out.append("    %s :: %s%s = %s" % (f_type(api, f.ctype), f.name, dim, f_default(api, f.ctype)))
            out += ["  end type %s" % i.name, ""]
    publics = [f.name for f in fns if f.fortran]
    if header == "hexstruct":
        publics.append("hxs_c_string")
    for k in range(0, len(publics), 2):
        out.append("  public :: " + ", ".join(publics[k:k + 2]))
    for f in fns:
        if f.fortran and f_has_options(f):
            out += ["", "  interface %s" % f.name,
                    "    module procedure %s_with_options, %s_defaults" % (f.name, f.name),
                    "  end interface %s" % f.name]
    out += ["", "  interface"]
    for f in fns:
        out += f_raw_interface(api, f)
    out += ["    function c_strlen(s) bind(C, name=\"strlen\") result(n)", "      import",
            "      type(c_ptr), value :: s", "      integer(c_size_t) :: n", "    end function"]
    if header != "hexstruct":
        # The core module's raw interfaces are private: this module declares what it calls.
        out += f_raw_interface(api, next(f for f in api.functions if f.name == "hxs_set_error"))
    out += ["  end interface", "", "contains"]
    helpers = FORTRAN_HELPERS
    if header != "hexstruct":
        helpers = helpers[:helpers.index("  !> A static C string by pointer")]
    out.append(helpers)
    for f in fns:
        if f.fortran and f_has_options(f):
            out += f_wrapper(api, f, "with_options") + f_wrapper(api, f, "defaults")
        elif f.fortran:
            out += f_wrapper(api, f)
    out.append("end module %s" % name)
    return "\n".join(out) + "\n"


# ---- Python ctypes layer -------------------------------------------------------------------

PY_SCALAR = {"hxs_id": "ctypes.c_int64", "int32_t": "ctypes.c_int32", "int64_t": "ctypes.c_int64",
             "double": "ctypes.c_double", "size_t": "ctypes.c_size_t", "const char*": "ctypes.c_char_p",
             "void*": "ctypes.c_void_p", "hxs_progress_fn": "hxs_progress_fn"}


def py_type(api, ctype):
    ctype = api.typedefs.get(ctype, ctype)
    if ctype in PY_SCALAR:
        return PY_SCALAR[ctype]
    if ctype in api.enums or ctype == "hxs_status":
        return "ctypes.c_int32"
    if ctype.startswith("const ") and ctype.endswith("*") and ctype[6:-1] in api.structs:
        return "ctypes.POINTER(%s)" % ctype[6:-1]
    if ctype.endswith("*"):
        return "ctypes.c_void_p"
    raise ValueError("no ctypes type for " + ctype)


def py_argtypes(api, fn):
    out = []
    for a in fn.args:
        k = a.kind
        if k in ("handle", "pointer", "options"):
            out.append("ctypes.c_void_p")
        elif k == "handle_out":
            out.append("ctypes.POINTER(ctypes.c_void_p)")
        elif k == "value":
            out.append(py_type(api, a.ctype))
        elif k == "text":
            out.append("ctypes.c_char_p")
        elif k in ("array_in", "fixed_in", "fixed_out", "copy", "count", "scalar_out"):
            out.append("ctypes.POINTER(%s)" % py_type(api, a.ctype))
            if k == "copy":
                out += ["ctypes.c_int64", "ctypes.POINTER(ctypes.c_int64)"]
        elif k == "static_text_out":
            out.append("ctypes.POINTER(ctypes.c_char_p)")
        elif k == "text_out":
            out += ["ctypes.c_char_p", "ctypes.c_size_t", "ctypes.POINTER(ctypes.c_size_t)"]
        elif k in ("report", "struct_out"):
            out.append("ctypes.POINTER(%s)" % a.struct)
    return out


PY_RUNTIME = '''
class HexstructError(RuntimeError):
    """A failed hexstruct call: .status is the hxs_status code, .message the library's text."""

    def __init__(self, status, message):
        self.status = status
        self.message = message
        super().__init__("%s: %s" % (STATUS_NAMES.get(status, "HXS_ERROR_UNKNOWN"), message))


_libs = {}


def library(name="hexstruct"):
    """The loaded shared library `name` with every prototype set: $HEXSTRUCT_LIBRARY (for
    hexstruct) or $HEXSTRUCT_<NAME>_LIBRARY, else beside this file, else the system loader."""
    if name in _libs:
        return _libs[name]
    env = "HEXSTRUCT_LIBRARY" if name == "hexstruct" else "HEXSTRUCT_%s_LIBRARY" % name[10:].upper()
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.environ.get(env), os.path.join(here, "lib%s.so.0" % name),
                  os.path.join(here, "..", "..", "lib%s.so.0" % name), "lib%s.so.0" % name]
    errors = []
    for path in candidates:
        if not path:
            continue
        try:
            lib = ctypes.CDLL(path)
            break
        except OSError as e:
            errors.append(str(e))
    else:
        raise ImportError("cannot load lib%s: %s" % (name, "; ".join(errors)))
    for fname, (lib_name, restype, argtypes) in PROTOTYPES.items():
        if lib_name == name:
            f = getattr(lib, fname)
            f.restype = restype
            f.argtypes = argtypes
    _libs[name] = lib
    return lib


def check(status):
    """Raise HexstructError for a failed status."""
    if status != HXS_OK:
        raise HexstructError(status, library().hxs_last_error().decode("utf-8", "replace"))


def _dtype(ctype, np):
    return {ctypes.c_double: np.float64, ctypes.c_int32: np.int32}.get(ctype, np.int64)


def _array_in(values, ctype, width, np):
    a = np.ascontiguousarray(values, dtype=_dtype(ctype, np))
    if a.size % width:
        raise ValueError("array of %d values is not a multiple of %d" % (a.size, width))
    return a, a.size // width


def _copy(f, args, ctype, width, np):
    required = ctypes.c_int64(0)
    check(f(*args, None, 0, ctypes.byref(required)))
    out = np.empty(required.value, dtype=_dtype(ctype, np))
    if required.value:
        check(f(*args, out.ctypes.data_as(ctypes.POINTER(ctype)), required.value, ctypes.byref(required)))
    return out.reshape(-1, width) if width > 1 else out


def _text(f, args):
    required = ctypes.c_size_t(0)
    check(f(*args, None, 0, ctypes.byref(required)))
    buffer = ctypes.create_string_buffer(required.value)
    check(f(*args, buffer, required.value, ctypes.byref(required)))
    return buffer.value.decode("utf-8", "replace")


def _struct_arg(value, cls):
    """An options struct: None, a ctypes instance, or a dict of fields over the defaults."""
    if value is None:
        return None
    if isinstance(value, dict):
        s = cls()
        globals()[cls.__name__[4:] + "_init"](s)
        for k, v in value.items():
            setattr(s, k, v)
        value = s
    return ctypes.cast(ctypes.pointer(value), ctypes.c_void_p)
'''


def py_function_params(api, fn):
    """The Python parameters of py_function(fn), in order."""
    counts = count_args(fn)
    params = []
    for a in fn.args:
        if a.kind in ("handle", "pointer", "text", "array_in", "fixed_in", "struct_out"):
            params.append(a.name)
        elif a.kind == "value" and a.name not in counts:
            params.append(a.name)
        elif a.kind == "options":
            params.append("%s=None" % a.name)
    return params


def py_function_results(fn):
    """What py_function(fn) returns, in order: ("handle", subject) for a new handle, else a
    kind name."""
    out = []
    for a in fn.args:
        if a.kind == "handle_out":
            out.append(("handle", a.handle))
        elif a.kind in ("count", "scalar_out", "static_text_out", "fixed_out", "copy", "text_out", "report"):
            out.append(a.kind)
    return out


def py_function(api, fn, module):
    """A Python function per C function: handles are c_void_p values, arrays NumPy arrays,
    options None, a dict or a ctypes struct; outputs are returned (a tuple when several)."""
    counts = count_args(fn)
    params, pre, cargs, results = [], [], [], []
    for a in fn.args:
        k, n = a.kind, a.name
        if k in ("handle", "pointer"):
            params.append(n); cargs.append(n)
        elif k == "handle_out":
            pre.append("%s = ctypes.c_void_p()" % n); cargs.append("ctypes.byref(%s)" % n)
            results.append("%s.value" % n)
        elif k == "value":
            if n in counts:
                arr = next(x for x in fn.args if x.kind == "array_in" and x.count == n)
                cargs.append("%s_n" % arr.name)
            else:
                params.append(n); cargs.append(n)
        elif k == "text":
            params.append(n); cargs.append("os.fsencode(%s)" % n)
        elif k == "array_in":
            params.append(n)
            pre.append("%s_a, %s_n = _array_in(%s, %s, %d, np)" % (n, n, n, py_type(api, a.ctype), a.width))
            cargs.append("%s_a.ctypes.data_as(ctypes.POINTER(%s))" % (n, py_type(api, a.ctype)))
        elif k == "fixed_in":
            params.append(n)
            pre.append("%s_a, _ = _array_in(%s, %s, %s, np)" % (n, n, py_type(api, a.ctype), a.length))
            cargs.append("%s_a.ctypes.data_as(ctypes.POINTER(%s))" % (n, py_type(api, a.ctype)))
        elif k in ("count", "scalar_out"):
            pre.append("%s = %s()" % (n, py_type(api, a.ctype))); cargs.append("ctypes.byref(%s)" % n)
            results.append("%s.value" % n)
        elif k == "static_text_out":
            pre.append("%s = ctypes.c_char_p()" % n); cargs.append("ctypes.byref(%s)" % n)
            results.append("(%s.value or b'').decode('utf-8', 'replace')" % n)
        elif k == "fixed_out":
            pre.append("%s = np.zeros(%d)" % (n, api.count_value(a.length)))
            cargs.append("%s.ctypes.data_as(ctypes.POINTER(ctypes.c_double))" % n)
            results.append(n)
        elif k == "copy":
            results.append("@COPY")
        elif k == "text_out":
            results.append("@TEXT")
        elif k == "options":
            params.append("%s=None" % n); cargs.append("_struct_arg(%s, %s)" % (n, a.struct))
        elif k == "report":
            pre.append("%s = %s()" % (n, a.struct))
            pre.append("%s_init(%s)" % (a.struct[4:], n))
            cargs.append("ctypes.byref(%s)" % n)
            results.append(n)
        elif k == "struct_out":
            params.append(n); cargs.append("ctypes.byref(%s)" % n)
    pyname = fn.name[4:]
    lib = "library(%r)" % module.library
    out = ["def %s(%s):" % (pyname, ", ".join(params)),
           '    """%s"""' % fn.doc.split("\n")[0].replace('"""', "'''")]
    needs_np = any(a.kind in ("array_in", "fixed_in", "fixed_out", "copy") for a in fn.args)
    if needs_np:
        out.append("    import numpy as np")
    out += ["    " + p for p in pre]
    copy = next((a for a in fn.args if a.kind == "copy"), None)
    if copy:
        out.append("    %s = _copy(%s.%s, (%s), %s, %d, np)" % (
            copy.name, lib, fn.name, ", ".join(cargs) + ("," if cargs else ""), py_type(api, copy.ctype), copy.width))
        results = [copy.name if r == "@COPY" else r for r in results]
    elif any(a.kind == "text_out" for a in fn.args):
        t = next(a for a in fn.args if a.kind == "text_out")
        out.append("    %s = _text(%s.%s, (%s))" % (t.name, lib, fn.name, ", ".join(cargs) + ("," if cargs else "")))
        results = [t.name if r == "@TEXT" else r for r in results]
    elif fn.returns == "status":
        out.append("    check(%s.%s(%s))" % (lib, fn.name, ", ".join(cargs)))
    elif fn.returns == "void":
        out.append("    %s.%s(%s)" % (lib, fn.name, ", ".join(cargs)))
    elif fn.returns == "int32":
        out.append("    return %s.%s(%s)" % (lib, fn.name, ", ".join(cargs)))
    elif fn.returns == "string":
        out.append("    r = %s.%s(%s)" % (lib, fn.name, ", ".join(cargs)))
        out.append("    return None if r is None else r.decode('utf-8', 'replace')")
    if results:
        out.append("    return " + (results[0] if len(results) == 1 else "(" + ", ".join(results) + ")"))
    return out + ["", ""]


def gen_python(api):
    out = [generated_line("# %s", "python"), "# SPDX-License-Identifier: BSD-3-Clause",
           '"""The ctypes layer of hexstruct: constants, struct mirrors, prototypes and one function per C',
           "function (hxs_ prefix dropped). Handles are c_void_p values; array inputs and outputs are NumPy",
           "arrays ((n, width) for rows of several values; ids 0-based as in C); options are None",
           "(defaults), a dict of fields or the ctypes struct; failures raise HexstructError. The",
           'friendlier classes are in hexstruct.py."""',
           "import ctypes", "import os", "", ""]
    out.append("ENUMS = {}")
    for i in api.items:
        if i.kind == "enum":
            for n, v, _ in i.values:
                out.append("%s = %d" % (n, v))
            if i.name:
                out.append("ENUMS[%r] = {%s}" % (i.name, ", ".join("%r: %d" % (n, v) for n, v, _ in i.values)))
        elif i.kind == "macro" and i.name == "HXS_ID_INVALID":
            out.append("HXS_ID_INVALID = -1")
    out.append("STATUS_NAMES = {v: k for k, v in ENUMS['hxs_status'].items()}")
    out += ["", "hxs_progress_fn = ctypes.CFUNCTYPE(ctypes.c_int32, ctypes.c_double, ctypes.c_char_p, ctypes.c_void_p)",
            "", ""]
    for s in api.structs.values():
        out.append("class %s(ctypes.Structure):" % s.name)
        out.append('    """Mirrors the C struct %s."""' % s.name)
        fields = []
        for f in s.fields:
            t = py_type(api, f.ctype)
            if f.count is not None:
                t = "%s * %d" % (t, api.count_value(f.count))
            fields.append("(%r, %s)" % (f.name, t))
        out += wrap_join(fields, "    _fields_ = [", " " * 16, 110)
        out[-1] += "]"
        out += ["", ""]
    out.append("PROTOTYPES = {")
    restypes = {"status": "ctypes.c_int32", "void": "None", "int32": "ctypes.c_int32", "string": "ctypes.c_char_p"}
    for f in api.functions:
        m = api.module_of[id(f)]
        line = "    %r: (%r, %s, [%s])," % (f.name, m.library, restypes[f.returns], ", ".join(py_argtypes(api, f)))
        out += wrap_join([line], "", "        ", 200)
    out.append("}")
    out.append(PY_RUNTIME)
    out.append("")
    for f in api.functions:
        out += py_function(api, f, api.module_of[id(f)])
    out += py_handle_classes(api)
    while out[-1] == "":
        out.pop()
    return "\n".join(out) + "\n"


PY_HANDLE_BASE = '''
# ---- The calls on each handle as methods ------------------------------------------------------
# hexstruct.py's classes (Mesh, Structure, ...) derive from these and add only what is not
# one C call (options from keywords, dicts, ragged lists); they register themselves in
# HANDLE_CLASSES so that calls returning a new handle return an object of that class.

HANDLE_CLASSES = {}


def _wrap(subject, handle):
    cls = HANDLE_CLASSES.get(subject)
    return cls(handle) if cls else handle


def _raw(value):
    """A handle argument: an object of a handle class or a raw c_void_p value."""
    return value._handle if isinstance(value, HandleBase) else value


class HandleBase:
    """Owns one library handle: closed explicitly, by `with`, or when collected."""

    _subject = None  # "mesh", "structure", ...: names hxs_<subject>_destroy

    def __init__(self, handle):
        self._handle = handle

    def close(self):
        if self._handle:
            globals()["%s_destroy" % self._subject](self._handle)
            self._handle = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
'''


def py_method_name(fn, subject):
    """hxs_structure_copy_hex_ijk -> hex_ijk; hxs_mesh_get_bounding_box -> bounding_box."""
    name = fn.name[len("hxs_%s_" % subject):]
    for prefix in ("copy_", "get_"):
        if name.startswith(prefix):
            return name[len(prefix):]
    return name


def py_handle_classes(api):
    """Per handle a class of methods, one per function named hxs_<handle>_* that takes the
    handle first (destroy excepted): counts without arguments are properties; handle
    arguments accept objects; new handles come back as objects of the registered class."""
    out = PY_HANDLE_BASE.split("\n") + [""]
    for subject in api.handles:
        methods = []
        for fn in api.functions:
            if not fn.name.startswith("hxs_%s_" % subject) or not fn.args:
                continue
            first = fn.args[0]
            if first.kind != "handle" or first.handle != subject or first.mutable and fn.returns == "void":
                continue
            params = py_function_params(api, fn)[1:]
            name = py_method_name(fn, subject)
            call = "%s(%s)" % (fn.name[4:], ", ".join(["self._handle"] + [
                "_raw(%s)" % p if p in [a.name for a in fn.args if a.kind == "handle"] else p.split("=")[0]
                for p in params]))
            doc = " ".join(fn.doc.split("\n")).replace('"""', "'''").replace("\\", "\\\\")
            outs = py_function_results(fn)
            if name.startswith("num_") and not params and outs == ["count"]:
                doc = doc.replace('"', "'")
                methods += ["    %s = property(lambda self: %s," % (name, call)]
                lines = textwrap.wrap(doc, 100 - 30)
                methods += ['                  doc="%s"' % lines[0] if len(lines) == 1 else
                            '                  doc="%s "' % lines[0]]
                methods += ['                      "%s%s"' % (l, "" if i == len(lines) - 2 else " ")
                            for i, l in enumerate(lines[1:])]
                methods[-1] += ")"
                methods.append("")
                continue
            lines = textwrap.wrap(doc, 92)
            methods += ["    def %s(%s):" % (name, ", ".join(["self"] + params))]
            methods += ['        """' + lines[0] + ('"""' if len(lines) == 1 else "")]
            if len(lines) > 1:
                methods += ["        " + l for l in lines[1:]]
                methods[-1] += '"""'
            wrapped = [("_wrap(%r, r[%d])" % (k[1], i) if isinstance(k, tuple) else "r[%d]" % i)
                       for i, k in enumerate(outs)]
            if len(outs) == 1 and isinstance(outs[0], tuple):
                methods.append("        return _wrap(%r, %s)" % (outs[0][1], call))
            elif any(isinstance(k, tuple) for k in outs):
                methods += ["        r = %s" % call, "        return (%s)" % ", ".join(wrapped)]
            else:
                methods.append("        return %s" % call)
            methods.append("")
        cls = "".join(w.capitalize() for w in subject.split("_")) + "Calls"
        out += ["", "class %s(HandleBase):" % cls,
                '    """The calls on a hxs_%s_t as methods (hxs_%s_, copy_ and get_ dropped)."""' % (subject, subject),
                "", '    _subject = "%s"' % subject, ""] + methods
    return out + [""]



# ---- layout checks ---------------------------------------------------------------------------

def header_structs(api, mods):
    return [i for m in mods for i in m.items if i.kind == "struct"]


def gen_layout_c(api, header, mods):
    out = [generated_line("/* %s */", "layout"), "/* SPDX-License-Identifier: BSD-3-Clause */",
           "/* Prints every public struct's size and field offsets/sizes, one \"struct field offset size\"",
           " * line each, for tests/capi/check_layouts.py to compare with Fortran and ctypes. */",
           "#include <stddef.h>", "#include <stdio.h>", ""]
    out.append('#include "hexstruct/%s.h"' % header)
    out += ["", "#define FIELD(s, f) printf(\"%s %s %zu %zu\\n\", #s, #f, offsetof(s, f), sizeof(((s*)0)->f))",
            "", "int main(void) {"]
    for s in header_structs(api, mods):
        out.append('  printf("%%s - 0 %%zu\\n", "%s", sizeof(%s));' % (s.name, s.name))
        for f in s.fields:
            out.append("  FIELD(%s, %s);" % (s.name, f.name))
    out += ["  return 0;", "}"]
    return "\n".join(out) + "\n"


def gen_layout_fortran(api, header, mods):
    out = [generated_line("! %s", "layout"), "! SPDX-License-Identifier: BSD-3-Clause",
           "! Prints the Fortran mirrors' sizes and field offsets/sizes, as tests/capi/api_layout.c.",
           "program api_layout", "  use, intrinsic :: iso_c_binding"]
    out.append("  use hexstruct" if header == "hexstruct" else "  use hexstruct_" + header)
    out += ["  implicit none"]
    for s in header_structs(api, mods):
        out.append("  type(%s), target :: v_%s" % (s.name, s.name))
    for s in header_structs(api, mods):
        out.append('  print "(a, 1x, a, 1x, i0, 1x, i0)", "%s", "-", 0, c_sizeof(v_%s)' % (s.name, s.name))
        for f in s.fields:
            first = "v_%s%%%s(1)" % (s.name, f.name) if f.count is not None else "v_%s%%%s" % (s.name, f.name)
            out.append('  print "(a, 1x, a, 1x, i0, 1x, i0)", "%s", "%s", &' % (s.name, f.name))
            out.append("    transfer(c_loc(%s), 0_c_intptr_t) - &" % first)
            out.append("    transfer(c_loc(v_%s), 0_c_intptr_t), &" % s.name)
            out.append("    c_sizeof(v_%s%%%s)" % (s.name, f.name))
    out.append("end program api_layout")
    return "\n".join(out) + "\n"


# ---- CMocka argument tests -------------------------------------------------------------------

class CArgs:
    """Builds the declarations and the call of one function for one test variant."""

    def __init__(self, api, fn, variant):
        self.api, self.fn, self.variant = api, fn, variant
        self.decls, self.call, self.after = [], [], []
        self.build()

    def build(self):
        v = self.variant
        full = len(v) > 2 and v[2] == "full"  # ("nan", name, "full"): with a buffer that fits
        v = v[:2]
        for a in self.fn.args:
            k, n = a.kind, a.name
            if k == "handle":
                if v == ("null", n):
                    self.call.append("NULL")
                elif v == ("stale", n):
                    self.call.append("(%shxs_%s_t*)(void*)stale_bytes" % ("" if a.mutable else "const ", a.handle))
                else:
                    self.call.append("fx.%s" % a.handle)
            elif k == "handle_out":
                self.decls.append("hxs_%s_t* %s = (hxs_%s_t*)(void*)stale_bytes;" % (a.handle, n, a.handle))
                if v == ("null", n):
                    self.call.append("NULL")
                else:
                    self.call.append("&" + n)
                    self.after.append("if (status == HXS_OK) hxs_%s_destroy(%s); else assert_null(%s);"
                                      % (a.handle, n, n))
            elif k == "value":
                if v == ("bad", n):
                    self.call.append("(%s)%s" % (a.ctype, "9999" if self.api.is_enum(a.ctype) else "((hxs_id)1 << 40)"
                                                 if a.ctype == "hxs_id" else "999999"))
                elif v == ("nan", n):
                    self.call.append("(double)NAN")
                elif a.test is not None:
                    self.call.append(a.test)
                elif self.api.is_enum(a.ctype):
                    self.call.append(self.api.enums[a.ctype].values[0][0])
                else:
                    self.call.append("0")
            elif k == "text":
                if v == ("missing", n):
                    test = a.test or '"api_args.tmp"'
                    ext = test[test.rfind("."):].rstrip('"') if "." in test else ""
                    where = "/no-such-file" if a.file == "read" else "/no-such-folder/file"
                    self.call.append('HXS_TEST_OUTPUT_DIR "%s%s"' % (where, ext))
                else:
                    self.call.append("NULL" if v == ("null", n) else (a.test or '"api_args.tmp"'))
            elif k in ("array_in", "fixed_in"):
                pool = "api_doubles" if a.ctype == "double" else "api_ids"
                if v == ("nan", n):
                    pool = "api_nans"
                self.call.append("NULL" if v == ("null", n) else pool)
            elif k in ("count", "scalar_out", "static_text_out", "fixed_out"):
                t = {"static_text_out": "const char*"}.get(k, getattr(a, "ctype", "double"))
                if k == "fixed_out":
                    self.decls.append("%s %s[%d];" % (a.ctype, n, self.api.count_value(a.length)))
                    self.call.append("NULL" if v == ("null", n) else n)
                else:
                    self.decls.append("%s %s = 0;" % (t, n))
                    self.call.append("NULL" if v == ("null", n) else "&" + n)
            elif k == "copy":
                self.decls.append("%s* buffer = NULL;" % a.ctype)
                self.decls.append("hxs_id required = -7;")
                if v == ("null", n):
                    self.call += ["NULL", "0", "NULL"]
                elif v[0] in ("small", "full") or full:
                    self.call += ["buffer", "capacity", "&required"]
                else:
                    self.call += ["NULL", "0", "&required"]
            elif k == "text_out":
                self.decls.append("char* buffer = NULL;")
                self.decls.append("size_t required = 0;")
                if v == ("null", n):
                    self.call += ["NULL", "0", "NULL"]
                elif v[0] in ("small", "full") or full:
                    self.call += ["buffer", "(size_t)capacity", "&required"]
                else:
                    self.call += ["NULL", "0", "&required"]
            elif k == "options":
                self.decls.append("%s %s;" % (a.struct, n))
                self.decls.append("%s_init(&%s);" % (a.struct, n))
                if v == ("size0", n):
                    self.decls.append("%s.struct_size = 0;" % n)
                    self.call.append("&" + n)
                elif v == ("sizebig", n):
                    self.decls.append("%s.struct_size = sizeof(%s) + 64;" % (n, a.struct))
                    self.call.append("&" + n)
                elif v == ("cancel", n):
                    self.decls.append("%s.progress = api_cancel;" % n)
                    self.call.append("&" + n)
                else:
                    self.call.append("NULL")
            elif k == "report":
                self.decls.append("%s %s;" % (a.struct, n))
                self.decls.append("%s_init(&%s);" % (a.struct, n))
                if v == ("size0", n):
                    self.decls.append("%s.struct_size = 0;" % n)
                elif v == ("sizebig", n):
                    self.decls.append("%s.struct_size = sizeof(%s) + 64;" % (n, a.struct))
                self.call.append("NULL" if v == ("null", n) else "&" + n)
            elif k in ("struct_out", "pointer"):
                self.call.append("NULL")

    def expr(self):
        return "%s(%s)" % (self.fn.name, ", ".join(self.call))


def c_test_variants(api, fn):
    out = []
    for a in fn.args:
        k, n = a.kind, a.name
        if k == "handle":
            out += [(("null", n), "HXS_ERROR_INVALID_HANDLE"), (("stale", n), "HXS_ERROR_INVALID_HANDLE")]
        elif k in ("handle_out", "count", "scalar_out", "static_text_out", "fixed_out", "text", "array_in",
                   "fixed_in", "report", "copy", "text_out"):
            if not (k == "array_in"):
                out.append((("null", n), "HXS_ERROR_INVALID_ARGUMENT"))
        if k in ("options", "report"):
            out += [(("size0", n), "HXS_ERROR_VERSION_MISMATCH"), (("sizebig", n), "HXS_ERROR_VERSION_MISMATCH")]
        if k == "value" and (api.is_enum(a.ctype) or a.index):
            out.append((("bad", n), "HXS_ERROR_OUT_OF_RANGE"))
        if k in ("value", "array_in", "fixed_in") and getattr(a, "nan", None):
            out.append((("nan", n), "HXS_OK" if a.nan == "OK" else "HXS_ERROR_" + a.nan))
        if k == "text" and a.file:
            out.append((("missing", n), "HXS_ERROR_IO"))
        if k == "options" and a.cancel is not False and any(
                f.name == "progress" for f in api.structs[a.struct].fields):
            out.append((("cancel", n), "HXS_ERROR_CANCELLED"))
        if k in ("copy", "text_out"):
            out.append((("small", n), "HXS_ERROR_BUFFER_TOO_SMALL"))
    return out


def gen_args_test(api, header, mods):
    out = [generated_line("/* %s */", "tests"), "/* SPDX-License-Identifier: BSD-3-Clause */",
           "/* Per-function argument tests from the API description: NULL and stale handles, NULL",
           " * outputs, unknown enum values and indices, struct_size 0 and too large, the size",
           " * query / too-small buffer protocol (status, required size, buffer untouched), NaN",
           " * inputs, a progress callback that cancels (no output) and missing files or folders. */",
           "#include <math.h>", "#include <setjmp.h>", "#include <stdarg.h>", "#include <stddef.h>",
           "#include <stdint.h>", "#include <stdlib.h>", "#include <string.h>", "", "#include <cmocka.h>", ""]
    out += ['#include "hexstruct/%s.h"' % h for h in sorted({"hexstruct", header})]
    out += ["",
            "/* Bytes that look like a destroyed handle (its magic tag cleared). */",
            "static uint64_t stale_bytes[64];",
            "static double api_doubles[256];",
            "static double api_nans[256];",
            "static hxs_id api_ids[256];",
            "",
            "/* A progress callback that cancels at its first call. */",
            "static int32_t api_cancel(double fraction, const char* stage, void* user_data) {",
            "  (void)fraction;", "  (void)stage;", "  (void)user_data;", "  return 1;", "}",
            "",
            "static struct {"]
    for h in api.handles:
        out.append("  hxs_%s_t* %s;" % (h, h))
    out += ["} fx;", "",
            "static int setup(void** state) {",
            "  (void)state;",
            "  memset(&fx, 0, sizeof fx);",
            "  for (size_t k = 0; k < sizeof api_nans / sizeof api_nans[0]; ++k) api_nans[k] = NAN;",
            '  if (hxs_mesh_read(HXS_TEST_DATA_DIR "/examples/grid_2x2x2.vtk", NULL, &fx.mesh) != HXS_OK) return -1;',
            "  if (hxs_structure_extract(fx.mesh, NULL, &fx.structure) != HXS_OK) return -1;",
            "#if HXS_EXPECT_SURFACES",
            '  if (hxs_surface_read(HXS_TEST_DATA_DIR "/cube.off", &fx.surface) != HXS_OK) return -1;',
            "#endif",
            "  return 0;", "}", "",
            "static int teardown(void** state) {", "  (void)state;"]
    for h in api.handles:
        out.append("  hxs_%s_destroy(fx.%s);" % (h, h))
    out += ["  return 0;", "}", ""]
    tests = []
    for fn in api.functions:
        if api.module_of[id(fn)] not in mods:
            continue
        if fn.returns != "status" or not fn.tests:
            continue
        handles = [a.handle for a in fn.args if a.kind == "handle"]
        for variant, expected in c_test_variants(api, fn):
            name = "%s__%s_%s" % (fn.name, variant[0], variant[1])
            tests.append(name)
            ca = CArgs(api, fn, variant)
            out.append("static void %s(void** state) {" % name)
            out.append("  hxs_status status;")
            out += ["  " + d for d in ca.decls]
            out.append("  (void)state;")
            for d in ca.decls:
                if d.endswith(";") and "=" in d.split("(")[0] or (d.count(" ") == 1 and d.endswith(";")
                                                                and "(" not in d):
                    var = d.split("=")[0].split()[-1].strip(";").split("[")[0].lstrip("*")
                    out.append("  (void)%s;" % var)
            for h in sorted(set(handles)):
                out.append("  if (!fx.%s) skip();" % h)
            copy_out = next((a for a in fn.args if a.kind in ("copy", "text_out")), None)
            if variant[0] in ("nan", "cancel") and copy_out:
                # A size query computes nothing: the input must be refused (or the call
                # cancelled) when the values are asked for, with the buffer left untouched.
                q = CArgs(api, fn, ("query", copy_out.name))
                ca = CArgs(api, fn, variant + ("full",))
                elem = "char" if copy_out.kind == "text_out" else copy_out.ctype
                out += ["  {", "    hxs_id capacity;", "    size_t k;",
                        "    assert_int_equal(%s, HXS_OK);" % q.expr(),
                        "    capacity = (hxs_id)required;",
                        "    buffer = (%s*)malloc(((size_t)required + 1) * sizeof(%s));" % (elem, elem),
                        "    assert_non_null(buffer);",
                        "    memset(buffer, 0x5a, ((size_t)required + 1) * sizeof(%s));" % elem,
                        "    status = %s;" % ca.expr(),
                        "    assert_int_equal(status, %s);" % expected]
                if expected != "HXS_OK":
                    out += ["    for (k = 0; k < ((size_t)required + 1) * sizeof(%s); ++k)" % elem,
                            "      assert_int_equal(((unsigned char*)buffer)[k], 0x5a);",
                            "    assert_true(hxs_last_error()[0] != '\\0');"]
                else:
                    out.append("    (void)k;")
                out += ["    free(buffer);", "  }", "}", ""]
                continue
            if variant[0] in ("small", "full"):
                copy = next(a for a in fn.args if a.kind in ("copy", "text_out") and a.name == variant[1])
                q = CArgs(api, fn, ("query", copy.name))
                elem = "char" if copy.kind == "text_out" else copy.ctype
                out += ["  {", "    hxs_id capacity;", "    size_t k;",
                        "    assert_int_equal(%s, HXS_OK);" % q.expr(),
                        "    if (required == 0) skip();",
                        "    capacity = (hxs_id)required - 1;",
                        "    buffer = (%s*)malloc(((size_t)required + 1) * sizeof(%s));" % (elem, elem),
                        "    assert_non_null(buffer);",
                        "    memset(buffer, 0x5a, ((size_t)required + 1) * sizeof(%s));" % elem,
                        "    {", "      const hxs_id before = (hxs_id)required;",
                        "      status = %s;" % ca.expr(),
                        "      assert_int_equal(status, %s);" % expected,
                        "      assert_true((hxs_id)required == before);", "    }",
                        "    for (k = 0; k < ((size_t)required + 1) * sizeof(%s); ++k)" % elem,
                        "      assert_int_equal(((unsigned char*)buffer)[k], 0x5a);",
                        "    assert_true(hxs_last_error()[0] != '\\0');",
                        "    capacity = (hxs_id)required;",
                        "    assert_int_equal(%s, HXS_OK);" % ca.expr(),
                        "    free(buffer);", "  }", "}", ""]
                continue
            out.append("  status = %s;" % ca.expr())
            out.append("  assert_int_equal(status, %s);" % expected)
            if expected != "HXS_OK":
                out.append("  assert_true(hxs_last_error()[0] != '\\0');")
            out += ["  " + x for x in ca.after]
            out += ["}", ""]
    out += ["int main(void) {", "  const struct CMUnitTest tests[] = {"]
    out += ["    cmocka_unit_test(%s)," % t for t in tests]
    out += ["  };", "  return cmocka_run_group_tests(tests, setup, teardown);", "}"]
    return "\n".join(out) + "\n"


# ---- capi/src: struct defaults and shipped sizes ------------------------------------------

def versions_of(s):
    """The releases whose layout of struct s differs: each release that added a field or
    after which an array changed its length."""
    vs = {f.since for f in s.fields if f.name != "struct_size"} | {s.since}
    for f in s.fields:
        vs |= set(f.shipped_counts)
    vs = sorted(vs, key=ver)
    # An array longer today than in the latest listed release: today's layout is the next one.
    if translated(s, vs[-1]):
        vs.append("%d.%d" % (ver(vs[-1])[0], ver(vs[-1])[1] + 1))
    return [v for v in vs if ver(v) >= ver(s.since)]


def ver(v):
    return tuple(map(int, v.split(".")))


def count_in(f, v):
    """The array length of field f in release v (None for scalars)."""
    older = [k for k in f.shipped_counts if ver(k) >= ver(v)]
    return f.shipped_counts[min(older, key=ver)] if older else f.count


def fields_in(s, v):
    """(field, array length) of struct s as release v laid it out."""
    return [(f, count_in(f, v)) for f in s.fields if ver(f.since) <= ver(v)]


def translated(s, v):
    """True when release v's struct is not a prefix of today's (an array was longer or shorter)."""
    return any(n != f.count for f, n in fields_in(s, v))


def old_layouts(s):
    """The releases whose struct s a caller may hold and that need a mirror: every earlier
    release for options/report structs; for plain structs (elements of a caller's array,
    sized by the version of the struct that points at them) every earlier layout."""
    return versions_of(s)[:-1]


def c_mirror(s, v, name, indent=""):
    out = ["%sstruct %s {" % (indent, name)]
    for f, n in fields_in(s, v):
        out.append("%s  %s %s%s;" % (indent, f.ctype, f.name, "[%s]" % n if n is not None else ""))
    return out


def gen_capi_structs(api, header, mods):
    """The _init functions (defaults from the description) and, per options/report struct, the
    sizes every release has shipped, so the library accepts older callers' structs."""
    out = [generated_line("// %s", "capi"), "// SPDX-License-Identifier: BSD-3-Clause",
           "// The options/report structs' _init functions (every default as described) and the",
           "// struct sizes each release shipped (hxs::capi::shipped_sizes), read by guard.hpp.",
           "#pragma once", "#include <cstddef>", "#include <cstring>", ""]
    out.append('#include "hexstruct/%s.h"' % header)
    if header != "hexstruct":
        out.append('#include "../api_structs.hpp"')
    if header == "hexstruct":
        out += ["", "// The size of struct T up to and including field F, padded as the compiler pads T.",
                "#define HXS_SIZE_THROUGH(T, F) \\",
                "  ((offsetof(T, F) + sizeof(((T*)0)->F) + alignof(T) - 1) / alignof(T) * alignof(T))"]
    out += ["", "namespace hxs::capi {", ""]
    if header == "hexstruct":
        out += ["struct ShippedSize {", "  const char* version;", "  size_t size;", "};", ""]
    for st in header_structs(api, mods):
        # Older layouts that are not a prefix of today's (and every older plain struct, whose
        # stride in a caller's array is its whole size) get a mirror <name>_<major>_<minor>.
        for v in old_layouts(st):
            if st.role == "plain" or translated(st, v):
                mirror = "%s_%s" % (st.name, v.replace(".", "_"))
                out.append("// %s as release %s laid it out." % (st.name, v))
                out += c_mirror(st, v, mirror)
                out += ["};", ""]
        if st.role not in ("options", "report"):
            continue
        entries = []
        for v in versions_of(st):
            if translated(st, v):
                if st.role != "report":
                    raise SystemExit("%s: shipped_counts are supported for report structs only" % st.name)
                entries.append("{\"%s\", sizeof(%s_%s)}" % (v, st.name, v.replace(".", "_")))
                continue
            last = [f for f in st.fields if ver(f.since) <= ver(v)][-1]
            entries.append("{\"%s\", HXS_SIZE_THROUGH(%s, %s)}" % (v, st.name, last.name))
        out.append("inline const ShippedSize* shipped_sizes(const %s*, size_t* count) {" % st.name)
        out.append("  static const ShippedSize sizes[] = {%s};" % ", ".join(entries))
        out.append("  *count = sizeof sizes / sizeof sizes[0];")
        out.append("  return sizes;")
        out.append("}")
        out.append("")
        olds = [v for v in versions_of(st) if translated(st, v)]
        if olds:
            out.append("// A caller holding an older %s of another layout gets each field it knows," % st.name)
            out.append("// arrays cut to their old length. False when the caller's struct is today's prefix.")
            out.append("inline bool write_older_layout(%s* report, const %s& full) {" % (st.name, st.name))
            for v in olds:
                mirror = "%s_%s" % (st.name, v.replace(".", "_"))
                out.append("  if (report->struct_size == sizeof(%s)) {" % mirror)
                out.append("    %s old;" % mirror)
                out.append("    old.struct_size = report->struct_size;")
                for f, n in fields_in(st, v):
                    if f.name == "struct_size":
                        continue
                    if n is None:
                        out.append("    old.%s = full.%s;" % (f.name, f.name))
                    else:
                        out.append("    std::memcpy(old.%s, full.%s, sizeof old.%s);" % (f.name, f.name, f.name))
                out.append("    std::memcpy(static_cast<void*>(report), &old, sizeof old);")
                out.append("    return true;")
                out.append("  }")
            out.append("  return false;")
            out.append("}")
            out.append("")
    out += ["}  // namespace hxs::capi", ""]
    return "\n".join(out) + "\n"


def gen_capi_init(api, header, mods):
    out = [generated_line("// %s", "capi"), "// SPDX-License-Identifier: BSD-3-Clause",
           "// The _init functions of the options and report structs: struct_size and every default.",
           '#include "api_structs.hpp"' if header == "hexstruct" else '#include "../api_structs.hpp"',
           "" if header == "hexstruct" else '#include "api_structs_%s.hpp"' % header, 'extern "C" {', ""]
    for st in header_structs(api, mods):
        if st.role not in ("options", "report"):
            continue
        arg = "options" if st.role == "options" else "report"
        out.append("void %s_init(%s* %s) {" % (st.name, st.name, arg))
        out.append("  if (!%s) return;" % arg)
        out.append("  std::memset(%s, 0, sizeof(*%s));" % (arg, arg))
        out.append("  %s->struct_size = sizeof(*%s);" % (arg, arg))
        for f in st.fields:
            if f.default not in (None, "0", "NULL") and f.count is None:
                out.append("  %s->%s = %s;" % (arg, f.name, f.default))
        out.append("}")
        out.append("")
    out.append('}  // extern "C"')
    return "\n".join(out) + "\n"


def gen_old_structs(api, header, mods):
    """Each options/report struct as every earlier release shipped it (tests of old callers)."""
    out = [generated_line("/* %s */", "tests"), "/* SPDX-License-Identifier: BSD-3-Clause */",
           "/* The options, report and array-element structs as older releases shipped them,",
           " * <name>_<major>_<minor>, so tests can build callers against an older struct. */",
           "#ifndef HEXSTRUCT_API_OLD_STRUCTS_%s_H" % header.upper(), "#define HEXSTRUCT_API_OLD_STRUCTS_%s_H" % header.upper(), ""]
    out.append('#include "hexstruct/%s.h"' % header)
    out.append("")
    for st in header_structs(api, mods):
        if st.role not in ("options", "report", "plain"):
            continue
        for v in old_layouts(st):
            name = "%s_%s" % (st.name, v.replace(".", "_"))
            out += ["typedef " + line if i == 0 else line for i, line in enumerate(c_mirror(st, v, name))]
            out.append("} %s;" % name)
            out.append("")
    out.append("#endif")
    return "\n".join(out) + "\n"


# ---- driver ------------------------------------------------------------------------------

def outputs(api):
    files = {}
    for header in sorted({m.header for m in api.modules}):
        mods = [m for m in api.modules if m.header == header]
        files["capi/include/hexstruct/%s.h" % header] = gen_header(api, header, mods)
        fname = "hexstruct" if header == "hexstruct" else "hexstruct_" + header
        files["bindings/fortran/%s.f90" % fname] = gen_fortran(api, header, mods)
        # Per header: the tests link that header's library; capi/src/<header>/ holds the other
        # libraries' generated pieces (capi/src/*.cpp is libhexstruct alone).
        sfx = "" if header == "hexstruct" else "_" + header
        src = "capi/src/" if header == "hexstruct" else "capi/src/%s/" % header
        files["tests/capi/api_layout%s.c" % sfx] = gen_layout_c(api, header, mods)
        files["tests/capi/api_layout%s.f90" % sfx] = gen_layout_fortran(api, header, mods)
        files["tests/capi/api_args%s_test.c" % sfx] = gen_args_test(api, header, mods)
        files["tests/capi/api_old_structs%s.h" % sfx] = gen_old_structs(api, header, mods)
        files[src + "api_structs%s.hpp" % sfx] = gen_capi_structs(api, header, mods)
        files[src + "api_structs_init.cpp"] = gen_capi_init(api, header, mods)
    files["bindings/python/hexstruct_capi.py"] = gen_python(api)
    return files


def main(argv):
    modules, vocab = load()
    api = Api(modules, vocab)
    files = outputs(api)
    check = "--check" in argv
    stale = []
    for rel, text in files.items():
        path = os.path.join(ROOT, rel)
        old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
        if old == text:
            continue
        stale.append(rel)
        if not check:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
    if check and stale:
        print("stale generated files (run %s): %s" % (GENERATOR, " ".join(stale)))
        return 1
    if not check:
        print("generated: " + (" ".join(stale) if stale else "nothing changed"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compare every public struct's size and field offsets/sizes as C sees them (offsetof/sizeof,
printed by api_layout_c), as the Fortran mirrors see them (c_loc/c_sizeof, api_layout_fortran)
and as the ctypes mirrors of bindings/python/hexstruct_capi.py see them.
usage: check_layouts.py PYTHON_BINDING_DIR C_PROGRAM [FORTRAN_PROGRAM]"""
import subprocess
import sys

sys.path.insert(0, sys.argv[1])
import hexstruct_capi  # noqa: E402  (no library is loaded for the mirrors)


def table(program):
    rows = {}
    for line in subprocess.run([program], check=True, capture_output=True, text=True).stdout.split("\n"):
        if line.strip():
            struct, field, offset, size = line.split()
            rows[(struct, field)] = (int(offset), int(size))
    return rows


c = table(sys.argv[2])
py = {}
for (struct, field) in c:
    cls = getattr(hexstruct_capi, struct)
    py[(struct, field)] = (0, __import__("ctypes").sizeof(cls)) if field == "-" else \
        (getattr(cls, field).offset, getattr(cls, field).size)
tables = {"ctypes": py}
if len(sys.argv) > 3:
    tables["Fortran"] = table(sys.argv[3])
bad = 0
for name, t in tables.items():
    if set(t) != set(c):
        print("%s mirrors other fields than C: %s" % (name, sorted(set(t) ^ set(c))))
        bad += 1
    for key, want in sorted(c.items()):
        if key in t and t[key] != want:
            print("%s %s.%s: offset/size %s, C has %s" % (name, key[0], key[1], t[key], want))
            bad += 1
structs = len({s for s, _ in c})
print("%d structs, %d fields compared against %s: %s" % (structs, len(c) - structs, ", ".join(tables),
                                                        "ok" if not bad else "%d differences" % bad))
sys.exit(1 if bad else 0)

# SPDX-License-Identifier: BSD-3-Clause
# Basic types, status codes, versions, errors, optional parts.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 0

section("Basic types, status codes, versions, errors",
        "Status values are pinned forever; new ones are appended.")

typedef("hxs_id", "int64_t", "Every id and count; fixed at 64 bits forever.")
macro("HXS_ID_INVALID", "((hxs_id)-1)", "\"none\" for an id")

enum("hxs_status", "Status of every fallible call; HXS_OK is 0, values pinned.", [
    ("HXS_OK", 0, ""),
    ("HXS_ERROR_INVALID_ARGUMENT", 1, ""),
    ("HXS_ERROR_INVALID_HANDLE", 2, ""),
    ("HXS_ERROR_OUT_OF_RANGE", 3, ""),
    ("HXS_ERROR_BUFFER_TOO_SMALL", 4, ""),
    ("HXS_ERROR_OUT_OF_MEMORY", 5, ""),
    ("HXS_ERROR_INVALID_MESH", 6, ""),
    ("HXS_ERROR_FORMAT", 7, ""),
    ("HXS_ERROR_IO", 8, ""),
    ("HXS_ERROR_NOT_CONVERGED", 9, ""),
    ("HXS_ERROR_UNSUPPORTED", 10, "the part was compiled out"),
    ("HXS_ERROR_VERSION_MISMATCH", 11, ""),
    ("HXS_ERROR_CANCELLED", 12, ""),
    ("HXS_ERROR_INTERNAL", 13, ""),
])

callback("hxs_progress_fn",
         "Progress callback: fraction in [0,1], a stage name valid during the call. Return non-zero\n"
         "to cancel: the operation stops at its next check and returns HXS_ERROR_CANCELLED with no\n"
         "partial output. Must return normally and must not call back into the same handle.",
         "int32_t", [("double", "fraction"), ("const char*", "stage"), ("void*", "user_data")])

function("hxs_version", "The library's version as major*10000 + minor*100 + patch; compare with HXS_VERSION.",
         returns="int32", threads="any")
function("hxs_version_string", "The library's version as \"major.minor.patch\".",
         returns="string", ownership="static storage", threads="any")
function("hxs_status_string",
         "A static, never NULL, English name of a status (\"HXS_ERROR_FORMAT\"); unknown codes give\n"
         "\"HXS_ERROR_UNKNOWN\".",
         [Value("hxs_status", "status", "any value")], returns="string", ownership="static storage", threads="any")
function("hxs_last_error",
         "The calling thread's message for its latest failed call, \"\" if none.",
         returns="string", ownership="library-owned; valid until the same thread's next failing call (success\n"
         "leaves it alone)", threads="any (the message is thread-local)")
function("hxs_free",
         "Release an array the library allocated (none of the 0.1 calls does; reserved so that a\n"
         "DLL's heap is never freed with the caller's free()). NULL is a no-op.",
         [Pointer("pointer", "what the library allocated, or NULL")], returns="void", threads="any")

enum("hxs_feature", "Optional parts of the library, compiled in or out at build time.", [
    ("HXS_FEATURE_VTU", 1, ".vtu writing (the VTK part); .vtu reading is always built"),
    ("HXS_FEATURE_SURFACES", 2, "OFF/OBJ/STL/PLY triangle surfaces (always built since 0.2: our own readers)"),
    ("HXS_FEATURE_EXODUS", 3, "Exodus II reading and writing (libexodusii)"),
    ("HXS_FEATURE_CGNS", 4, "CGNS reading and writing (libcgns)"),
    ("HXS_FEATURE_STUDY_EIGENVALUES", 5, "FEM eigenvalues of the metric study (the Spectra part)"),
])

function("hxs_has_feature",
         "1 if the optional part is compiled in, 0 if not or unknown. A call that needs a missing\n"
         "part returns HXS_ERROR_UNSUPPORTED.",
         [Value("hxs_feature", "feature", "an HXS_FEATURE_* value; unknown values give 0")], returns="int32",
         threads="any")

function("hxs_set_error",
         "Record `message` as the calling thread's last error and return `status`: for bindings\n"
         "(Fortran, Python) that refuse an argument themselves, so that hxs_last_error() explains\n"
         "every failed call the same way.", [
             Value("hxs_status", "status", "the status to return"),
             Text("message", "UTF-8 text; NULL or \"\" records \"unknown error\""),
         ], returns="status", threads="any (the message is thread-local)", tests=False,
         return_doc="status, unchanged (the call itself cannot fail)")

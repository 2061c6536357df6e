# SPDX-License-Identifier: BSD-3-Clause
# Align: fewer base-complex components by aligning misaligned singularities (dissertation ch. 5).
import importlib.util
import os

import hexstruct_api
from hexstruct_api import *


def _optimize_description():
    """optimize.py's field and status lists, shared with hxs_remesh: executed on its own and its
    registrations dropped again (optimize.py registers itself), so the lists live in one place
    whatever order the generator loads the files in."""
    start = len(hexstruct_api.ITEMS)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "optimize.py")
    spec = importlib.util.spec_from_file_location("hxs_api_optimize_lists", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    del hexstruct_api.ITEMS[start:]
    return module


_optimize = _optimize_description()
OPTIMIZE_FIELDS = _optimize.OPTIMIZE_FIELDS
QUALITY_REPORT_FIELDS = _optimize.QUALITY_REPORT_FIELDS
OPERATION_STATUSES = _optimize.OPERATION_STATUSES

HEADER = "hexstruct"
ORDER = 66

section("Align",
        "Alignment keeps the singularity graph and removes the components that misaligned\n"
        "singularities create. A misalignment candidate is a base-complex sheet between two face\n"
        "sheets whose singular edges are not aligned with each other; correcting it replaces the\n"
        "two face sheets by one zig-zag face sheet through the candidate's components, whose corners\n"
        "keep every singular edge in place, so the neighbouring components grow into the sheet's\n"
        "space and the singular edges of both sides end up on one separation surface. Candidates\n"
        "are ranked by W = G + N_B' (G = A + 6 T^2: A the quads of a face sheet, T its thickness;\n"
        "N_B' the component count the correction leaves, learnt on a coarse copy of the\n"
        "base-complex), corrected one by one, each result checked (singularity graph equal to the\n"
        "input's, every component a cuboid, boundary within max_boundary_distance of the input's\n"
        "surface; else the next candidate is tried) until none is left or max_corrections are done. The\n"
        "corrected mesh is then re-parameterised to target_hexes hexes over its base-complex and\n"
        "optimised as hxs_remesh() does. Results are the same for any thread count.")

struct("hxs_align_options", "Options for hxs_align().", [
    field("hxs_id", "max_corrections", "p: corrections at most, >= -1; -1 (default) = until no candidate is left",
          default="-1"),
    field("hxs_id", "target_hexes", "N_H, the element count to aim at, >= 0; 0 (default) = the input's", default="0"),
    field("int64_t", "seed", "for configuration choices the constraints leave open; any value; default 1", default="1"),
    field("double", "max_boundary_distance",
          "a correction is taken only if the corrected mesh's boundary stays this close to the input\n"
          "surface, relative to its bounding-box diagonal, >= 0; 0 = no limit; default 0.01", default="0.01"),
    field("int32_t", "optimize", "1 (default): optimise the re-parameterised mesh; 0: return it as laid", default="1"),
] + OPTIMIZE_FIELDS, since="0.2")

struct("hxs_align_report",
       "What hxs_align() did. Set struct_size (hxs_align_report_init) before the call; it is filled\n"
       "also when the call returns HXS_ERROR_NOT_CONVERGED. \"before\" is the re-parameterised mesh\n"
       "before optimisation; hausdorff_relative is measured against the input's boundary.", [
           field("hxs_id", "candidates", "misalignment candidates detected in the input"),
           field("hxs_id", "corrections", "candidates corrected"),
           field("hxs_id", "components_before", "base-complex components of the input"),
           field("hxs_id", "components_after", "of the result, extracted anew"),
           field("hxs_id", "singular_edges_before", "singular edges of the input"),
           field("hxs_id", "singular_edges_after", "of the result"),
           field("int32_t", "singularity_graph_unchanged", "1 when the result's singularity graph equals the input's"),
           field("hxs_id", "hexes", "of the result"),
       ] + QUALITY_REPORT_FIELDS, role="report", since="0.2")

function("hxs_align",
         "Align a hex mesh's singularities: fewer base-complex components, the same singularity graph\n"
         "(dissertation ch. 5), re-parameterised to about target_hexes hexes and optimised.",
         [Handle("mesh", doc="a manifold mesh whose base-complex components are all topological cubes"),
          Options("hxs_align_options"), HandleOut("mesh"), Report("hxs_align_report")],
         statuses=OPERATION_STATUSES[:1] + [("INVALID_MESH", "a base-complex component is not a topological cube")] +
         OPERATION_STATUSES[1:],
         ownership="the caller destroys *out_mesh with hxs_mesh_destroy; the input is not modified",
         threads="per handle (the input may be used concurrently by const calls)", since="0.2",
         note="A mesh without misalignment candidates is re-parameterised and optimised only\n"
              "(corrections = 0).")

# SPDX-License-Identifier: BSD-3-Clause
# Validation of a mesh: the report and the problem lists.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 20

section("Validation",
        "Validation checks a mesh once per handle (the result is cached): manifoldness, orientation,\n"
        "inverted, degenerate and duplicate hexes, duplicate and unreferenced vertices; the report\n"
        "counts each kind of problem and hxs_mesh_copy_problems() lists its ids.")

enum("hxs_problem", "Kinds of problems validation reports; each has a list of ids (hxs_mesh_copy_problems).", [
    ("HXS_PROBLEM_DEGENERATE_HEX", 0, "hex ids: repeated vertex or zero corner Jacobian"),
    ("HXS_PROBLEM_INVERTED_HEX", 1, "hex ids: a negative corner Jacobian"),
    ("HXS_PROBLEM_DUPLICATE_HEX", 2, "hex ids: same vertices as an earlier hex"),
    ("HXS_PROBLEM_DUPLICATE_VERTEX", 3, "vertex ids: same coordinates as an earlier one"),
    ("HXS_PROBLEM_UNREFERENCED_VERTEX", 4, "vertex ids: in no hex"),
    ("HXS_PROBLEM_NON_MANIFOLD_QUAD", 5, "quad ids: in more than two hexes"),
    ("HXS_PROBLEM_NON_MANIFOLD_EDGE", 6, "edge ids: hexes around it not one (half-)disc"),
    ("HXS_PROBLEM_NON_MANIFOLD_VERTEX", 7, "vertex ids: hexes around it not one (half-)ball"),
    ("HXS_PROBLEM_OPEN_BOUNDARY_EDGE", 8, "edge ids: not in exactly 2 boundary quads"),
    ("HXS_PROBLEM_INCONSISTENT_QUAD", 9, "quad ids: same winding from both of its hexes"),
    ("HXS_PROBLEM_COUNT", 10, "the number of kinds today; new kinds are appended"),
], index=True)
enum(None, "The capacity of hxs_validation_report.num_problems, fixed forever: kinds beyond it (none\n"
     "yet) are counted only through hxs_mesh_copy_problems(); unused entries are 0.",
     [("HXS_PROBLEM_CAPACITY", 16, "")])

struct("hxs_validation_report", "The validation report. Set struct_size (hxs_validation_report_init) before the call.", [
    field("int32_t", "valid", "1: valid_for_structure and no inverted or degenerate hex"),
    field("int32_t", "topology_checked", "0 when a hex repeats a vertex: topological checks skipped"),
    field("hxs_id", "num_problems", "indexed by hxs_problem", count="HXS_PROBLEM_CAPACITY",
          shipped_counts={"0.1": 10}),
    field("hxs_id", "num_vertices", ""),
    field("hxs_id", "num_edges", ""),
    field("hxs_id", "num_quads", ""),
    field("hxs_id", "num_hexes", ""),
    field("hxs_id", "num_boundary_vertices", ""),
    field("hxs_id", "num_boundary_edges", ""),
    field("hxs_id", "num_boundary_quads", ""),
    field("hxs_id", "euler_volume", "V - E + F - H, unreferenced vertices not counted"),
    field("hxs_id", "euler_boundary", "Vb - Eb + Fb"),
    field("hxs_id", "boundary_components", "connected boundary surfaces"),
    field("hxs_id", "genus", "total genus of the boundary: (2*components - euler_boundary)/2"),
    field("int32_t", "valid_for_structure",
          "1: hxs_structure_extract() (and remesh, optimise) accept the mesh: no hex repeats a vertex,\n"
          "no duplicate hexes, no non-manifold quad, edge or vertex, no open boundary edge, no\n"
          "inconsistently oriented quad. Inverted and degenerate hexes are fine. `valid` adds: no\n"
          "inverted or degenerate hex", since="0.2"),
], role="report")

function("hxs_mesh_validate", "Validate the mesh (computed once per handle, then cached).",
         [Handle("mesh"), Report("hxs_validation_report")],
         note="HXS_OK also for an invalid mesh: see report->valid.")
function("hxs_mesh_copy_problems", "Copy the ids of one kind of problem, ascending.", [
    Handle("mesh"),
    Value("hxs_problem", "kind", "an HXS_PROBLEM_* kind"),
    Copy("hxs_id", "out_ids", ids="all"),
])
function("hxs_problem_string", "A static English name of a problem kind (\"non-manifold edge\"); NULL for unknown kinds.",
         [Value("hxs_problem", "kind", "an HXS_PROBLEM_* kind")], returns="string", ownership="static storage",
         threads="any")

# SPDX-License-Identifier: BSD-3-Clause
# Simplify: collapse base-complex sheets and chords, then binary-search the removal sequence for
# the simplest mesh that passes the quality test after optimisation (dissertation ch. 6).
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 67

section("Simplify",
        "hxs_simplify() returns a mesh with a far simpler base-complex and leaves the input untouched.\n"
        "It repeatedly ranks the base-complex sheets (Eq. 6.1-6.8: thin, small sheets whose removal\n"
        "keeps edge valences near ideal first), collapses the best regular one - for a tangled or\n"
        "tangent sheet a chord at that region first, chords when no sheet can go - and skips every\n"
        "removal that would change either Euler characteristic, break manifoldness, push an edge\n"
        "valence outside [3, max_valence] or leave a boundary vertex in fewer than 3 boundary quads.\n"
        "After each removal the mesh is re-parameterised over its new base-complex (target_hexes\n"
        "elements) with its boundary projected onto the input's surface. The whole sequence is kept\n"
        "(within memory_budget_bytes; other states are rebuilt by replaying their removals), then\n"
        "binary-searched: each candidate is optimised like hxs_optimize (boundary on the input's\n"
        "surface, sharp features kept) and passes when no hex is inverted, its minimum scaled\n"
        "Jacobian exceeds min_scaled_jacobian and its boundary distance is at most\n"
        "max_boundary_distance. The simplest passing candidate is returned. Deterministic: the same\n"
        "input and options give the same mesh for any thread count.")

enum(None, "How many candidates a hxs_simplify_report lists at most, fixed forever.",
     [("HXS_SIMPLIFY_CANDIDATE_CAPACITY", 64, "")])

struct("hxs_simplify_options", "Options for hxs_simplify().", [
    field("double", "min_scaled_jacobian", "the test: min scaled Jacobian above this, in [-1, 1); default 0", default="0"),
    field("double", "max_boundary_distance", "the test: boundary distance / bounding-box diagonal at most this, > 0;\n"
          "default 0.01", default="0.01"),
    field("hxs_id", "target_components", "stop removing at this many components, >= 0; 0 (default) = as far as possible",
          default="0"),
    field("double", "target_ratio", "or once this fraction of the components is gone, in [0, 1); 0 (default) = none",
          default="0"),
    field("int32_t", "max_valence", "largest edge valence a removal may create, >= 0; 0 (default) = 1 + the\n"
          "input's largest (a larger value relaxes the constraint, Fig. 6.17)", default="0"),
    field("hxs_id", "target_hexes", "element count of every state, >= 0; 0 (default) = the input's", default="0"),
    field("int32_t", "features", "1 (default): keep sharp edges and corners; 0: the boundary is one smooth surface",
          default="1"),
    field("double", "feature_angle_degrees", "sharp when boundary face normals differ by more, in (0, 180); default 35",
          default="35.0"),
    field("int32_t", "strict_features", "1: never merge two feature corners or curves (fewer removals); default 0",
          default="0"),
    field("int32_t", "max_removals", "length limit of the sequence, >= 0; 0 (default) = none", default="0"),
    field("int32_t", "max_candidates_per_step", "removals tried per step, >= 1; default 256", default="256"),
    field("int32_t", "optimize_iterations", "L-BFGS budget of each candidate's optimisation, >= 1; default 2000",
          default="2000"),
    field("double", "optimize_time_limit_seconds", "per candidate, >= 0; 0 (default) = none", default="0"),
    field("double", "time_limit_seconds", "the removal phase stops after this, >= 0; 0 (default) = none", default="0"),
    field("int64_t", "memory_budget_bytes", "bytes the stored sequence may use, >= 0; 0 (default) = 1 GiB", default="0"),
    field("int64_t", "seed", "breaks exact ranking ties; default 0 (by id)", default="0"),
    field("int32_t", "threads", "worker threads, >= 0; 0 (default) = all hardware threads", default="0"),
    field("hxs_progress_fn", "progress", "called on the calling thread; non-zero cancels; default NULL", default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (one re-laid state, its optimisation and two stored states) exceeds it\n"
          "fails with HXS_ERROR_OUT_OF_MEMORY before any work; within it, the stored sequence gets\n"
          "at most what the rest leaves (and at most memory_budget_bytes)", default="0"),
], since="0.2")

struct("hxs_simplify_report",
       "What hxs_simplify() did. Set struct_size (hxs_simplify_report_init) before the call; it is\n"
       "filled also when the call returns HXS_ERROR_NOT_CONVERGED.", [
           field("hxs_id", "components_before", "base-complex components of the input"),
           field("hxs_id", "components_after", "of the result (0 when no candidate passed)"),
           field("hxs_id", "hexes_before", ""),
           field("hxs_id", "hexes", "of the result"),
           field("hxs_id", "removals", "length of the removal sequence"),
           field("hxs_id", "sheet_removals", ""),
           field("hxs_id", "chord_removals", ""),
           field("hxs_id", "chosen_index", "position of the result in the sequence (0 = the input), -1 when none passed"),
           field("hxs_id", "rejected_removals", "removals skipped because a constraint would break"),
           field("double", "min_scaled_jacobian_before", "of the input"),
           field("double", "avg_scaled_jacobian_before", ""),
           field("double", "min_scaled_jacobian", "of the result"),
           field("double", "avg_scaled_jacobian", ""),
           field("double", "hausdorff_relative", "symmetric boundary distance / input bounding-box diagonal"),
           field("double", "seconds", "wall-clock time of the call"),
           field("int32_t", "stopped_by_limit", "1 when time_limit_seconds ended the removal phase"),
           field("int32_t", "num_candidates", "candidates optimised by the search (the first listed below)"),
           field("hxs_id", "candidate_index", "sequence position of each candidate", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
           field("hxs_id", "candidate_components", "its component count", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
           field("double", "candidate_min_scaled_jacobian", "after optimisation", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
           field("double", "candidate_hausdorff_relative", "", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
           field("hxs_id", "candidate_inverted", "hexes left inverted", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
           field("int32_t", "candidate_passed", "1 when it passed the test", count="HXS_SIMPLIFY_CANDIDATE_CAPACITY"),
       ], role="report", since="0.2")

function("hxs_simplify", "Simplify a hex mesh's base-complex by collapsing sheets and chords (dissertation ch. 6).",
         [Handle("mesh", doc="a manifold hex mesh with a closed boundary (inverted hexes are fine)"),
          Options("hxs_simplify_options"), HandleOut("mesh"), Report("hxs_simplify_report")],
         statuses=[
             ("INVALID_MESH", "empty, not manifold, open boundary, duplicate hexes, or a hex repeats a vertex:\n"
              "the message names the first problem"),
             ("INVALID_ARGUMENT", "an option out of its range"),
             ("NOT_CONVERGED", "no candidate, not even the optimised input, passed the test: no mesh; the\n"
              "report lists the candidates and why they failed"),
             ("CANCELLED", "the progress callback returned non-zero: no mesh"),
             ("OUT_OF_MEMORY", ""),
         ],
         ownership="the caller destroys *out_mesh with hxs_mesh_destroy; the input is not modified",
         threads="per handle (the input may be used concurrently by const calls)", since="0.2",
         note="Vertex and hex numbering of the result are new; data arrays of the input are not carried over.")

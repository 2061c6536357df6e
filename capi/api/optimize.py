# SPDX-License-Identifier: BSD-3-Clause
# Remesh and optimise: structure-preserving re-parameterisation; untangling and quality
# optimisation with the boundary on the input surface.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 65

section("Remesh and optimise",
        "Both return a new mesh and leave the input untouched. The input's boundary is the surface:\n"
        "boundary vertices slide on it (HXS_BOUNDARY_SURFACE), and with features (the default) sharp\n"
        "edges, found by the dihedral angle between boundary faces, are chained into curves whose\n"
        "vertices slide along them, while corners where curves meet stay fixed. Optimisation\n"
        "minimises the foldover-free energy of Garanzha et al. 2021 on the hexes' corners with\n"
        "L-BFGS (first with the boundary fixed, then sliding), then raises the minimum scaled\n"
        "Jacobian locally. Every result is measured: scaled Jacobian before and after, inverted\n"
        "hexes, and the symmetric boundary distance relative to the input's bounding-box diagonal.\n"
        "A mesh that keeps inverted hexes is not returned unless accept_inverted is set.\n"
        "Results are the same for any thread count.")

enum("hxs_boundary_mode", "What may happen to boundary vertices.", [
    ("HXS_BOUNDARY_FIXED", 0, "they do not move"),
    ("HXS_BOUNDARY_SURFACE", 1, "they slide on the input surface"),
    ("HXS_BOUNDARY_SURFACE_FEATURES", 2, "on the surface; feature-curve vertices on their curve; corners fixed"),
])

OPTIMIZE_FIELDS = [
    field("int32_t", "boundary", "an hxs_boundary_mode; default HXS_BOUNDARY_SURFACE_FEATURES",
          default="HXS_BOUNDARY_SURFACE_FEATURES"),
    field("double", "feature_angle_degrees", "sharp when boundary face normals differ by more, in (0, 180); default 35",
          default="35.0"),
    field("int32_t", "max_iterations", "L-BFGS iterations in all, >= 1; default 4000", default="4000"),
    field("double", "time_limit_seconds", ">= 0; 0 (default) = none; else the best mesh reached is kept", default="0"),
    field("int32_t", "threads", "worker threads, >= 0; 0 (default) = all hardware threads", default="0"),
    field("int32_t", "accept_inverted", "1: return the mesh even with inverted hexes left; default 0", default="0"),
    field("hxs_progress_fn", "progress", "called on the calling thread; non-zero cancels; default NULL", default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
]
struct("hxs_optimize_options", "Options for hxs_optimize().", OPTIMIZE_FIELDS, since="0.2")

QUALITY_REPORT_FIELDS = [
    field("double", "min_scaled_jacobian_before", ""),
    field("double", "avg_scaled_jacobian_before", ""),
    field("hxs_id", "inverted_before", "hexes with scaled Jacobian <= 0"),
    field("double", "min_scaled_jacobian", "of the result"),
    field("double", "avg_scaled_jacobian", ""),
    field("hxs_id", "inverted", ""),
    field("double", "hausdorff_relative", "symmetric boundary distance / input bounding-box diagonal"),
    field("hxs_id", "iterations", "L-BFGS iterations done"),
    field("double", "seconds", "wall-clock time of the call"),
    field("int32_t", "stopped_by_limit", "1 when the iteration or time limit ended the optimisation"),
]
struct("hxs_optimize_report",
       "What hxs_optimize() did. Set struct_size (hxs_optimize_report_init) before the call; it is\n"
       "filled also when the call returns HXS_ERROR_NOT_CONVERGED.", QUALITY_REPORT_FIELDS, role="report", since="0.2")

OPERATION_STATUSES = [
    ("INVALID_MESH", "empty, not manifold, not consistently oriented, duplicate hexes, or a hex repeats\n"
     "a vertex: the message names the first problem"),
    ("INVALID_ARGUMENT", "an option out of its range"),
    ("NOT_CONVERGED", "inverted hexes remain (report->inverted) and accept_inverted is 0: no mesh"),
    ("CANCELLED", "the progress callback returned non-zero: no mesh"),
    ("OUT_OF_MEMORY", ""),
]
function("hxs_optimize", "Untangle and improve a hex mesh, its boundary kept on its own surface.",
         [Handle("mesh", doc="the mesh to improve (inverted hexes are fine)"), Options("hxs_optimize_options"),
          HandleOut("mesh"), Report("hxs_optimize_report")],
         statuses=OPERATION_STATUSES,
         ownership="the caller destroys *out_mesh with hxs_mesh_destroy; the input is not modified",
         threads="per handle (the input may be used concurrently by const calls)", since="0.2",
         note="The result has the input's connectivity, vertex and hex numbering, and data arrays.")

struct("hxs_remesh_options", "Options for hxs_remesh().", [
    field("hxs_id", "target_hexes", "N_H, the element count to aim at, >= 0; 0 (default) = the input's", default="0"),
    field("int32_t", "optimize", "1 (default): optimise the re-sampled mesh; 0: return it as laid", default="1"),
] + OPTIMIZE_FIELDS, since="0.2")
struct("hxs_remesh_report",
       "What hxs_remesh() did. Set struct_size (hxs_remesh_report_init) before the call. \"before\"\n"
       "is the re-sampled mesh, before optimisation.", [
           field("hxs_id", "hexes", "of the result"),
           field("hxs_id", "components_before", "base-complex components of the input"),
           field("hxs_id", "components_after", "of the result, extracted anew"),
       ] + QUALITY_REPORT_FIELDS, role="report", since="0.2")
function("hxs_remesh",
         "Change a structured mesh's resolution, keeping its base-complex (dissertation 5.3).\n"
         "One layer count per base-complex sheet is chosen for about target_hexes hexes (Eq. 5.3-5.4),\n"
         "every component is re-sampled conformingly through its block parameterisation, and the\n"
         "result is optimised with its boundary on the input surface.",
         [Handle("mesh", doc="a manifold mesh whose base-complex components are all topological cubes"),
          Options("hxs_remesh_options"), HandleOut("mesh"), Report("hxs_remesh_report")],
         statuses=OPERATION_STATUSES[:1] + [("INVALID_MESH", "a base-complex component is not a topological cube")] +
         OPERATION_STATUSES[1:],
         ownership="the caller destroys *out_mesh with hxs_mesh_destroy; the input is not modified",
         threads="per handle (the input may be used concurrently by const calls)", since="0.2")

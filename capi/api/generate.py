# SPDX-License-Identifier: BSD-3-Clause
# Generate: sweep hex-meshing of the volume inside a closed triangle surface (dissertation ch. 4),
# in its own library libhexstruct_generate (TetGen AGPL-3, CGAL GPL-3).
from hexstruct_api import *

HEADER = "generate"
LIBRARY = "hexstruct_generate"
EXPORT = "HXS_GENERATE_API"
EXPORT_HEADER = "hexstruct/hexstruct_generate_export.h"
ORDER = 0

section("Generate: sweep hex-meshing",
        "Licence: this header is BSD-3-Clause, but its library libhexstruct_generate links TetGen\n"
        "(AGPL-3) and CGAL (GPL-3): a program that links it is bound by those licences (both sell\n"
        "commercial licences). libhexstruct itself links neither.\n"
        "\n"
        "The input is a closed triangle surface (an hxs_surface_t, or arrays). The sweep design says\n"
        "where the harmonic field u is 0 and 1: each end by surface points with a radius, surface\n"
        "vertex ids, or the half-space beyond a plane; with none given, the two ends of the shape's\n"
        "principal axis. The result is a new hxs_mesh_t and a report. Every returned mesh has been\n"
        "checked: valid, manifold with one closed boundary, minimum scaled Jacobian > 0, boundary\n"
        "within max_hausdorff_relative of the surface; otherwise HXS_ERROR_NOT_CONVERGED.\n"
        "Level sets may split and merge at saddles (2-way junctions, meshed with saddle-patch walls)\n"
        "and branches may end where their level sets are born or vanish (capped); every level set\n"
        "component must be a disk. Failures are explained by hxs_last_error().")

END_FIELDS = {}
for end, value in (("min", "0"), ("max", "1")):
    END_FIELDS[end] = [
        field("const double*", end + "_points", "3*num_%s_points doubles: the u = %s set is the surface vertices\n"
              "within %s_radius of a point; borrowed during the call; default NULL" % (end, value, end), default="NULL"),
        field("hxs_id", "num_%s_points" % end, ">= 0; default 0", default="0"),
        field("double", end + "_radius", "<= 0: the nearest vertex of each point only; default 0", default="0"),
        field("const hxs_id*", end + "_vertex_ids", "surface vertex ids, 0-based; borrowed; default NULL",
              default="NULL"),
        field("hxs_id", "num_%s_vertex_ids" % end, ">= 0; default 0", default="0"),
        field("int32_t", end + "_use_plane", "1: also the vertices with (x - point).normal >= 0; default 0",
              default="0"),
        field("double", end + "_plane_point", "default 0,0,0", count=3, default="0"),
        field("double", end + "_plane_normal", "set it (non-zero) when the plane is used; default 0,0,0", count=3,
              default="0"),
    ]

struct("hxs_generate_options",
       "Options of hxs_generate_sweep(). With no point, id or plane on both ends the principal-axis\n"
       "default is used; give both ends or neither.",
       END_FIELDS["min"] + END_FIELDS["max"] + [
           field("double", "edge_fraction", "tet edge at the surface / bounding-box diagonal (the surface\n"
                 "is refined to it), [1e-4, 0.2]; default 0.005 (dissertation §4.1)", default="0.005"),
           field("hxs_id", "slices", "level sets including the two ends, [3, 100000]; default 120", default="120"),
           field("hxs_id", "resolution", "(nU, nV, nW) >= 1 each, or all 0 (default): from target_hexes", count=3,
                 default="0"),
           field("hxs_id", "target_hexes", "approximate hex count when resolution is 0, [10, 1e8]; default 8000",
                 default="8000"),
           field("double", "corner_ratio_epsilon", "Algorithm 2's eigenvalue ratio, >= 1; default 1.5",
                 default="1.5"),
           field("hxs_id", "svdsa_iterations", "corner-chain smoothing iterations, [0, 10000]; default 30",
                 default="30"),
           field("hxs_id", "smoothing_iterations", "Laplacian smoothing sweeps, [0, 10000]; default 30",
                 default="30"),
           field("int32_t", "threads", "for the checks and the optimiser, >= 0; 0 (default) = all", default="0"),
           field("hxs_progress_fn", "progress", "called on the calling thread; non-zero cancels; default NULL",
                 default="NULL"),
           field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
           field("double", "max_hausdorff_relative", "refuse a result whose boundary distance / diagonal\n"
                 "exceeds this; 0 = no limit; default 0.05", default="0.05"),
           field("double", "optimize_seconds", "time limit of the final optimiser pass (run when a corner\n"
                 "scaled Jacobian is below 0.5), [0, 1e6]; 0 = skip; default 60 (a safety net: the\n"
                 "iteration limit normally ends it, so results do not depend on the load)", default="60"),
           field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
           field("double", "interior_edge_fraction", "inside, the tets grow from the surface's size up to\n"
                 "this fraction of the diagonal, [0, 0.2]; <= edge_fraction = uniform; default 0.02",
                 default="0.02", since="0.2"),
           field("hxs_id", "optimize_iterations", "L-BFGS iterations of that pass, [0, 1e6]; 0 = skip;\n"
                 "default 500", default="500", since="0.2"),
           field("int32_t", "padding", "one hex layer over the whole boundary (§4.4): -1 (default) where\n"
                 "an end region's rim is smooth, 0 never, 1 always", default="-1", since="0.2"),
       ], since="0.2")

struct("hxs_generate_report",
       "What hxs_generate_sweep() produced, measured. Set struct_size (hxs_generate_report_init)\n"
       "before the call; only the fields inside struct_size are written.", [
           field("hxs_id", "hexes", "hexes of the result"),
           field("hxs_id", "components", "base-complex components (5 for a sweep without junctions and\n"
                 "padding)"),
           field("double", "min_scaled_jacobian", "> 0 for every returned mesh"),
           field("double", "avg_scaled_jacobian", ""),
           field("double", "hausdorff_relative", "two-sided boundary distance / input bounding-box diagonal"),
           field("double", "seconds", "total wall time"),
           field("double", "seconds_tetrahedralize", ""),
           field("double", "seconds_harmonic", "harmonic field and saddles"),
           field("double", "seconds_slicing", ""),
           field("double", "seconds_corners", "flattening, corners, chains"),
           field("double", "seconds_parameterize", ""),
           field("double", "seconds_smoothing", "smoothing and optimisation"),
           field("double", "seconds_checks", ""),
           field("hxs_id", "num_tets", "of the TetGen mesh"),
           field("hxs_id", "num_slices", "level sets used, ends included"),
           field("hxs_id", "num_saddles", "saddles of u found (interior and surface)"),
           field("hxs_id", "max_slice_components", "components of the most branched level set"),
           field("hxs_id", "resolution", "(nU, nV, nW) used (of the first tube)", count=3),
           field("int32_t", "padded", "1 when a padding layer was added", since="0.2"),
           field("hxs_id", "medial_axis_slices", "slices cornered by the two-endpoint medial-axis rule\n"
                 "(§4.2.1); the others by the PCA box", since="0.2"),
           field("hxs_id", "distance_field_layers", "layers whose inner quad came from the boundary\n"
                 "distance field (§4.2.3); the others from the uniform square layout", since="0.2"),
           field("hxs_id", "junctions", "2-way splits and merges meshed (§4.3.1)", since="0.2"),
           field("hxs_id", "tubes", "branches of the sweep between ends and junctions", since="0.2"),
       ], role="report", since="0.2")

SWEEP_STATUSES = [
    ("INVALID_MESH", "open, non-manifold, inconsistently oriented, self-intersecting or multi-part\n"
     "surface: the message says which"),
    ("INVALID_ARGUMENT", "an option out of range, one end given without the other, or extrema whose\n"
     "slices are not disks (the message suggests other extrema)"),
    ("OUT_OF_RANGE", "a triangle's or an end's vertex id"),
    ("UNSUPPORTED", "an n-way junction within one slab of slices, or junctions whose corners cannot\n"
     "be lined up: the message says where"),
    ("NOT_CONVERGED", "the result would be invalid, inverted or too far from the surface: no mesh"),
    ("CANCELLED", "the progress callback returned non-zero: no mesh"),
    ("OUT_OF_MEMORY", ""),
]

function("hxs_generate_sweep", "Sweep-mesh the volume inside a closed triangle surface.",
         [Handle("surface", doc="closed, manifold, consistently oriented, not self-intersecting"),
          Options("hxs_generate_options"), HandleOut("mesh"), Report("hxs_generate_report")],
         statuses=SWEEP_STATUSES, ownership="the caller destroys *out_mesh with hxs_mesh_destroy",
         threads="per handle", since="0.2")

function("hxs_generate_sweep_arrays", "hxs_generate_sweep() on caller arrays, which are copied.",
         [ArrayIn("double", "coordinates", 3, "num_vertices", doc="xyz interleaved"),
          Value("hxs_id", "num_vertices", ">= 0"),
          ArrayIn("hxs_id", "triangles", 3, "num_triangles", ids=True,
                  doc="vertex ids, counter-clockwise seen from outside"),
          Value("hxs_id", "num_triangles", ">= 0"),
          # The generated tests' arrays (all zeros) are refused before any progress is reported.
          Options("hxs_generate_options", cancel=False), HandleOut("mesh"), Report("hxs_generate_report")],
         statuses=SWEEP_STATUSES, ownership="the caller destroys *out_mesh with hxs_mesh_destroy",
         threads="any", since="0.2")

/* SPDX-License-Identifier: BSD-3-Clause */
/**
 * @file generate.h
 * hexstruct generate: all-hex meshes of the volume inside a closed triangle surface, swept
 * along a harmonic field, with very few base-complex components (dissertation ch. 4).
 *
 * Licence: this header is BSD-3-Clause, but its library libhexstruct_generate links TetGen
 * (AGPL-3) and CGAL (GPL-3). A program that links it is bound by those licences (both sell
 * commercial licences). libhexstruct itself links neither.
 *
 * Object model: the input is a triangle surface (an hxs_surface_t of hexstruct.h, or arrays);
 * the sweep design says where the harmonic field u is 0 and 1 (each end: surface points
 * with a radius, surface vertex ids, or the half-space beyond a plane; with none given, the
 * two ends of the shape's principal axis). The result is a new hxs_mesh_t (destroy it with
 * hxs_mesh_destroy) and a report. Every returned mesh has been checked: valid, manifold with
 * one closed boundary, minimum scaled Jacobian > 0; otherwise HXS_ERROR_NOT_CONVERGED.
 *
 * Stage implemented: sweeps whose level sets are single disks (tubes, bent tubes, shapes
 * without branching): five components. A level set that splits (a bifurcation at a saddle)
 * returns HXS_ERROR_UNSUPPORTED naming the level and the saddle.
 *
 * Errors: this library keeps its own thread-local message, read with
 * hxs_generate_last_error() (hxs_last_error() covers libhexstruct's own calls).
 */
#ifndef HEXSTRUCT_GENERATE_H
#define HEXSTRUCT_GENERATE_H

#include <stddef.h>
#include <stdint.h>

#include "hexstruct/hexstruct.h"
#include "hexstruct/hexstruct_generate_export.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Options of hxs_generate_sweep(). Call hxs_generate_options_init() first, then edit. The
 *  point and id arrays are borrowed for the duration of the call only. */
typedef struct hxs_generate_options {
  size_t struct_size;            /* set by hxs_generate_options_init() */
  /* u = 0 set (all empty and no plane on both ends = principal-axis default) */
  const double* min_points;      /* 3*num_min_points doubles; default NULL */
  hxs_id num_min_points;         /* >= 0; default 0 */
  double min_radius;             /* surface vertices within this distance of a point; <= 0:
                                    the nearest vertex only; default 0 */
  const hxs_id* min_vertex_ids;  /* input surface vertex ids, 0-based; default NULL */
  hxs_id num_min_vertex_ids;     /* >= 0; default 0 */
  int32_t min_use_plane;         /* 1: vertices with (x - point)·normal >= 0; default 0 */
  double min_plane_point[3];     /* default 0,0,0 */
  double min_plane_normal[3];    /* non-zero when used; default 0,0,1 */
  /* u = 1 set, same meaning */
  const double* max_points;
  hxs_id num_max_points;
  double max_radius;
  const hxs_id* max_vertex_ids;
  hxs_id num_max_vertex_ids;
  int32_t max_use_plane;
  double max_plane_point[3];
  double max_plane_normal[3];
  double edge_fraction;          /* TetGen target edge / bbox diagonal, [1e-4, 0.2]; default 0.02
                                    (the dissertation's 0.005 costs minutes) */
  hxs_id slices;                 /* level sets incl. the two ends, [3, 100000]; default 120 */
  hxs_id resolution[3];          /* (nU, nV, nW) >= 1 each, or all 0 (default): from target_hexes */
  hxs_id target_hexes;           /* approximate hex count when resolution is 0; [10, 1e8]; default 8000 */
  double corner_ratio_epsilon;   /* Algorithm 2's ε, >= 1; default 1.5 */
  hxs_id svdsa_iterations;       /* corner chain smoothing, [0, 10000]; default 30 */
  hxs_id smoothing_iterations;   /* hex smoothing sweeps, [0, 10000]; default 30 */
  int32_t threads;               /* for the quality checks, >= 0; 0 (default) = all */
  hxs_progress_fn progress;      /* may be NULL (default); non-zero return cancels */
  void* user_data;               /* passed to progress; default NULL */
  double max_hausdorff_relative; /* refuse (NOT_CONVERGED) a result whose boundary distance /
                                    diagonal exceeds this; 0 = no limit; default 0.05 */
  double optimize_seconds;       /* time limit of the final optimiser pass (run when a corner
                                    scaled Jacobian is below 0.5), >= 0; 0 = skip; default 10 */
} hxs_generate_options;

/** Set struct_size and every default. NULL is a no-op. Cannot fail. Thread safety: any.
 *  Since: 0.1 */
HXS_GENERATE_API void hxs_generate_options_init(hxs_generate_options* options);

/** What the sweep produced, measured. Set struct_size (hxs_generate_report_init) before the
 *  call; only the fields inside struct_size are written. */
typedef struct hxs_generate_report {
  size_t struct_size;
  hxs_id hexes;                  /* hexes of the result */
  hxs_id components;             /* base-complex components (5 for a sweep without split) */
  double min_scaled_jacobian;    /* > 0 for every returned mesh */
  double avg_scaled_jacobian;
  double hausdorff_relative;     /* two-sided boundary distance / input bbox diagonal */
  double seconds;                /* total wall time */
  double seconds_tetrahedralize, seconds_harmonic, seconds_slicing, seconds_corners;
  double seconds_parameterize, seconds_smoothing, seconds_checks;
  hxs_id num_tets;               /* of the TetGen mesh */
  hxs_id num_slices;             /* level sets used, ends included */
  hxs_id num_saddles;            /* saddles of u found (interior and surface) */
  hxs_id max_slice_components;   /* components of the most branched level set */
  hxs_id resolution[3];          /* (nU, nV, nW) used */
} hxs_generate_report;

/** Set struct_size; zero the rest. NULL is a no-op. Cannot fail. Thread safety: any.
 *  Since: 0.1 */
HXS_GENERATE_API void hxs_generate_report_init(hxs_generate_report* report);

/** Sweep-mesh the volume inside a closed triangle surface.
 *  @param[in] surface      the input (closed, manifold, consistently oriented, not
 *                          self-intersecting)
 *  @param[in] options      NULL = defaults
 *  @param[out] out_mesh    the new hex mesh, NULL on failure
 *  @param[in,out] report   may be NULL; struct_size set by the caller
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE (surface), HXS_ERROR_INVALID_ARGUMENT (NULL
 *          out_mesh, bad option, extrema whose slices are not disks — the message suggests
 *          other extrema), HXS_ERROR_OUT_OF_RANGE (a vertex id), HXS_ERROR_INVALID_MESH
 *          (open, non-manifold or self-intersecting surface; the message says which),
 *          HXS_ERROR_UNSUPPORTED (the sweep branches: bifurcations are not implemented yet),
 *          HXS_ERROR_NOT_CONVERGED (the result would be invalid or inverted, or farther
 *          from the surface than max_hausdorff_relative),
 *          HXS_ERROR_VERSION_MISMATCH (struct_size), HXS_ERROR_CANCELLED,
 *          HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_mesh with hxs_mesh_destroy. Thread safety: per
 *  handle. Since: 0.1 */
HXS_GENERATE_API hxs_status hxs_generate_sweep(const hxs_surface_t* surface, const hxs_generate_options* options,
                                               hxs_mesh_t** out_mesh, hxs_generate_report* report);

/** hxs_generate_sweep() on caller arrays.
 *  @param[in] coordinates  3*num_vertices doubles, xyz interleaved
 *  @param[in] triangles    3*num_triangles vertex ids, 0-based, counter-clockwise from outside
 *  @return as hxs_generate_sweep(); HXS_ERROR_INVALID_ARGUMENT for NULL arrays with non-zero
 *          counts or negative counts.
 *  Ownership: arrays are copied. Thread safety: any. Since: 0.1 */
HXS_GENERATE_API hxs_status hxs_generate_sweep_arrays(const double* coordinates, hxs_id num_vertices,
                                                      const hxs_id* triangles, hxs_id num_triangles,
                                                      const hxs_generate_options* options, hxs_mesh_t** out_mesh,
                                                      hxs_generate_report* report);

/** The calling thread's message for its latest failed call into this library; "" if none.
 *  Valid until that thread's next failure here. Cannot fail. Thread safety: any. Since: 0.1 */
HXS_GENERATE_API const char* hxs_generate_last_error(void);

#ifdef __cplusplus
}
#endif

#endif /* HEXSTRUCT_GENERATE_H */

/* SPDX-License-Identifier: BSD-3-Clause */
/**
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
 */
#ifndef HEXSTRUCT_H
#define HEXSTRUCT_H

#include <stddef.h>
#include <stdint.h>

#include "hexstruct/hexstruct_export.h"
#include "hexstruct/hexstruct_version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ======================================================================================
 * Basic types, status codes, versions, errors
 *
 * Status values are pinned forever; new ones are appended.
 * ====================================================================================== */

typedef int64_t hxs_id;
#define HXS_ID_INVALID ((hxs_id)-1)

typedef int32_t hxs_status;
enum {
  HXS_OK = 0,
  HXS_ERROR_INVALID_ARGUMENT = 1,
  HXS_ERROR_INVALID_HANDLE = 2,
  HXS_ERROR_OUT_OF_RANGE = 3,
  HXS_ERROR_BUFFER_TOO_SMALL = 4,
  HXS_ERROR_OUT_OF_MEMORY = 5,
  HXS_ERROR_INVALID_MESH = 6,
  HXS_ERROR_FORMAT = 7,
  HXS_ERROR_IO = 8,
  HXS_ERROR_NOT_CONVERGED = 9,
  HXS_ERROR_UNSUPPORTED = 10, /* the part was compiled out */
  HXS_ERROR_VERSION_MISMATCH = 11,
  HXS_ERROR_CANCELLED = 12,
  HXS_ERROR_INTERNAL = 13
};

/** Progress callback: fraction in [0,1], a stage name valid during the call. Return non-zero
 *  to cancel: the operation stops at its next check and returns HXS_ERROR_CANCELLED with no
 *  partial output. Must return normally and must not call back into the same handle. */
typedef int32_t (*hxs_progress_fn)(double fraction, const char* stage, void* user_data);

/** The library's version as major*10000 + minor*100 + patch; compare with HXS_VERSION.
 *  Cannot fail. Thread safety: any. Since: 0.1 */
HXS_API int32_t hxs_version(void);

/** The library's version as "major.minor.patch"; static storage. Cannot fail.
 *  Thread safety: any. Since: 0.1 */
HXS_API const char* hxs_version_string(void);

/** A static, never NULL, English name of a status ("HXS_ERROR_FORMAT"); unknown codes give
 *  "HXS_ERROR_UNKNOWN". Cannot fail. Thread safety: any. Since: 0.1 */
HXS_API const char* hxs_status_string(hxs_status status);

/** The calling thread's message for its latest failed call, "" if none. Valid until the
 *  same thread's next failing call; success leaves it alone. Thread safety: any (the message
 *  is thread-local). Since: 0.1 */
HXS_API const char* hxs_last_error(void);

/** Release an array the library allocated (none of the 0.1 calls does; reserved so that a
 *  DLL's heap is never freed with the caller's free()). NULL is a no-op. Cannot fail.
 *  Thread safety: any. Since: 0.1 */
HXS_API void hxs_free(void* pointer);

/** Optional parts of the library, compiled in or out at build time. */
typedef int32_t hxs_feature;
enum {
  HXS_FEATURE_VTU = 1,      /* .vtu reading and writing (the VTK part) */
  HXS_FEATURE_SURFACES = 2, /* OFF/OBJ/STL/PLY triangle surfaces (the OpenMesh part) */
  HXS_FEATURE_STUDY_EIGENVALUES = 3 /* FEM eigenvalues of the metric study (Spectra, CHOLMOD) */
};

/** 1 if the optional part is compiled in, 0 if not or unknown. A call that needs a missing
 *  part returns HXS_ERROR_UNSUPPORTED. Cannot fail. Thread safety: any. Since: 0.1 */
HXS_API int32_t hxs_has_feature(hxs_feature feature);

/* ======================================================================================
 * Meshes
 *
 * An hxs_mesh_t holds vertex coordinates and hex connectivity, immutable once created,
 * plus any data arrays read from its file. Topology (edges, quads, boundary) is derived on
 * first use and cached inside the handle, so const queries from several threads are safe.
 * ====================================================================================== */

typedef struct hxs_mesh_s hxs_mesh_t;

/** File formats. */
typedef int32_t hxs_format;
enum {
  HXS_FORMAT_AUTO = 0,       /* reading: by content, then extension; writing: by extension */
  HXS_FORMAT_VTK_LEGACY = 1, /* legacy .vtk unstructured grid, ASCII or binary */
  HXS_FORMAT_VTU = 2,        /* VTK XML unstructured grid .vtu (needs the VTK part) */
  HXS_FORMAT_MEDIT = 3,      /* MEDIT .mesh, Vertices + Hexahedra, 1-based on disk */
  HXS_FORMAT_OVM = 4         /* OpenVolumeMesh .ovm text */
};

/** Create a mesh from caller arrays, which are copied.
 *  @param[in] coordinates  3*num_vertices doubles (xyz); finite values only
 *  @param[in] num_vertices >= 0
 *  @param[in] hexes        8*num_hexes vertex ids, VTK_HEXAHEDRON order, 0-based
 *  @param[in] num_hexes    >= 0
 *  @param[out] out_mesh    the new mesh, NULL on failure
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL pointer with a non-zero count, negative
 *          count, NULL out_mesh), HXS_ERROR_OUT_OF_RANGE (a vertex id outside
 *          [0, num_vertices)), HXS_ERROR_INVALID_MESH (NaN or infinite coordinate),
 *          HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_mesh with hxs_mesh_destroy. Thread safety: any.
 *  Since: 0.1 */
HXS_API hxs_status hxs_mesh_create(const double* coordinates, hxs_id num_vertices, const hxs_id* hexes,
                                   hxs_id num_hexes, hxs_mesh_t** out_mesh);

/** Options for hxs_mesh_read_with(). */
typedef struct hxs_read_options {
  size_t struct_size; /* set by hxs_read_options_init() */
  hxs_format format;  /* HXS_FORMAT_AUTO (default) or a fixed format */
  /* Some published VTK files store 8-node hexes under cell type 10 (VTK_TETRA). 0 (default):
   * refuse them with HXS_ERROR_FORMAT saying so; 1: read them as hexes. */
  int32_t accept_hex_as_cell_type_10;
} hxs_read_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_read_options_init(hxs_read_options* options);

/** Read a hex mesh; the format is detected from the content, then the extension.
 *  @param[in] path      UTF-8 file name
 *  @param[out] out_mesh the new mesh, NULL on failure
 *  Cells other than hexes are skipped and reported in the read notes; the readers are strict
 *  and bounded (declared sizes are checked against the file size before allocating).
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_IO (cannot open or read),
 *          HXS_ERROR_FORMAT (malformed, truncated, a hex using a missing vertex, a NaN/Inf
 *          coordinate, an unknown cell type, 8-node cells under VTK type 10 without the
 *          option: the message names file, line and problem), HXS_ERROR_UNSUPPORTED (.vtu
 *          without the VTK part; MFEM and Gmsh files), HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_mesh. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_mesh_read(const char* path, hxs_mesh_t** out_mesh);

/** hxs_mesh_read() with options (NULL = defaults).
 *  @return as hxs_mesh_read(), and HXS_ERROR_VERSION_MISMATCH for an unknown struct_size.
 *  Since: 0.1 */
HXS_API hxs_status hxs_mesh_read_with(const char* path, const hxs_read_options* options, hxs_mesh_t** out_mesh);

/** A named data array to write beside a mesh. */
typedef struct hxs_data_array {
  const char* name;      /* UTF-8; legacy VTK escapes whitespace as %XX */
  int32_t on_cells;      /* 1: one entry per hex; 0: one entry per vertex */
  int32_t components;    /* values per entry, 1..9 */
  const double* values;  /* entries * components doubles */
} hxs_data_array;

/** Options for hxs_mesh_write(). */
typedef struct hxs_write_options {
  size_t struct_size;           /* set by hxs_write_options_init() */
  hxs_format format;            /* HXS_FORMAT_AUTO (default): from the file extension */
  int32_t binary;               /* legacy .vtk only: 1 = binary body; default 0 (ASCII) */
  const hxs_data_array* arrays; /* point/cell data for .vtk and .vtu (MEDIT and OVM files
                                   cannot hold them and ignore them); default NULL */
  hxs_id num_arrays;            /* default 0 */
} hxs_write_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_write_options_init(hxs_write_options* options);

/** Write a mesh atomically (temporary file beside the target, then rename).
 *  @param[in] options NULL = defaults
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL path, unknown
 *          extension, array of the wrong length), HXS_ERROR_IO, HXS_ERROR_UNSUPPORTED,
 *          HXS_ERROR_VERSION_MISMATCH
 *  Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_mesh_write(const hxs_mesh_t* mesh, const char* path, const hxs_write_options* options);

/** Destroy a mesh. NULL is a no-op. Cannot fail. Since: 0.1 */
HXS_API void hxs_mesh_destroy(hxs_mesh_t* mesh);

/** Counts. Edges and quads are the unique ones (topology is built on first use, which fails
 *  with HXS_ERROR_INVALID_MESH if a hex repeats a vertex).
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out_count),
 *          HXS_ERROR_INVALID_MESH (edges/quads only). Since: 0.1 */
HXS_API hxs_status hxs_mesh_num_vertices(const hxs_mesh_t* mesh, hxs_id* out_count);
HXS_API hxs_status hxs_mesh_num_hexes(const hxs_mesh_t* mesh, hxs_id* out_count);
HXS_API hxs_status hxs_mesh_num_edges(const hxs_mesh_t* mesh, hxs_id* out_count);
HXS_API hxs_status hxs_mesh_num_quads(const hxs_mesh_t* mesh, hxs_id* out_count);
HXS_API hxs_status hxs_mesh_num_boundary_quads(const hxs_mesh_t* mesh, hxs_id* out_count);

/** Copy the coordinates: 3*num_vertices doubles.
 *  @param[out] out_coordinates NULL to query *out_required only
 *  @param[in] capacity         doubles available in out_coordinates
 *  @param[out] out_required    3*num_vertices (may be NULL when out_coordinates is not)
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_BUFFER_TOO_SMALL. Ownership: caller owns the buffer. Since: 0.1 */
HXS_API hxs_status hxs_mesh_copy_vertices(const hxs_mesh_t* mesh, double* out_coordinates, hxs_id capacity,
                                          hxs_id* out_required);

/** Copy hex connectivity: 8*num_hexes ids, VTK_HEXAHEDRON order. Protocol as
 *  hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_mesh_copy_hexes(const hxs_mesh_t* mesh, hxs_id* out_ids, hxs_id capacity,
                                       hxs_id* out_required);

/** Copy the boundary quads: 4 vertex ids each, counter-clockwise seen from outside the
 *  volume. Protocol as hxs_mesh_copy_vertices(); also HXS_ERROR_INVALID_MESH. Since: 0.1 */
HXS_API hxs_status hxs_mesh_copy_boundary_quads(const hxs_mesh_t* mesh, hxs_id* out_ids, hxs_id capacity,
                                                hxs_id* out_required);

/** Axis-aligned bounding box {xmin, ymin, zmin, xmax, ymax, zmax}; all zero for an empty
 *  mesh. @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT. Since: 0.1 */
HXS_API hxs_status hxs_mesh_get_bounding_box(const hxs_mesh_t* mesh, double out_box[6]);

/** What the reader noted about the file (skipped sections etc.), one note per line, into a
 *  caller buffer; *out_required includes the NUL. "" for meshes not read from a file.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_BUFFER_TOO_SMALL. Since: 0.1 */
HXS_API hxs_status hxs_mesh_get_read_notes(const hxs_mesh_t* mesh, char* out_text, size_t capacity,
                                           size_t* out_required);

/** Data arrays read with the mesh (point and cell data of VTK files).
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT. Since: 0.1 */
HXS_API hxs_status hxs_mesh_num_arrays(const hxs_mesh_t* mesh, hxs_id* out_count);

/** Name (handle-owned, valid until the mesh is destroyed), association and width of array
 *  `index`. @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *  HXS_ERROR_OUT_OF_RANGE. Since: 0.1 */
HXS_API hxs_status hxs_mesh_get_array_info(const hxs_mesh_t* mesh, hxs_id index, const char** out_name,
                                           int32_t* out_on_cells, int32_t* out_components);

/** Copy array `index`: entries*components doubles. Protocol as hxs_mesh_copy_vertices();
 *  also HXS_ERROR_OUT_OF_RANGE. Since: 0.1 */
HXS_API hxs_status hxs_mesh_copy_array(const hxs_mesh_t* mesh, hxs_id index, double* out_values, hxs_id capacity,
                                       hxs_id* out_required);

/* --------------------------------------------------------------------------------------
 * Validation
 * -------------------------------------------------------------------------------------- */

/** Kinds of problems validation reports; each has a list of ids (hxs_mesh_copy_problems). */
typedef int32_t hxs_problem;
enum {
  HXS_PROBLEM_DEGENERATE_HEX = 0,        /* hex ids: repeated vertex or zero corner Jacobian */
  HXS_PROBLEM_INVERTED_HEX = 1,          /* hex ids: a negative corner Jacobian */
  HXS_PROBLEM_DUPLICATE_HEX = 2,         /* hex ids: same vertices as an earlier hex */
  HXS_PROBLEM_DUPLICATE_VERTEX = 3,      /* vertex ids: same coordinates as an earlier one */
  HXS_PROBLEM_UNREFERENCED_VERTEX = 4,   /* vertex ids: in no hex */
  HXS_PROBLEM_NON_MANIFOLD_QUAD = 5,     /* quad ids: in more than two hexes */
  HXS_PROBLEM_NON_MANIFOLD_EDGE = 6,     /* edge ids: hexes around it not one (half-)disc */
  HXS_PROBLEM_NON_MANIFOLD_VERTEX = 7,   /* vertex ids: hexes around it not one (half-)ball */
  HXS_PROBLEM_OPEN_BOUNDARY_EDGE = 8,    /* edge ids: not in exactly 2 boundary quads */
  HXS_PROBLEM_INCONSISTENT_QUAD = 9,     /* quad ids: same winding from both of its hexes */
  HXS_PROBLEM_COUNT = 10
};

/** The validation report. Set struct_size (hxs_validation_report_init) before the call. */
typedef struct hxs_validation_report {
  size_t struct_size;
  int32_t valid;            /* 1: manifold, oriented, no inverted/degenerate/duplicate hex */
  int32_t topology_checked; /* 0 when a hex repeats a vertex: topological checks skipped */
  hxs_id num_problems[HXS_PROBLEM_COUNT]; /* indexed by hxs_problem */
  hxs_id num_vertices, num_edges, num_quads, num_hexes;
  hxs_id num_boundary_vertices, num_boundary_edges, num_boundary_quads;
  hxs_id euler_volume;         /* V - E + F - H, unreferenced vertices not counted */
  hxs_id euler_boundary;       /* Vb - Eb + Fb */
  hxs_id boundary_components;  /* connected boundary surfaces */
  hxs_id genus;                /* total genus of the boundary: (2*components - euler_boundary)/2 */
} hxs_validation_report;

/** Set struct_size; zero the rest. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_validation_report_init(hxs_validation_report* report);

/** Validate the mesh (computed once per handle, then cached).
 *  @param[in,out] report struct_size set by the caller
 *  @return HXS_OK (also for an invalid mesh: see report->valid), HXS_ERROR_INVALID_HANDLE,
 *          HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_VERSION_MISMATCH. Since: 0.1 */
HXS_API hxs_status hxs_mesh_validate(const hxs_mesh_t* mesh, hxs_validation_report* report);

/** Copy the ids of one kind of problem, ascending. Protocol as hxs_mesh_copy_vertices();
 *  also HXS_ERROR_OUT_OF_RANGE for an unknown kind. Since: 0.1 */
HXS_API hxs_status hxs_mesh_copy_problems(const hxs_mesh_t* mesh, hxs_problem kind, hxs_id* out_ids,
                                          hxs_id capacity, hxs_id* out_required);

/** A static English name of a problem kind ("non-manifold edge"); NULL for unknown kinds.
 *  Cannot fail. Thread safety: any. Since: 0.1 */
HXS_API const char* hxs_problem_string(hxs_problem kind);

/* ======================================================================================
 * Triangle surfaces (input of generation)
 *
 * An hxs_surface_t holds a triangle surface read from OFF, OBJ, STL or PLY.
 * ====================================================================================== */

typedef struct hxs_surface_s hxs_surface_t;

/** Read a triangle surface (OFF, OBJ, STL, PLY; polygons are refused).
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_IO, HXS_ERROR_FORMAT,
 *          HXS_ERROR_UNSUPPORTED (built without OpenMesh). Since: 0.1 */
HXS_API hxs_status hxs_surface_read(const char* path, hxs_surface_t** out_surface);
HXS_API hxs_status hxs_surface_num_vertices(const hxs_surface_t* surface, hxs_id* out_count);
HXS_API hxs_status hxs_surface_num_triangles(const hxs_surface_t* surface, hxs_id* out_count);
/** 3*num_vertices doubles; protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_surface_copy_vertices(const hxs_surface_t* surface, double* out_coordinates, hxs_id capacity,
                                             hxs_id* out_required);
/** 3*num_triangles ids; protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_surface_copy_triangles(const hxs_surface_t* surface, hxs_id* out_ids, hxs_id capacity,
                                              hxs_id* out_required);
/** NULL is a no-op. Cannot fail. Since: 0.1 */
HXS_API void hxs_surface_destroy(hxs_surface_t* surface);

/* ======================================================================================
 * Quality (issue 3) — section begins
 *
 * The 19 Verdict hexahedron metrics (C. Stimpson et al., "The Verdict Geometric Quality
 * Library", SAND2007-1751) and the 38 mesh statistics of dissertation Table 3.1. Values equal
 * those of VTK 9.1's vtkMeshQuality bit for bit (its Verdict is the reference), with one
 * deliberate exception: the edge ratio is the longest over the shortest of all 12 edges
 * (Verdict takes the longest of only 6). Verdict's conventions are kept: degenerate elements
 * give its sentinel 1e30 (or 0 for shape and shear), every value is clamped to [-1e30, 1e30],
 * the volume is the Jacobian at the centre, and the size metrics (relative size squared,
 * shape and size, shear and size) compare against a reference volume, by default the plain
 * mean of the signed hex volumes (vtkMeshQuality's choice). All metrics of a hex come from
 * one fused kernel; mesh evaluations are multi-threaded and give the same bits for any
 * thread count. Nothing is cached in the mesh handle.
 * ====================================================================================== */

/** Metric ids, in the order of Table 3.1; values pinned. */
typedef int32_t hxs_metric;
enum {
  HXS_METRIC_DIAGONAL = 0,
  HXS_METRIC_DIMENSION = 1,
  HXS_METRIC_DISTORTION = 2,
  HXS_METRIC_EDGE_RATIO = 3,
  HXS_METRIC_JACOBIAN = 4,
  HXS_METRIC_MAX_EDGE_RATIO = 5,
  HXS_METRIC_ASPECT_FROBENIUS = 6,      /* Verdict "max aspect Frobenius" */
  HXS_METRIC_MEAN_ASPECT_FROBENIUS = 7, /* Verdict "med aspect Frobenius" (mean of 8 corners) */
  HXS_METRIC_ODDY = 8,
  HXS_METRIC_RELATIVE_SIZE_SQUARED = 9,
  HXS_METRIC_SCALED_JACOBIAN = 10,
  HXS_METRIC_SHAPE = 11,
  HXS_METRIC_SHAPE_AND_SIZE = 12,
  HXS_METRIC_SHEAR = 13,
  HXS_METRIC_SHEAR_AND_SIZE = 14,
  HXS_METRIC_SKEW = 15,
  HXS_METRIC_STRETCH = 16,
  HXS_METRIC_TAPER = 17,
  HXS_METRIC_VOLUME = 18,
  HXS_METRIC_COUNT = 19 /* the metrics of 0.1; the report arrays keep this size forever */
};

/** Kinds of statistic. */
typedef int32_t hxs_statistic_kind;
enum { HXS_STATISTIC_MIN = 0, HXS_STATISTIC_MAX = 1, HXS_STATISTIC_AVERAGE = 2 };

/** The statistics of Table 3.1 are numbered 0..37: statistic 2m is the worst value of metric
 *  m (its minimum if larger is better, else its maximum; for the volume its minimum) and 2m+1
 *  its average (for the volume its maximum). Their keys, in order: min_diagonal avg_diagonal
 *  max_dimension avg_dimension min_distortion avg_distortion max_edge_ratio avg_edge_ratio
 *  min_jacobian avg_jacobian max_max_edge_ratio avg_max_edge_ratio max_aspect_frobenius
 *  avg_aspect_frobenius max_mean_aspect_frobenius avg_mean_aspect_frobenius max_oddy avg_oddy
 *  min_relative_size_squared avg_relative_size_squared min_scaled_jacobian avg_scaled_jacobian
 *  min_shape avg_shape min_shape_and_size avg_shape_and_size min_shear avg_shear
 *  min_shear_and_size avg_shear_and_size max_skew avg_skew min_stretch avg_stretch max_taper
 *  avg_taper min_volume max_volume. */
enum { HXS_STATISTIC_COUNT = 38 };

/** What is known about a metric. Strings are static. Unbounded range ends are +-INFINITY. */
typedef struct hxs_metric_info {
  size_t struct_size;          /* set by hxs_metric_info_init() */
  const char* name;            /* "scaled_jacobian": the stem of the statistics' keys */
  const char* title;           /* "scaled Jacobian" */
  const char* vtk_name;        /* vtkMeshQuality's measure: "ScaledJacobian" */
  int32_t trend;               /* +1: larger is better; -1: smaller is better */
  int32_t length_dimension;    /* the value scales as length^k: 0 (scale-free), 1 or 3 */
  double range_min, range_max; /* Table 3.1 "Range": the actual bounds */
  double bounds_min, bounds_max;         /* Table 3.1 "Range?": the bounds the study uses */
  double acceptable_min, acceptable_max; /* Verdict manual: well-behaved elements */
  double normal_min, normal_max;         /* Verdict manual: all but degenerate elements */
  double full_min, full_max;             /* Verdict manual: all elements */
  double unit_cube_value;                /* the value on the unit cube (reference volume 1) */
} hxs_metric_info;

/** Set struct_size; zero the rest. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_metric_info_init(hxs_metric_info* info);

/** Describe a metric.
 *  @param[in] metric     an HXS_METRIC_* id
 *  @param[in,out] out_info struct_size set by the caller (hxs_metric_info_init)
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL out_info), HXS_ERROR_OUT_OF_RANGE (unknown
 *          metric), HXS_ERROR_VERSION_MISMATCH (unknown struct_size)
 *  Ownership: the strings are static. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_metric_get_info(hxs_metric metric, hxs_metric_info* out_info);

/** What is known about a statistic. Strings are static. */
typedef struct hxs_statistic_info {
  size_t struct_size;      /* set by hxs_statistic_info_init() */
  const char* key;         /* JSON key: "min_scaled_jacobian" */
  const char* title;       /* Table 3.1 wording: "minimum Scaled Jacobian" */
  hxs_metric metric;       /* the metric summarised */
  hxs_statistic_kind kind; /* HXS_STATISTIC_MIN, _MAX or _AVERAGE */
  int32_t trend;           /* Table 3.1: +1 larger is better, -1 smaller is better */
} hxs_statistic_info;

/** Set struct_size; zero the rest. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_statistic_info_init(hxs_statistic_info* info);

/** Describe statistic `statistic` (0..HXS_STATISTIC_COUNT-1).
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_OUT_OF_RANGE,
 *          HXS_ERROR_VERSION_MISMATCH. Ownership: static strings. Thread safety: any.
 *  Since: 0.1 */
HXS_API hxs_status hxs_statistic_get_info(int32_t statistic, hxs_statistic_info* out_info);

/** Options of the mesh evaluations. */
typedef struct hxs_quality_options {
  size_t struct_size;       /* set by hxs_quality_options_init() */
  int32_t threads;          /* worker threads, >= 0; 0 (default) = all hardware threads */
  hxs_progress_fn progress; /* called on the calling thread; non-zero cancels; default NULL */
  void* user_data;          /* passed to progress; default NULL */
  int32_t use_reference_volume; /* 0 (default): the size metrics' reference volume is the
                                   mean signed hex volume; 1: reference_volume below */
  double reference_volume;      /* used when use_reference_volume is 1; default 0 */
} hxs_quality_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_quality_options_init(hxs_quality_options* options);

/** The quality report: per metric its extremes, the first hexes attaining them and its
 *  average, and the 38 statistics of Table 3.1. Set struct_size (hxs_quality_report_init)
 *  before the call. Minima and maxima skip NaN values (a hex collapsed to a point has NaN
 *  dimension and distortion), averages include every hex. For a mesh without hexes all values
 *  are 0 and all ids HXS_ID_INVALID. */
typedef struct hxs_quality_report {
  size_t struct_size;
  hxs_id num_hexes;
  double reference_volume; /* of the size metrics */
  double min[HXS_METRIC_COUNT];  /* indexed by hxs_metric */
  double max[HXS_METRIC_COUNT];
  double mean[HXS_METRIC_COUNT];
  hxs_id min_hex[HXS_METRIC_COUNT]; /* first hex with the minimum */
  hxs_id max_hex[HXS_METRIC_COUNT]; /* first hex with the maximum */
  /* Hexes whose value is a degenerate-element outcome: Verdict's +-1e30 sentinel or clamp, a
   * non-finite value, or for the two aspect Frobenius metrics a 1e30 corner hidden in the
   * maximum/mean (a corner Jacobian <= 1e-30). Shape and shear of such hexes are 0, which is
   * not counted. */
  hxs_id num_degenerate[HXS_METRIC_COUNT];
  double statistics[HXS_STATISTIC_COUNT];   /* Table 3.1, see HXS_STATISTIC_COUNT */
  hxs_id statistic_hex[HXS_STATISTIC_COUNT]; /* the hex attaining it; HXS_ID_INVALID for averages */
} hxs_quality_report;

/** Set struct_size; zero the rest. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_quality_report_init(hxs_quality_report* report);

/** Evaluate all metrics on every hex and summarise them, with default options.
 *  @param[in,out] report struct_size set by the caller
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL report),
 *          HXS_ERROR_VERSION_MISMATCH (report->struct_size), HXS_ERROR_OUT_OF_MEMORY
 *  Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_quality_evaluate(const hxs_mesh_t* mesh, hxs_quality_report* report);

/** hxs_quality_evaluate() with options (NULL = defaults).
 *  @return as hxs_quality_evaluate(), HXS_ERROR_INVALID_ARGUMENT (negative threads),
 *          HXS_ERROR_VERSION_MISMATCH (options->struct_size), HXS_ERROR_CANCELLED (the
 *          progress callback returned non-zero; *report is untouched)
 *  Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_quality_evaluate_with(const hxs_mesh_t* mesh, const hxs_quality_options* options,
                                             hxs_quality_report* report);

/** Copy one metric of every hex: num_hexes doubles, in hex order.
 *  @param[out] out_values  NULL to query *out_required only
 *  @param[in] capacity     doubles available in out_values
 *  @param[out] out_required num_hexes (may be NULL when out_values is not)
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_OUT_OF_RANGE (unknown metric), HXS_ERROR_BUFFER_TOO_SMALL (nothing
 *          written), HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: caller owns the buffer. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_quality_per_hex(const hxs_mesh_t* mesh, hxs_metric metric, double* out_values, hxs_id capacity,
                                       hxs_id* out_required);

/** hxs_quality_per_hex() with options (NULL = defaults); also HXS_ERROR_VERSION_MISMATCH and
 *  HXS_ERROR_CANCELLED (nothing written). Since: 0.1 */
HXS_API hxs_status hxs_quality_per_hex_with(const hxs_mesh_t* mesh, hxs_metric metric,
                                            const hxs_quality_options* options, double* out_values, hxs_id capacity,
                                            hxs_id* out_required);

/** Copy all metrics of every hex: HXS_METRIC_COUNT*num_hexes doubles, metric-major (the value
 *  of metric m on hex h at out_values[m*num_hexes + h]), from one pass. Protocol and statuses
 *  as hxs_quality_per_hex_with() (no unknown metric). Since: 0.1 */
HXS_API hxs_status hxs_quality_per_hex_all(const hxs_mesh_t* mesh, const hxs_quality_options* options,
                                           double* out_values, hxs_id capacity, hxs_id* out_required);

/** All metrics of one hexahedron given by its corners, no mesh needed.
 *  @param[in] corners          24 doubles: the 8 corners' xyz in VTK_HEXAHEDRON order
 *  @param[in] reference_volume of the size metrics (0 makes them 0, as in Verdict)
 *  @param[out] out_values      HXS_METRIC_COUNT doubles, indexed by hxs_metric
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL pointer)
 *  Ownership: caller's arrays. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_quality_hex_metrics(const double* corners, double reference_volume, double* out_values);

/* ======================================================================================
 * Quality — section ends
 * ====================================================================================== */

/* ======================================================================================
 * Structure (issue 4) — section begins
 *
 * An hxs_structure_t holds the global structure of a mesh (dissertation ch. 2 and §6.1),
 * extracted once by hxs_structure_extract() and immutable afterwards; it owns its data and
 * outlives the mesh (only the two write functions need the mesh again).
 * - Singularity graph: singular edges are maximal chains of irregular mesh edges (interior
 *   valence != 4, boundary valence != 2) of one valence and kind, split wherever the valence
 *   or the interior/boundary status changes; open ones end at singular nodes, closed ones are
 *   loops. A plain box has 12 singular edges (valence 1) and 8 singular nodes.
 * - Base-complex: nodes (mesh vertices), edges (chains of mesh edges between nodes, singular
 *   or regular), patches (quad sets bounded by 4 edges, between one or two components) and
 *   components (hexes flood-filled between patches). Each component is a structured block:
 *   every hex has its (i,j,k) inside it, every component its dimensions and 8 corners. A
 *   component that is not a topological cube is reported as degenerate (never an error).
 * - Sheets (classes of parallel base-complex edges) and chords (classes of opposite patches),
 *   each with its components, middle and side parts, open or closed, and its configuration.
 * Ids of all these are 0-based and numbered deterministically. Counts equal those of the
 * reference implementation the dissertation's published numbers come from.
 * ====================================================================================== */

typedef struct hxs_structure_s hxs_structure_t;

/** Options for hxs_structure_extract_with(). */
typedef struct hxs_structure_options {
  size_t struct_size;       /* set by hxs_structure_options_init() */
  hxs_progress_fn progress; /* called with fractions 0..1; non-zero return cancels; default NULL */
  void* user_data;          /* passed to progress; default NULL */
} hxs_structure_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_structure_options_init(hxs_structure_options* options);

/** Extract the singularity graph, base-complex, sheets and chords of a mesh.
 *  @param[in] mesh            a manifold hex mesh (inverted or poor elements are fine)
 *  @param[out] out_structure  the new structure, NULL on failure
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out_structure),
 *          HXS_ERROR_INVALID_MESH (not manifold, or a hex repeats a vertex: the message names
 *          the first offending quad, edge, vertex or hex), HXS_ERROR_UNSUPPORTED (more than
 *          2^31-1 elements), HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_structure with hxs_structure_destroy.
 *  Thread safety: per handle (the mesh may be used concurrently by const calls). Since: 0.1 */
HXS_API hxs_status hxs_structure_extract(const hxs_mesh_t* mesh, hxs_structure_t** out_structure);

/** hxs_structure_extract() with options (NULL = defaults).
 *  @return as hxs_structure_extract(), and HXS_ERROR_VERSION_MISMATCH (unknown struct_size),
 *          HXS_ERROR_CANCELLED (the progress callback returned non-zero; no structure)
 *  Since: 0.1 */
HXS_API hxs_status hxs_structure_extract_with(const hxs_mesh_t* mesh, const hxs_structure_options* options,
                                              hxs_structure_t** out_structure);

/** Destroy a structure. NULL is a no-op. Cannot fail. Since: 0.1 */
HXS_API void hxs_structure_destroy(hxs_structure_t* structure);

/** Counts. Singular edges and nodes of the singularity graph; nodes, edges, patches and
 *  components of the base-complex (|BC| is the structure's complexity); sheets and chords;
 *  components that are not topological cubes.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out_count)
 *  Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_structure_num_singular_edges(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_singular_nodes(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_nodes(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_edges(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_patches(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_components(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_sheets(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_chords(const hxs_structure_t* structure, hxs_id* out_count);
HXS_API hxs_status hxs_structure_num_degenerate_components(const hxs_structure_t* structure, hxs_id* out_count);

/** Number of singular edges of a valence (interior and boundary ones together).
 *  @param[in] valence  hexes around each of the edge's mesh edges, >= 1
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out_count,
 *          valence < 1). Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_structure_num_singular_edges_of_valence(const hxs_structure_t* structure, int32_t valence,
                                                               hxs_id* out_count);

/** Copy the singular edges: 5 values each: valence, boundary (0/1), closed (0/1), start and
 *  end singular node (HXS_ID_INVALID for a loop without node; a loop through one node has it
 *  at both ends). Protocol as hxs_mesh_copy_vertices() (5*num_singular_edges values).
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_BUFFER_TOO_SMALL. Ownership: caller owns the buffer.
 *  Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_singular_edges(const hxs_structure_t* structure, hxs_id* out_values,
                                                     hxs_id capacity, hxs_id* out_required);

/** The singular edges as vertex chains (ragged). Offsets: num_singular_edges+1 values; edge s
 *  has the mesh vertices offsets[s] .. offsets[s+1]-1 of hxs_structure_copy_singular_edge_vertices(),
 *  k+1 vertices for k mesh edges, the first repeated at the end of a closed edge. Each call
 *  follows the protocol of hxs_mesh_copy_vertices().
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_BUFFER_TOO_SMALL. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_singular_edge_offsets(const hxs_structure_t* structure, hxs_id* out_offsets,
                                                            hxs_id capacity, hxs_id* out_required);
HXS_API hxs_status hxs_structure_copy_singular_edge_vertices(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                             hxs_id capacity, hxs_id* out_required);

/** Copy the mesh vertex of every singular node (num_singular_nodes values). Protocol as
 *  hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_singular_nodes(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                     hxs_id capacity, hxs_id* out_required);

/** Copy the mesh vertex of every base-complex node (num_nodes values). Protocol as
 *  hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_nodes(const hxs_structure_t* structure, hxs_id* out_vertices, hxs_id capacity,
                                            hxs_id* out_required);

/** Copy the base-complex edges: 4 values each: start node, end node, the singular edge it
 *  lies on (HXS_ID_INVALID if regular), boundary (0/1). Protocol as hxs_mesh_copy_vertices().
 *  Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_edges(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                            hxs_id* out_required);

/** The base-complex edges as vertex chains (ragged), as the singular-edge pair above:
 *  num_edges+1 offsets, then the mesh vertices of each chain from its start node to its end
 *  node. Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_edge_offsets(const hxs_structure_t* structure, hxs_id* out_offsets,
                                                   hxs_id capacity, hxs_id* out_required);
HXS_API hxs_status hxs_structure_copy_edge_vertices(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                    hxs_id capacity, hxs_id* out_required);

/** Copy the patches: 6 values each: its 4 corner nodes in cyclic order (HXS_ID_INVALID for a
 *  degenerate patch), its 2 components (the second HXS_ID_INVALID on the boundary).
 *  Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_patches(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                              hxs_id* out_required);

/** Copy the component of every hex (num_hexes values). Protocol as hxs_mesh_copy_vertices().
 *  Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_hex_components(const hxs_structure_t* structure, hxs_id* out_components,
                                                     hxs_id capacity, hxs_id* out_required);

/** Copy every hex's (i,j,k) inside its component's block: 3*num_hexes values, 0 <= i < ni
 *  etc.; -1 -1 -1 for hexes of degenerate components. Protocol as hxs_mesh_copy_vertices().
 *  Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_hex_ijk(const hxs_structure_t* structure, hxs_id* out_ijk, hxs_id capacity,
                                              hxs_id* out_required);

/** Copy every component's block dimensions (ni, nj, nk): 3*num_components values, 0 0 0 for a
 *  degenerate component. Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_component_dims(const hxs_structure_t* structure, hxs_id* out_dims,
                                                     hxs_id capacity, hxs_id* out_required);

/** Copy every component's 8 corner vertices (mesh vertex ids) in VTK_HEXAHEDRON order: corner
 *  0 at block position (0,0,0), 1 at (ni,0,0), 2 at (ni,nj,0), 3 at (0,nj,0), 4..7 the same at
 *  nk. 8*num_components values, HXS_ID_INVALID for a
 *  degenerate component. Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_component_corners(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                        hxs_id capacity, hxs_id* out_required);

/** Copy the ids of the degenerate components (not topological cubes), ascending. Protocol as
 *  hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_degenerate_components(const hxs_structure_t* structure, hxs_id* out_ids,
                                                            hxs_id capacity, hxs_id* out_required);

/** Why components or patches are degenerate, one line each ("component 7 (12 hexes) is not a
 *  topological cube: ..."), into a caller buffer; *out_required includes the NUL; "" if none.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT,
 *          HXS_ERROR_BUFFER_TOO_SMALL. Since: 0.1 */
HXS_API hxs_status hxs_structure_get_problems(const hxs_structure_t* structure, char* out_text, size_t capacity,
                                              size_t* out_required);

/** Sheet and chord configurations (§6.1.2.1), a bit set; 0 = regular. */
typedef int32_t hxs_configuration;
enum {
  HXS_CONFIGURATION_REGULAR = 0,
  HXS_CONFIGURATION_TANGENT_NODE = 1,  /* a node on more than one middle edge / middle patch */
  HXS_CONFIGURATION_TANGENT_EDGE = 2,  /* a side edge with its components in several runs */
  HXS_CONFIGURATION_TANGENT_PATCH = 4, /* a side patch with members on both sides */
  HXS_CONFIGURATION_TANGLED = 8,       /* a component in the sheet / chord twice */
  HXS_CONFIGURATION_DEGENERATE = 16    /* touches a degenerate component */
};

/** The parts of a sheet or chord, for hxs_structure_copy_sheet_members(). For a sheet the
 *  middle edges are its class of parallel edges (SEm) and the middle patches those beside them
 *  (SPm); for a chord the middle patches are its class of parallel patches (CPm) and the middle
 *  edges theirs (CEm). Side parts are the components' other edges/patches (SEs/SPs, CEs/CPs). */
typedef int32_t hxs_member;
enum {
  HXS_MEMBER_COMPONENTS = 0,
  HXS_MEMBER_MIDDLE_EDGES = 1,
  HXS_MEMBER_SIDE_EDGES = 2,
  HXS_MEMBER_MIDDLE_PATCHES = 3,
  HXS_MEMBER_SIDE_PATCHES = 4,
  HXS_MEMBER_NODES = 5,
  HXS_MEMBER_TANGLED_COMPONENTS = 6,
  HXS_MEMBER_TANGENT_NODES = 7,
  HXS_MEMBER_TANGENT_EDGES = 8,
  HXS_MEMBER_TANGENT_PATCHES = 9
};

/** Copy the sheets: 2 values each: closed (0/1: no middle edge on the boundary) and the
 *  hxs_configuration bits. Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_sheets(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                             hxs_id* out_required);

/** Copy the chords: 2 values each: closed (0/1: no middle patch on the boundary) and the
 *  hxs_configuration bits. Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_chords(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                             hxs_id* out_required);

/** Copy one part of a sheet or chord (ids ascending). Protocol as hxs_mesh_copy_vertices().
 *  @param[in] sheet / chord  0 <= id < num_sheets / num_chords
 *  @param[in] kind           an hxs_member
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_OUT_OF_RANGE
 *          (id or kind), HXS_ERROR_BUFFER_TOO_SMALL. Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_sheet_members(const hxs_structure_t* structure, hxs_id sheet, hxs_member kind,
                                                    hxs_id* out_ids, hxs_id capacity, hxs_id* out_required);
HXS_API hxs_status hxs_structure_copy_chord_members(const hxs_structure_t* structure, hxs_id chord, hxs_member kind,
                                                    hxs_id* out_ids, hxs_id capacity, hxs_id* out_required);

/** Copy the sheet of every base-complex edge (num_edges values; each edge is in exactly one
 *  sheet's middle edges). Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_edge_sheets(const hxs_structure_t* structure, hxs_id* out_sheets,
                                                  hxs_id capacity, hxs_id* out_required);

/** Copy the chord of every patch (num_patches values; each patch is in exactly one chord's
 *  middle patches). Protocol as hxs_mesh_copy_vertices(). Since: 0.1 */
HXS_API hxs_status hxs_structure_copy_patch_chords(const hxs_structure_t* structure, hxs_id* out_chords,
                                                   hxs_id capacity, hxs_id* out_required);

/** Write the singular edges as legacy VTK polylines (ASCII) for viewing, atomically. Cell data:
 *  valence, boundary, closed, singular_edge.
 *  @param[in] mesh  the mesh the structure was extracted from (for the coordinates)
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL path, another
 *          mesh), HXS_ERROR_IO. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_structure_write_singular_edges(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                                      const char* path);

/** Write the base-complex wireframe (one polyline per base-complex edge) as legacy VTK, as
 *  hxs_structure_write_singular_edges(). Cell data: valence (components around),
 *  singular_valence (0 if regular), sheet, boundary, edge. Since: 0.1 */
HXS_API hxs_status hxs_structure_write_wireframe(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                                 const char* path);

/* ======================================================================================
 * Structure — section ends
 * ====================================================================================== */

/* ======================================================================================
 * Metric study (hand-written section: to move into the API description when it lands)
 *
 * The quality-metric study of dissertation ch. 7. A dataset (hxs_dataset_t) holds the
 * perturbed samples of one input mesh made by Algorithm 4: first the Hmin samples (level 1,
 * ids 0 .. num_minimum-1, each aiming one of the 11 minimum statistics at one of alpha
 * sub-ranges), then the Have samples (level 2, ids num_minimum .. num_samples-1, each aiming
 * one of 10 average statistics of its Hmin parent at one of beta sub-ranges). Every sample
 * has the input's connectivity and its own coordinates; none has an inverted hex. The same
 * seed gives the same bytes for any thread count.
 *
 * hxs_dataset_evaluate() gives the data matrix: one row per sample with the 38 statistics
 * of Table 3.1 then, per application, the largest and smallest non-trivial eigenvalue of its
 * FEM system (Max.E., Min.E.; trilinear hexes, 2x2x2 Gauss). Rows can be computed in any
 * pieces (the CLI splits them over MPI ranks) and are the same bits whichever way.
 * hxs_correlation_matrix() and hxs_ward_clustering() work on any such matrix; a study handle
 * (hxs_study_t) collects the rows of one or more models and writes the whole analysis
 * (averaged correlation, Ward groups, rankings by |r|, findings, CSV, SVG, summary.json).
 * ====================================================================================== */

/** FEM applications of the study; values pinned. */
typedef int32_t hxs_fem_application;
enum {
  HXS_FEM_ELASTICITY = 0, /* linear elasticity, null space: the 6 rigid-body motions */
  HXS_FEM_POISSON = 1,    /* the Laplacian, null space: the constants */
  HXS_FEM_STOKES = 2,     /* velocity Laplacian on the kernel of the Q0 divergence (Eq. 7.5) */
  HXS_FEM_COUNT = 3
};

typedef struct hxs_dataset_s hxs_dataset_t;
typedef struct hxs_study_s hxs_study_t;

/** Options of hxs_dataset_generate(); defaults as in the dissertation's Table 7.1. */
typedef struct hxs_dataset_options {
  size_t struct_size;       /* set by hxs_dataset_options_init() */
  int32_t alpha;            /* sub-ranges per minimum statistic, 1..1000; default 8 */
  int32_t beta;             /* sub-ranges per average statistic, 0..1000 (0: Hmin only); default 8 */
  int32_t max_trials;       /* Imax, trials per target, 1..100; default 5 */
  double noise;             /* initial noise s as a fraction of the mean edge length, (0, 1]; default 0.1 */
  double vertex_fraction;   /* level 2: chance that an interior vertex moves, (0, 1]; default 0.5 */
  int64_t seed;             /* any value; default 1 */
  int32_t threads;          /* >= 0; 0 (default) = all hardware threads; the result does not depend on it */
  hxs_progress_fn progress; /* may be NULL (default); non-zero cancels */
  void* user_data;          /* passed to progress; default NULL */
} hxs_dataset_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_dataset_options_init(hxs_dataset_options* options);

/** Make the perturbed dataset of a mesh (Algorithm 4).
 *  @param[in] options  NULL = defaults
 *  @param[out] out_dataset  the new dataset; NULL on failure
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out_dataset,
 *          option out of range, no hexes, zero mean edge length), HXS_ERROR_INVALID_MESH (a
 *          hex repeats a vertex), HXS_ERROR_VERSION_MISMATCH, HXS_ERROR_CANCELLED,
 *          HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_dataset with hxs_dataset_destroy(); it does not borrow
 *  the mesh. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_dataset_generate(const hxs_mesh_t* mesh, const hxs_dataset_options* options,
                                        hxs_dataset_t** out_dataset);

/** Destroy a dataset. NULL is a no-op. Cannot fail. Thread safety: not while in use. Since: 0.1 */
HXS_API void hxs_dataset_destroy(hxs_dataset_t* dataset);

/** Counts of a dataset.
 *  @param[out] out_samples  all samples; out_minimum: the Hmin ones (ids 0..out_minimum-1);
 *              out_vertices: vertices per sample. Each may be NULL.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_dataset_get_counts(const hxs_dataset_t* dataset, hxs_id* out_samples, hxs_id* out_minimum,
                                          hxs_id* out_vertices);

/** What one sample aimed at.
 *  @param[out] out_level  1 (Hmin) or 2 (Have); out_statistic: the controlled statistic
 *              (0..37, Table 3.1 order); out_sub_range: 0 = lowest; out_parent: the Hmin
 *              sample it was made from (HXS_ID_INVALID for level 1). Each may be NULL.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_OUT_OF_RANGE (sample). Since: 0.1 */
HXS_API hxs_status hxs_dataset_get_sample(const hxs_dataset_t* dataset, hxs_id sample, int32_t* out_level,
                                          int32_t* out_statistic, int32_t* out_sub_range, hxs_id* out_parent);

/** Copy one sample's coordinates: 3*num_vertices doubles, xyz interleaved (its connectivity
 *  is the input mesh's). Protocol as hxs_mesh_copy_vertices().
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_OUT_OF_RANGE (sample),
 *          HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_BUFFER_TOO_SMALL (nothing written)
 *  Ownership: caller owns the buffer. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_dataset_copy_sample_coordinates(const hxs_dataset_t* dataset, hxs_id sample, double* out_xyz,
                                                       hxs_id capacity, hxs_id* out_required);

/** Write the dataset as one file, atomically: a text header ("hexstruct-dataset 1", then
 *  "vertices V", "hexes H", "samples S", S lines "level statistic sub_range parent", then the
 *  line "binary"), followed by 8*H little-endian int64 vertex ids (VTK_HEXAHEDRON order) and
 *  S*3*V little-endian float64 coordinates, sample after sample (numpy.fromfile reads them).
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL path),
 *          HXS_ERROR_IO. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_dataset_write(const hxs_dataset_t* dataset, const char* path);

/** Options of the FEM eigenvalues and the sample evaluation. */
typedef struct hxs_study_options {
  size_t struct_size;        /* set by hxs_study_options_init() */
  const char* applications;  /* comma-separated "elasticity,poisson,stokes" in column order;
                                NULL (default) = all three in that order; copied by the callee */
  double lame_lambda;        /* elasticity, >= 0; default 1 */
  double lame_mu;            /* elasticity, > 0; default 1 */
  double tolerance;          /* relative eigen-residual, (0, 0.1]; default 1e-6 */
  int32_t max_iterations;    /* per eigenvalue, 1..100000; default 500 */
  int32_t threads;           /* >= 0; 0 (default) = all hardware threads; values do not depend on it */
  hxs_progress_fn progress;  /* may be NULL (default); non-zero cancels */
  void* user_data;           /* passed to progress */
} hxs_study_options;

/** Set struct_size and every default. NULL is a no-op. Thread safety: any. Since: 0.1 */
HXS_API void hxs_study_options_init(hxs_study_options* options);

/** The number of columns of the data matrix for these options: 38 + 2 per application.
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL out, unknown or repeated application),
 *          HXS_ERROR_VERSION_MISMATCH. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_study_num_columns(const hxs_study_options* options, hxs_id* out_columns);

/** The key of a column: the statistic keys of Table 3.1 ("min_scaled_jacobian", ...), then
 *  "max_eigen_<app>", "min_eigen_<app>" per application.
 *  @param[out] out_key  a static string
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_OUT_OF_RANGE (column),
 *          HXS_ERROR_VERSION_MISMATCH. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_study_column_key(const hxs_study_options* options, hxs_id column, const char** out_key);

/** Rows first .. first+count-1 of the data matrix of a dataset, row-major (count *
 *  hxs_study_num_columns() doubles). An eigenvalue whose solver did not converge is NaN.
 *  Computed before anything is written.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_OUT_OF_RANGE
 *          (rows outside the dataset), HXS_ERROR_BUFFER_TOO_SMALL (nothing written),
 *          HXS_ERROR_INVALID_MESH, HXS_ERROR_UNSUPPORTED (built without the solvers),
 *          HXS_ERROR_VERSION_MISMATCH, HXS_ERROR_CANCELLED, HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: caller owns the buffer. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_dataset_evaluate(const hxs_dataset_t* dataset, const hxs_study_options* options, hxs_id first,
                                        hxs_id count, double* out_values, hxs_id capacity, hxs_id* out_required);

/** The smallest non-trivial and the largest eigenvalue of one application's FEM system on a
 *  mesh (the plain Rayleigh quotient x'Ax/x'x, as the dissertation; null spaces removed).
 *  options->applications and threads are ignored.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL out, bad Lame
 *          parameters), HXS_ERROR_OUT_OF_RANGE (application), HXS_ERROR_INVALID_MESH (no hexes,
 *          an inverted or degenerate hex), HXS_ERROR_NOT_CONVERGED, HXS_ERROR_UNSUPPORTED,
 *          HXS_ERROR_VERSION_MISMATCH. Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_mesh_fem_eigenvalues(const hxs_mesh_t* mesh, hxs_fem_application application,
                                            const hxs_study_options* options, double* out_smallest,
                                            double* out_largest);

/** Pearson correlation matrix (Eq. 7.1-7.2) of the columns of a row-major num_samples x
 *  num_columns matrix: num_columns^2 doubles. A constant column has r = 0 with every other.
 *  Protocol as hxs_mesh_copy_vertices().
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL values, fewer than 2 samples, a value not
 *          finite), HXS_ERROR_BUFFER_TOO_SMALL. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_correlation_matrix(const double* values, hxs_id num_samples, hxs_id num_columns,
                                          double* out_matrix, hxs_id capacity, hxs_id* out_required);

/** Ward agglomerative clustering (Lance-Williams update, Eq. 7.3-7.4) of the rows of a
 *  row-major num_rows x num_columns feature matrix (for the study: |C|), cut into k groups:
 *  num_rows group ids 0..k-1, numbered in order of their first row. Protocol as
 *  hxs_mesh_copy_vertices().
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT (NULL features, no rows, k outside
 *          1..num_rows, a value not finite), HXS_ERROR_BUFFER_TOO_SMALL. Thread safety: any.
 *  Since: 0.1 */
HXS_API hxs_status hxs_ward_clustering(const double* features, hxs_id num_rows, hxs_id num_columns, int32_t k,
                                       int32_t* out_groups, hxs_id capacity, hxs_id* out_required);

/** A study collecting the data matrices of one or more models.
 *  @param[in] options  the applications fix the columns (NULL = defaults)
 *  @param[in] k  Ward groups, 1..num_columns
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_VERSION_MISMATCH
 *  Ownership: destroy with hxs_study_destroy(). Thread safety: per handle. Since: 0.1 */
HXS_API hxs_status hxs_study_create(const hxs_study_options* options, int32_t k, hxs_study_t** out_study);

/** Destroy a study. NULL is a no-op. Cannot fail. Since: 0.1 */
HXS_API void hxs_study_destroy(hxs_study_t* study);

/** Add one model: its name (file stem in the outputs), hex count, Hmin count and data matrix
 *  (num_samples rows of hxs_dataset_evaluate(), copied). Rows with a NaN are left out of the
 *  correlation. Discards an earlier analysis.
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (NULL name or values,
 *          negative counts). Thread safety: none on this handle. Since: 0.1 */
HXS_API hxs_status hxs_study_add_model(hxs_study_t* study, const char* name, hxs_id num_hexes,
                                       hxs_id num_minimum_samples, const double* values, hxs_id num_samples);

/** Copy the averaged correlation matrix (num_columns^2 doubles, row-major), analysing first
 *  if needed. Protocol as hxs_mesh_copy_vertices().
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT (no model, a model
 *          with fewer than 2 usable samples), HXS_ERROR_BUFFER_TOO_SMALL. Thread safety: none
 *  on this handle (the analysis is cached). Since: 0.1 */
HXS_API hxs_status hxs_study_copy_correlation(hxs_study_t* study, double* out_matrix, hxs_id capacity,
                                              hxs_id* out_required);

/** Copy the Ward group of every column (num_columns ids 0..k-1), as hxs_study_copy_correlation().
 *  Since: 0.1 */
HXS_API hxs_status hxs_study_copy_groups(hxs_study_t* study, int32_t* out_groups, hxs_id capacity,
                                         hxs_id* out_required);

/** Write the analysis into an existing folder: summary.json (samples, models, metrics,
 *  applications, correlation, clusters, rankings, findings, seconds), report.md, CSV tables
 *  and SVG pictures, each file atomically.
 *  @param[in] seconds  the run time to record
 *  @return HXS_OK, HXS_ERROR_INVALID_HANDLE, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_IO.
 *  Thread safety: none on this handle. Since: 0.1 */
HXS_API hxs_status hxs_study_write(hxs_study_t* study, const char* folder, double seconds);

/* ======================================================================================
 * Metric study — section ends
 * ====================================================================================== */

#ifdef __cplusplus
}
#endif

#endif /* HEXSTRUCT_H */

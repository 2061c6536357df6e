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
  HXS_FEATURE_SURFACES = 2  /* OFF/OBJ/STL/PLY triangle surfaces (the OpenMesh part) */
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
 *  @return HXS_OK, HXS_ERROR_INVALID_ARGUMENT, HXS_ERROR_IO (cannot open or read),
 *          HXS_ERROR_FORMAT (malformed: the message names file, line and problem),
 *          HXS_ERROR_OUT_OF_RANGE (a hex uses a missing vertex), HXS_ERROR_INVALID_MESH
 *          (NaN/Inf coordinate), HXS_ERROR_UNSUPPORTED (.vtu without the VTK part),
 *          HXS_ERROR_OUT_OF_MEMORY
 *  Ownership: the caller destroys *out_mesh. Thread safety: any. Since: 0.1 */
HXS_API hxs_status hxs_mesh_read(const char* path, hxs_mesh_t** out_mesh);

/** hxs_mesh_read() with options (NULL = defaults).
 *  @return as hxs_mesh_read(), and HXS_ERROR_VERSION_MISMATCH for an unknown struct_size.
 *  Since: 0.1 */
HXS_API hxs_status hxs_mesh_read_with(const char* path, const hxs_read_options* options, hxs_mesh_t** out_mesh);

/** A named data array to write beside a mesh. */
typedef struct hxs_data_array {
  const char* name;      /* UTF-8, no whitespace */
  int32_t on_cells;      /* 1: one entry per hex; 0: one entry per vertex */
  int32_t components;    /* values per entry, 1..9 */
  const double* values;  /* entries * components doubles */
} hxs_data_array;

/** Options for hxs_mesh_write(). */
typedef struct hxs_write_options {
  size_t struct_size;           /* set by hxs_write_options_init() */
  hxs_format format;            /* HXS_FORMAT_AUTO (default): from the file extension */
  int32_t binary;               /* legacy VTK: 1 = binary body; default 0 (ASCII) */
  const hxs_data_array* arrays; /* written as point/cell data (VTK and VTU); default NULL */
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
 * ====================================================================================== */

/* ======================================================================================
 * Quality — section ends
 * ====================================================================================== */

/* ======================================================================================
 * Structure (issue 4) — section begins
 * ====================================================================================== */

/* ======================================================================================
 * Structure — section ends
 * ====================================================================================== */

#ifdef __cplusplus
}
#endif

#endif /* HEXSTRUCT_H */

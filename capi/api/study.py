# SPDX-License-Identifier: BSD-3-Clause
# Metric study (dissertation ch. 7): perturbed datasets, data matrix, FEM eigenvalues,
# correlation, Ward clustering, the study handle that writes the analysis.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 60

section("Metric study",
        "The quality-metric study of dissertation ch. 7. A dataset (hxs_dataset_t) holds the perturbed\n"
        "samples of one input mesh made by Algorithm 4: first the Hmin samples (level 1, ids\n"
        "0 .. num_minimum-1, each aiming one of the 11 minimum statistics at one of alpha sub-ranges),\n"
        "then the Have samples (level 2, ids num_minimum .. num_samples-1, each aiming one of 10 average\n"
        "statistics of its Hmin parent at one of beta sub-ranges). Every sample has the input's\n"
        "connectivity and its own coordinates; none has an inverted hex. The same seed gives the same\n"
        "bytes for any thread count.\n"
        "hxs_dataset_evaluate() gives the data matrix: one row per sample with the 38 statistics of\n"
        "Table 3.1 then, per application, the largest and the smallest non-trivial eigenvalue of its FEM\n"
        "system (Max.E., Min.E.; trilinear hexes, 2x2x2 Gauss). Rows can be computed in any pieces (the\n"
        "CLI splits them over MPI ranks) and are the same bits whichever way. hxs_correlation_matrix()\n"
        "and hxs_ward_clustering() work on any such matrix; a study (hxs_study_t) collects the rows of one\n"
        "or more models and writes the whole analysis (averaged correlation, Ward groups, rankings by\n"
        "|r|, findings, CSV, SVG, summary.json).")

enum("hxs_fem_application", "FEM applications of the study; values pinned.", [
    ("HXS_FEM_ELASTICITY", 0, "linear elasticity; null space: the 6 rigid-body motions"),
    ("HXS_FEM_POISSON", 1, "the Laplacian; null space: the constants"),
    ("HXS_FEM_STOKES", 2, "velocity Laplacian on the kernel of the Q0 divergence (Eq. 7.5)"),
    ("HXS_FEM_COUNT", 3, "the number of applications today"),
])

handle("dataset", "A perturbed dataset of one mesh (hxs_dataset_generate); destroy with hxs_dataset_destroy.")
handle("study", "A study of one or more models (hxs_study_create); destroy with hxs_study_destroy.")

struct("hxs_dataset_options", "Options of hxs_dataset_generate(); defaults as the dissertation's Table 7.1.", [
    field("int32_t", "alpha", "sub-ranges per minimum statistic, 1..1000; default 8", default="8"),
    field("int32_t", "beta", "sub-ranges per average statistic, 0..1000 (0: Hmin only); default 8", default="8"),
    field("int32_t", "max_trials", "Imax, trials per target, 1..100; default 5", default="5"),
    field("double", "noise", "initial noise s as a fraction of the mean edge length, (0, 1]; default 0.1",
          default="0.1"),
    field("double", "vertex_fraction", "level 2: chance that an interior vertex moves, (0, 1]; default 0.5",
          default="0.5"),
    field("int64_t", "seed", "any value; default 1", default="1"),
    field("int32_t", "threads", ">= 0; 0 (default) = all hardware threads; the result does not depend on it",
          default="0"),
    field("hxs_progress_fn", "progress", "may be NULL (default); non-zero cancels", default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
])

function("hxs_dataset_generate", "Make the perturbed dataset of a mesh (Algorithm 4).",
         [Handle("mesh"), Options("hxs_dataset_options"), HandleOut("dataset")],
         statuses=[("INVALID_ARGUMENT", "an option out of range, no hexes, a zero mean edge length"),
                   ("INVALID_MESH", "a hex repeats a vertex"), ("CANCELLED", "the progress callback returned non-zero"),
                   ("OUT_OF_MEMORY", "")],
         ownership="the caller destroys *out_dataset with hxs_dataset_destroy; it does not borrow the mesh")
function("hxs_dataset_destroy", "Destroy a dataset. NULL is a no-op.", [Handle("dataset", mutable=True)],
         returns="void", threads="per handle (never while the dataset is in use)")
function("hxs_dataset_num_samples", "Number of samples (Hmin and Have).", [Handle("dataset"), Count()])
function("hxs_dataset_num_minimum_samples", "Number of Hmin samples (ids 0 .. count-1; the Have ones follow).",
         [Handle("dataset"), Count()])
function("hxs_dataset_get_sample", "What one sample aimed at.", [
    Handle("dataset"), Value("hxs_id", "sample", "0 <= sample < hxs_dataset_num_samples()"),
    ScalarOut("int32_t", "out_level", "1 (Hmin) or 2 (Have)"),
    ScalarOut("int32_t", "out_statistic", "the controlled statistic (0..37, Table 3.1 order)"),
    ScalarOut("int32_t", "out_sub_range", "0 = the lowest"),
    ScalarOut("hxs_id", "out_parent", "the Hmin sample it was made from; HXS_ID_INVALID for level 1")],
    statuses=[("OUT_OF_RANGE", "sample")])
function("hxs_dataset_copy_sample_coordinates",
         "Copy one sample's coordinates: 3*num_vertices doubles, xyz interleaved (its connectivity is the\n"
         "input mesh's).", [Handle("dataset"), Value("hxs_id", "sample", "0 <= sample < hxs_dataset_num_samples()"),
                             Copy("double", "out_xyz", width=3)], statuses=[("OUT_OF_RANGE", "sample")])
function("hxs_dataset_write",
         "Write the dataset as one file, atomically: a text header (\"hexstruct-dataset 1\", then\n"
         "\"vertices V\", \"hexes H\", \"samples S\", S lines \"level statistic sub_range parent\", then the\n"
         "line \"binary\"), followed by 8*H little-endian int64 vertex ids (VTK_HEXAHEDRON order) and\n"
         "S*3*V little-endian float64 coordinates, sample after sample (numpy.fromfile reads them).",
         [Handle("dataset"), Text("path", file="write")], statuses=[("IO", "the file could not be written")])

struct("hxs_study_options", "Options of the FEM eigenvalues and the sample evaluation.", [
    field("const char*", "applications", "comma-separated \"elasticity,poisson,stokes\" in column order; NULL\n"
          "(default) = all three in that order; read during the call only", default="NULL"),
    field("double", "lame_lambda", "elasticity, >= 0; default 1", default="1"),
    field("double", "lame_mu", "elasticity, > 0; default 1", default="1"),
    field("double", "tolerance", "relative eigen-residual, (0, 0.1]; default 1e-6", default="1e-6"),
    field("int32_t", "max_iterations", "per eigenvalue, 1..100000; default 500", default="500"),
    field("int32_t", "threads", ">= 0; 0 (default) = all hardware threads; values do not depend on it",
          default="0"),
    field("hxs_progress_fn", "progress", "may be NULL (default); non-zero cancels", default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
])

APPS = [("INVALID_ARGUMENT", "an unknown or repeated application, an option out of range")]
function("hxs_study_num_columns", "The number of columns of the data matrix: 38 + 2 per application.",
         # Only the applications matter here: nothing runs, so nothing reports progress.
         [Options("hxs_study_options", cancel=False), Count()], statuses=APPS, threads="any")
function("hxs_study_column_key",
         "The key of a column: the statistic keys of Table 3.1 (\"min_scaled_jacobian\", ...), then\n"
         "\"max_eigen_<app>\", \"min_eigen_<app>\" per application.",
         [Value("hxs_id", "column", "0 <= column < hxs_study_num_columns()"),
          Options("hxs_study_options", cancel=False),  # a lookup: no progress
          StaticTextOut("out_key", "a static string")], statuses=APPS + [("OUT_OF_RANGE", "column")], threads="any")
function("hxs_dataset_evaluate",
         "Rows first .. first+count-1 of the data matrix of a dataset, row-major (count *\n"
         "hxs_study_num_columns() doubles). An eigenvalue whose solver did not converge is NaN. Computed\n"
         "before anything is written.",
         [Handle("dataset"), Value("hxs_id", "first", "the first sample"),
          Value("hxs_id", "count", "samples, >= 0"), Options("hxs_study_options"), Copy("double", "out_values")],
         statuses=APPS + [("OUT_OF_RANGE", "rows outside the dataset"), ("INVALID_MESH", ""),
                          ("UNSUPPORTED", "built without the solvers"), ("CANCELLED", ""), ("OUT_OF_MEMORY", "")])
function("hxs_mesh_fem_eigenvalues",
         "The smallest non-trivial and the largest eigenvalue of one application's FEM system on a mesh\n"
         "(the plain Rayleigh quotient x'Ax/x'x, as the dissertation; null spaces removed).\n"
         "options->applications and threads are ignored.",
         [Handle("mesh"), Value("hxs_fem_application", "application", "HXS_FEM_*"), Options("hxs_study_options"),
          ScalarOut("double", "out_smallest", "Min.E."), ScalarOut("double", "out_largest", "Max.E.")],
         statuses=[("INVALID_ARGUMENT", "bad Lame parameters or tolerance"), ("OUT_OF_RANGE", "application"),
                   ("INVALID_MESH", "no hexes, an inverted or degenerate hex, a hex repeating a vertex"),
                   ("NOT_CONVERGED", "e.g. pieces apart or joined at an edge or vertex: a multiple zero eigenvalue"),
                   ("UNSUPPORTED", "built without Spectra; a mesh whose extent is outside\n"
                    "[2^-30, 2^64] (scale it)")])
function("hxs_correlation_matrix",
         "Pearson correlation matrix (Eq. 7.1-7.2) of the columns of a row-major matrix of num_values =\n"
         "num_samples * num_columns values: num_columns^2 doubles. A constant column has r = 0 with\n"
         "every other.",
         [ArrayIn("double", "values", 1, "num_values", nan="INVALID_ARGUMENT"),
          Value("hxs_id", "num_values", "samples * columns", test="2"),
          Value("hxs_id", "num_columns", ">= 1, divides num_values", test="1"), Copy("double", "out_matrix")],
         statuses=[("INVALID_ARGUMENT", "fewer than 2 samples, num_columns not dividing num_values, a value not finite")],
         threads="any")
function("hxs_ward_clustering",
         "Ward agglomerative clustering (Lance-Williams update, Eq. 7.3-7.4) of the rows of a row-major\n"
         "feature matrix of num_values = num_rows * num_columns values (for the study: |C|), cut into k\n"
         "groups: num_rows group ids 0..k-1, numbered in order of their first row.",
         [ArrayIn("double", "features", 1, "num_values", nan="INVALID_ARGUMENT"),
          Value("hxs_id", "num_values", "rows * columns", test="2"),
          Value("hxs_id", "num_columns", ">= 1, divides num_values", test="1"),
          Value("int32_t", "k", "groups, 1..num_rows", test="1"), Copy("int32_t", "out_groups")],
         statuses=[("INVALID_ARGUMENT", "no rows, k outside 1..num_rows, a value not finite")], threads="any")
function("hxs_study_create", "A study collecting the data matrices of one or more models.",
         [Value("int32_t", "k", "Ward groups, 1..num_columns", test="8"),
          # The callback is kept for the analysis (hxs_study_copy_correlation); creating runs nothing.
          Options("hxs_study_options", doc="the applications fix the columns; NULL = defaults", cancel=False),
          HandleOut("study")],
         statuses=APPS + [("INVALID_ARGUMENT", "k out of range")],
         ownership="the caller destroys *out_study with hxs_study_destroy")
function("hxs_study_destroy", "Destroy a study. NULL is a no-op.", [Handle("study", mutable=True)],
         returns="void", threads="per handle (never while the study is in use)")
function("hxs_study_add_model",
         "Add one model: its name (file stem in the outputs), hex count, Hmin count and data matrix\n"
         "(num_values = samples * hxs_study_num_columns() values of hxs_dataset_evaluate(), copied). Rows\n"
         "with a NaN are left out of the correlation. Discards an earlier analysis.",
         [Handle("study", mutable=True), Text("name"), Value("hxs_id", "num_hexes", ">= 0"),
          Value("hxs_id", "num_minimum_samples", ">= 0"), ArrayIn("double", "values", 1, "num_values"),
          Value("hxs_id", "num_values", "a multiple of the column count")],
         statuses=[("INVALID_ARGUMENT", "negative counts, num_values not a multiple of the column count")],
         threads="none on this handle")
function("hxs_study_copy_correlation",
         "Copy the averaged correlation matrix (num_columns^2 doubles, row-major), analysing first if needed.",
         [Handle("study", mutable=True), Copy("double", "out_matrix")],
         statuses=[("INVALID_ARGUMENT", "no model, or a model with fewer than 2 usable samples")],
         threads="none on this handle (the analysis is cached)")
function("hxs_study_copy_groups", "Copy the Ward group of every column (num_columns ids 0..k-1).",
         [Handle("study", mutable=True), Copy("int32_t", "out_groups")],
         statuses=[("INVALID_ARGUMENT", "no model, or a model with fewer than 2 usable samples")],
         threads="none on this handle (the analysis is cached)")
function("hxs_study_write",
         "Write the analysis into an existing folder: summary.json (samples, models, metrics,\n"
         "applications, correlation, clusters, rankings, findings, seconds), report.md, CSV tables and\n"
         "SVG pictures, each file atomically.",
         [Handle("study", mutable=True), Text("folder", file="write"), Value("double", "seconds", "the run time to record")],
         statuses=[("INVALID_ARGUMENT", "no model, or a model with fewer than 2 usable samples"), ("IO", "")],
         threads="none on this handle")

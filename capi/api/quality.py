# SPDX-License-Identifier: BSD-3-Clause
# Quality: the 19 Verdict hex metrics and the 38 statistics of Table 3.1.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 40

section("Quality",
        "The 19 Verdict hexahedron metrics (C. Stimpson et al., \"The Verdict Geometric Quality\n"
        "Library\", SAND2007-1751) and the 38 mesh statistics of dissertation Table 3.1. Values equal\n"
        "those of VTK 9.1's vtkMeshQuality bit for bit (its Verdict is the reference), with one\n"
        "deliberate exception: the edge ratio is the longest over the shortest of all 12 edges\n"
        "(Verdict takes the longest of only 6). Verdict's conventions are kept: degenerate elements\n"
        "give its sentinel 1e30 (or 0 for shape and shear), every value is clamped to [-1e30, 1e30],\n"
        "the volume is the Jacobian at the centre, and the size metrics (relative size squared,\n"
        "shape and size, shear and size) compare against a reference volume, by default the plain\n"
        "mean of the signed hex volumes (vtkMeshQuality's choice). All metrics of a hex come from\n"
        "one fused kernel; mesh evaluations are multi-threaded and give the same bits for any\n"
        "thread count. Nothing is cached in the mesh handle.")

enum("hxs_metric", "Metric ids, in the order of Table 3.1; values pinned.", [
    ("HXS_METRIC_DIAGONAL", 0, ""),
    ("HXS_METRIC_DIMENSION", 1, ""),
    ("HXS_METRIC_DISTORTION", 2, ""),
    ("HXS_METRIC_EDGE_RATIO", 3, ""),
    ("HXS_METRIC_JACOBIAN", 4, ""),
    ("HXS_METRIC_MAX_EDGE_RATIO", 5, ""),
    ("HXS_METRIC_ASPECT_FROBENIUS", 6, "Verdict \"max aspect Frobenius\""),
    ("HXS_METRIC_MEAN_ASPECT_FROBENIUS", 7, "Verdict \"med aspect Frobenius\" (mean of 8 corners)"),
    ("HXS_METRIC_ODDY", 8, ""),
    ("HXS_METRIC_RELATIVE_SIZE_SQUARED", 9, ""),
    ("HXS_METRIC_SCALED_JACOBIAN", 10, ""),
    ("HXS_METRIC_SHAPE", 11, ""),
    ("HXS_METRIC_SHAPE_AND_SIZE", 12, ""),
    ("HXS_METRIC_SHEAR", 13, ""),
    ("HXS_METRIC_SHEAR_AND_SIZE", 14, ""),
    ("HXS_METRIC_SKEW", 15, ""),
    ("HXS_METRIC_STRETCH", 16, ""),
    ("HXS_METRIC_TAPER", 17, ""),
    ("HXS_METRIC_VOLUME", 18, ""),
    ("HXS_METRIC_COUNT", 19, "the number of metrics today; new ones are appended"),
], index=True)
enum(None, "The capacity of the per-metric arrays of hxs_quality_report, fixed forever (metrics beyond it\n"
     "would be reported only through hxs_quality_copy_per_hex()); entries past HXS_METRIC_COUNT are 0\n"
     "(the hex ids HXS_ID_INVALID).",
     [("HXS_METRIC_CAPACITY", 32, "")])

enum("hxs_statistic_kind", "Kinds of statistic.", [
    ("HXS_STATISTIC_MIN", 0, ""), ("HXS_STATISTIC_MAX", 1, ""), ("HXS_STATISTIC_AVERAGE", 2, ""),
])

enum(None,
     "The statistics of Table 3.1 are numbered 0..37: statistic 2m is the worst value of metric\n"
     "m (its minimum if larger is better, else its maximum; for the volume its minimum) and 2m+1\n"
     "its average (for the volume its maximum). Their keys, in order: min_diagonal avg_diagonal\n"
     "max_dimension avg_dimension min_distortion avg_distortion max_edge_ratio avg_edge_ratio\n"
     "min_jacobian avg_jacobian max_max_edge_ratio avg_max_edge_ratio max_aspect_frobenius\n"
     "avg_aspect_frobenius max_mean_aspect_frobenius avg_mean_aspect_frobenius max_oddy avg_oddy\n"
     "min_relative_size_squared avg_relative_size_squared min_scaled_jacobian avg_scaled_jacobian\n"
     "min_shape avg_shape min_shape_and_size avg_shape_and_size min_shear avg_shear\n"
     "min_shear_and_size avg_shear_and_size max_skew avg_skew min_stretch avg_stretch max_taper\n"
     "avg_taper min_volume max_volume. HXS_STATISTIC_CAPACITY is the capacity of the report's arrays,\n"
     "fixed forever; entries past HXS_STATISTIC_COUNT are 0 (the hex ids HXS_ID_INVALID).",
     [("HXS_STATISTIC_COUNT", 38, "the number of statistics today"), ("HXS_STATISTIC_CAPACITY", 64, "")])
typedef("hxs_statistic", "int32_t", "A statistic of Table 3.1: 0 <= statistic < HXS_STATISTIC_COUNT.")

struct("hxs_metric_info", "What is known about a metric. Strings are static. Unbounded range ends are +-INFINITY.", [
    field("const char*", "name", "\"scaled_jacobian\": the stem of the statistics' keys"),
    field("const char*", "title", "\"scaled Jacobian\""),
    field("const char*", "vtk_name", "vtkMeshQuality's measure: \"ScaledJacobian\""),
    field("int32_t", "trend", "+1: larger is better; -1: smaller is better"),
    field("int32_t", "length_dimension", "the value scales as length^k: 0 (scale-free), 1 or 3"),
    field("double", "range_min", "Table 3.1 \"Range\": the actual bounds"),
    field("double", "range_max", ""),
    field("double", "bounds_min", "Table 3.1 \"Range?\": the bounds the study uses"),
    field("double", "bounds_max", ""),
    field("double", "acceptable_min", "Verdict manual: well-behaved elements"),
    field("double", "acceptable_max", ""),
    field("double", "normal_min", "Verdict manual: all but degenerate elements"),
    field("double", "normal_max", ""),
    field("double", "full_min", "Verdict manual: all elements"),
    field("double", "full_max", ""),
    field("double", "unit_cube_value", "the value on the unit cube (reference volume 1)"),
    field("hxs_statistic", "worst_statistic", "the statistic of Table 3.1 holding its worst value", ids=True,
          since="0.2"),
    field("hxs_statistic", "average_statistic", "the statistic holding its average (for the volume: its\n"
          "maximum)", ids=True, since="0.2"),
], role="report")

function("hxs_metric_get_info", "Describe a metric.", [
    Value("hxs_metric", "metric", "an HXS_METRIC_* id"),
    Report("hxs_metric_info", "out_info"),
], ownership="the strings are static", threads="any")

struct("hxs_statistic_info", "What is known about a statistic. Strings are static.", [
    field("const char*", "key", "JSON key: \"min_scaled_jacobian\""),
    field("const char*", "title", "Table 3.1 wording: \"minimum Scaled Jacobian\""),
    field("hxs_metric", "metric", "the metric summarised", ids=True),
    field("hxs_statistic_kind", "kind", "HXS_STATISTIC_MIN, _MAX or _AVERAGE"),
    field("int32_t", "trend", "Table 3.1: +1 larger is better, -1 smaller is better"),
], role="report")

function("hxs_statistic_get_info", "Describe a statistic of Table 3.1.", [
    Value("hxs_statistic", "statistic", "0 <= statistic < HXS_STATISTIC_COUNT", index="statistics"),
    Report("hxs_statistic_info", "out_info"),
], ownership="the strings are static", threads="any")

struct("hxs_quality_options", "Options of the mesh evaluations.", [
    field("int32_t", "threads", "worker threads, >= 0; 0 (default) = all hardware threads", default="0"),
    field("hxs_progress_fn", "progress", "called on the calling thread; non-zero cancels; default NULL", default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("int32_t", "use_reference_volume", "0 (default): the size metrics' reference volume is the\n"
          "mean signed hex volume; 1: reference_volume below", default="0"),
    field("double", "reference_volume", "used when use_reference_volume is 1; default 0", default="0"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
])

# The report's arrays: fixed capacities since 0.2; 0.1 sized them by the counts of the day
# (HXS_METRIC_COUNT 19, HXS_STATISTIC_COUNT 38), and its struct is still accepted.
PER_METRIC = dict(count="HXS_METRIC_CAPACITY", shipped_counts={"0.1": 19})
PER_STATISTIC = dict(count="HXS_STATISTIC_CAPACITY", shipped_counts={"0.1": 38})

struct("hxs_quality_report",
       "The quality report: per metric its extremes, the first hexes attaining them and its\n"
       "average, and the 38 statistics of Table 3.1. Set struct_size (hxs_quality_report_init)\n"
       "before the call. Minima and maxima skip NaN values (a hex collapsed to a point has NaN\n"
       "dimension and distortion), averages include every hex. For a mesh without hexes all values\n"
       "are 0 and all ids HXS_ID_INVALID.", [
           field("hxs_id", "num_hexes", ""),
           field("double", "reference_volume", "of the size metrics"),
           field("double", "min", "indexed by hxs_metric", **PER_METRIC),
           field("double", "max", "", **PER_METRIC),
           field("double", "mean", "", **PER_METRIC),
           field("hxs_id", "min_hex", "first hex with the minimum", **PER_METRIC, ids=True),
           field("hxs_id", "max_hex", "first hex with the maximum", **PER_METRIC, ids=True),
           field("hxs_id", "num_degenerate",
                 "Hexes whose value is a degenerate-element outcome: Verdict's +-1e30 sentinel or clamp, a\n"
                 "non-finite value, or for the two aspect Frobenius metrics a 1e30 corner hidden in the\n"
                 "maximum/mean (a corner Jacobian <= 1e-30). Shape and shear of such hexes are 0, which is\n"
                 "not counted.", **PER_METRIC),
           field("double", "statistics", "Table 3.1, see HXS_STATISTIC_COUNT", **PER_STATISTIC),
           field("hxs_id", "statistic_hex", "the hex attaining it; HXS_ID_INVALID for averages",
                 **PER_STATISTIC, ids=True),
       ], role="report")

function("hxs_quality_evaluate", "Evaluate all metrics on every hex and summarise them.",
         [Handle("mesh"), Options("hxs_quality_options"), Report("hxs_quality_report")],
         statuses=[("INVALID_ARGUMENT", "negative threads"),
                   ("CANCELLED", "the progress callback returned non-zero; *report is untouched"),
                   ("OUT_OF_MEMORY", "")], since="0.2")
function("hxs_quality_copy_per_hex", "Copy one metric of every hex: num_hexes doubles, in hex order.", [
    Handle("mesh"), Value("hxs_metric", "metric", "an HXS_METRIC_* id"), Options("hxs_quality_options"),
    Copy("double", "out_values"),
], statuses=[("INVALID_ARGUMENT", "negative threads"), ("CANCELLED", "nothing written"), ("OUT_OF_MEMORY", "")],
   since="0.2")
function("hxs_quality_copy_per_hex_all",
         "Copy all metrics of every hex: HXS_METRIC_COUNT*num_hexes doubles, metric-major (the value\n"
         "of metric m on hex h at out_values[m*num_hexes + h]), from one pass.", [
             Handle("mesh"), Options("hxs_quality_options"), Copy("double", "out_values"),
         ], statuses=[("INVALID_ARGUMENT", "negative threads"), ("CANCELLED", "nothing written"),
                      ("OUT_OF_MEMORY", "")], since="0.2")
function("hxs_quality_hex_metrics", "All metrics of one hexahedron given by its corners, no mesh needed.\n"
         "Pure arithmetic, as Verdict's functions: NaN or infinite inputs are not refused; the values\n"
         "follow from IEEE arithmetic (mostly NaN).", [
    FixedIn("double", "corners", 24, "the 8 corners' xyz in VTK_HEXAHEDRON order", nan="OK"),
    Value("double", "reference_volume", "of the size metrics (0 makes them 0, as in Verdict)", test="1.0",
          nan="OK"),
    FixedOut("double", "out_values", "HXS_METRIC_COUNT", "indexed by hxs_metric"),
], threads="any")

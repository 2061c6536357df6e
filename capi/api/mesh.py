# SPDX-License-Identifier: BSD-3-Clause
# Meshes: creation, files, counts, copies, data arrays.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 10

section("Meshes",
        "An hxs_mesh_t holds vertex coordinates and hex connectivity, immutable once created,\n"
        "plus any data arrays and sets (see \"Solver integration\") read from its file. Topology\n"
        "(edges, quads, boundary) is derived on first use and cached inside the handle, so const\n"
        "queries from several threads are safe.")

handle("mesh", "A hex mesh; destroy with hxs_mesh_destroy.")

enum("hxs_format", "File formats.", [
    ("HXS_FORMAT_AUTO", 0, "reading: by content, then extension; writing: by extension"),
    ("HXS_FORMAT_VTK_LEGACY", 1, "legacy .vtk unstructured grid, ASCII or binary"),
    ("HXS_FORMAT_VTU", 2, "VTK XML unstructured grid .vtu (needs the VTK part)"),
    ("HXS_FORMAT_MEDIT", 3, "MEDIT .mesh, Vertices + Hexahedra, 1-based on disk"),
    ("HXS_FORMAT_OVM", 4, "OpenVolumeMesh .ovm text"),
    ("HXS_FORMAT_GMSH", 5, "Gmsh .msh ASCII 2.2 / 4.1 (physical groups = sets)"),
    ("HXS_FORMAT_EXODUS", 6, "Exodus II .exo/.e (needs HXS_FEATURE_EXODUS)"),
    ("HXS_FORMAT_CGNS", 7, "CGNS .cgns unstructured zone (needs HXS_FEATURE_CGNS)"),
    ("HXS_FORMAT_ABAQUS", 8, "Abaqus .inp, writing only"),
])

function("hxs_mesh_create", "Create a mesh from caller arrays, which are copied.", [
    ArrayIn("double", "coordinates", 3, "num_vertices", "3*num_vertices doubles (xyz); finite values only",
            nan="INVALID_MESH"),
    Value("hxs_id", "num_vertices", ">= 0", test="8"),
    ArrayIn("hxs_id", "hexes", 8, "num_hexes", "8*num_hexes vertex ids, VTK_HEXAHEDRON order", ids=True),
    Value("hxs_id", "num_hexes", ">= 0", test="1"),
    HandleOut("mesh"),
], statuses=[("INVALID_ARGUMENT", "negative count"),
             ("UNSUPPORTED", "more than 2^31-1 vertices or hexes (refused before copying)"),
             ("OUT_OF_RANGE", "a vertex id outside [0, num_vertices)"),
             ("INVALID_MESH", "NaN or infinite coordinate"), ("OUT_OF_MEMORY", "")],
   ownership="the caller destroys *out_mesh with hxs_mesh_destroy", threads="any")

struct("hxs_read_options", "Options for hxs_mesh_read().", [
    field("hxs_format", "format", "HXS_FORMAT_AUTO (default) or a fixed format", default="HXS_FORMAT_AUTO"),
    field("int32_t", "accept_hex_as_cell_type_10",
          "Some published VTK files store 8-node hexes under cell type 10 (VTK_TETRA). 0 (default):\n"
          "refuse them with HXS_ERROR_FORMAT saying so; 1: read them as hexes.", default="0"),
    field("int32_t", "keep_arrays", "1 (default): keep the point and cell data arrays read with the\n"
          "mesh (hxs_mesh_num_arrays); 0: drop them after reading, to save memory", default="1", since="0.2"),
])

function("hxs_mesh_read",
         "Read a hex mesh; the format is detected from the content, then the extension, unless the\n"
         "options fix it. Cells other than hexes are skipped and reported in the read notes; the\n"
         "readers are strict and bounded (declared sizes are checked against the file size before\n"
         "allocating).", [
             Text("path", "UTF-8 file name", test="HXS_TEST_DATA_DIR \"/examples/grid_2x2x2.vtk\"", file="read"),
             Options("hxs_read_options"),
             HandleOut("mesh"),
         ], statuses=[("OUT_OF_RANGE", "unknown options->format"), ("IO", "cannot open or read"),
                      ("FORMAT", "malformed, truncated, a hex using a missing vertex, a NaN/Inf coordinate, an\n"
                       "unknown cell type, 8-node cells under VTK type 10 without the option: the message\n"
                       "names file, line and problem"),
                      ("UNSUPPORTED", "Exodus or CGNS without their parts; .vtu compressed with LZ4 or LZMA;\n"
                       "MFEM files; binary Gmsh; Abaqus, which is written only; a file that holds more\n"
                       "than 2^31-1 vertices or hexes"), ("OUT_OF_MEMORY", "")],
         ownership="the caller destroys *out_mesh", threads="any", since="0.2")

enum("hxs_data_type", "How the values of a data array are typed; integer arrays are written with an integer\n"
     "type where the format has one (legacy VTK, VTU) and as doubles elsewhere (Exodus variables).", [
    ("HXS_DATA_FLOAT64", 0, "doubles: hxs_data_array.values"),
    ("HXS_DATA_INT32", 1, "int32_t: hxs_data_array.int32_values"),
    ("HXS_DATA_INT64", 2, "int64_t: hxs_data_array.int64_values, |value| <= 2^53"),
])

struct("hxs_data_array",
       "A named data array to write beside a mesh. An element of the caller's array options.arrays:\n"
       "its layout is that of the release whose hxs_write_options the caller holds (struct_size), so\n"
       "a 0.1 caller's arrays (no num_entries, doubles only) are read as 0.1 laid them out. A zeroed\n"
       "struct's type is HXS_DATA_FLOAT64.", [
    field("const char*", "name", "UTF-8; legacy VTK escapes whitespace as %XX"),
    field("int32_t", "on_cells", "1: one entry per hex; 0: one entry per vertex"),
    field("int32_t", "components", "values per entry, 1..9"),
    field("hxs_id", "num_entries", "entries: must be the mesh's hexes (on_cells 1) or vertices (0)",
          since="0.2"),
    field("const double*", "values", "num_entries * components doubles (HXS_DATA_FLOAT64)"),
    field("hxs_data_type", "type", "which of values, int32_values, int64_values holds the data;\n"
          "HXS_DATA_FLOAT64 (0) by default", since="0.2"),
    field("const int32_t*", "int32_values", "num_entries * components values (HXS_DATA_INT32)", since="0.2"),
    field("const int64_t*", "int64_values", "num_entries * components values (HXS_DATA_INT64)", since="0.2"),
], role="plain")

struct("hxs_write_options", "Options for hxs_mesh_write().", [
    field("hxs_format", "format", "HXS_FORMAT_AUTO (default): from the file extension", default="HXS_FORMAT_AUTO"),
    field("int32_t", "binary", "legacy .vtk only: 1 = binary body; default 0 (ASCII)", default="0"),
    field("const hxs_data_array*", "arrays", "point/cell data for .vtk and .vtu (MEDIT and OVM files\n"
          "cannot hold them and ignore them); default NULL", default="NULL"),
    field("hxs_id", "num_arrays", "default 0", default="0"),
    field("int32_t", "keep_read_arrays", "1: also write the data arrays the mesh was read with (with their\n"
          "integer or real type), after `arrays`; 0 (default): only `arrays`. Sets are always written\n"
          "where the format can carry them", default="0", since="0.2"),
    field("int32_t", "gmsh_version", "Gmsh only: 4 (default, writes 4.1) or 2 (writes 2.2)", default="4",
          since="0.2"),
])

function("hxs_mesh_write",
         "Write a mesh atomically (temporary file beside the target, then rename). Links are followed\n"
         "(the link's final target is replaced); a target that is not a regular file is refused.", [
    Handle("mesh"),
    Text("path", "UTF-8 file name; the extension picks the format with HXS_FORMAT_AUTO",
         test="HXS_TEST_OUTPUT_DIR \"/api_args.vtk\"", file="write"),
    Options("hxs_write_options"),
], statuses=[("INVALID_ARGUMENT", "NULL path, unknown extension, an array whose num_entries is not\n"
              "the mesh's number of hexes or vertices"), ("OUT_OF_RANGE", "unknown options->format"),
             ("IO", "the folder is missing or not writable; the target is a directory, device node, FIFO\n"
              "or socket; a link loop"),
             ("UNSUPPORTED", "")])

function("hxs_mesh_destroy", "Destroy a mesh. NULL is a no-op.", [Handle("mesh", mutable=True)],
         returns="void", threads="per handle (never while the mesh is in use)")

for what, detail in [("vertices", ""), ("hexes", ""),
                     ("edges", "unique edges; topology is built on first use"),
                     ("quads", "unique quads; topology is built on first use"),
                     ("boundary_quads", "quads in exactly one hex")]:
    function("hxs_mesh_num_" + what, "Number of %s%s." % (what.replace("_", " "), " (" + detail + ")" if detail else ""),
             [Handle("mesh"), Count()],
             statuses=[("INVALID_MESH", "a hex repeats a vertex")] if detail else [])

function("hxs_mesh_copy_vertices", "Copy the coordinates: 3*num_vertices doubles, xyz interleaved.",
         [Handle("mesh"), Copy("double", "out_coordinates", width=3)])
function("hxs_mesh_copy_hexes", "Copy hex connectivity: 8*num_hexes vertex ids, VTK_HEXAHEDRON order.",
         [Handle("mesh"), Copy("hxs_id", "out_ids", width=8, ids="all")])
function("hxs_mesh_copy_boundary_quads",
         "Copy the boundary quads: 4 vertex ids each, counter-clockwise seen from outside the volume.",
         [Handle("mesh"), Copy("hxs_id", "out_ids", width=4, ids="all")],
         statuses=[("INVALID_MESH", "a hex repeats a vertex")])
function("hxs_mesh_get_bounding_box",
         "Axis-aligned bounding box {xmin, ymin, zmin, xmax, ymax, zmax}; all zero for an empty mesh.",
         [Handle("mesh"), FixedOut("double", "out_box", 6, "the box")])
function("hxs_mesh_copy_read_notes",
         "What the reader noted about the file (skipped sections etc.), one note per line; \"\" for\n"
         "meshes not read from a file.", [Handle("mesh"), TextOut()], since="0.2")
function("hxs_mesh_num_arrays", "Number of data arrays read with the mesh (point and cell data of VTK files).",
         [Handle("mesh"), Count()])
function("hxs_mesh_get_array_info", "Name, association and width of a data array read with the mesh.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_arrays()", index="arrays"),
    StaticTextOut("out_name", "the array's name, valid until the mesh is destroyed"),
    ScalarOut("int32_t", "out_on_cells", "1: one entry per hex; 0: per vertex"),
    ScalarOut("int32_t", "out_components", "values per entry"),
], tests=False)
function("hxs_mesh_copy_array", "Copy a data array read with the mesh: entries*components doubles\n"
         "(integer arrays too: their values are exact in a double).", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_arrays()", index="arrays"),
    Copy("double", "out_values"),
], tests=False)
function("hxs_mesh_get_array_type",
         "The type of a data array read with the mesh: HXS_DATA_INT32 or HXS_DATA_INT64 for the integer\n"
         "arrays of legacy VTK and VTU files (and MEDIT references, block ids), else HXS_DATA_FLOAT64.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_arrays()", index="arrays"),
    ScalarOut("hxs_data_type", "out_type", "an HXS_DATA_* type"),
], tests=False, since="0.2")
function("hxs_mesh_copy_array_int64", "Copy an integer data array read with the mesh: entries*components\n"
         "int64_t values.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_arrays()", index="arrays"),
    Copy("int64_t", "out_values"),
], statuses=[("INVALID_ARGUMENT", "the array is HXS_DATA_FLOAT64 (use hxs_mesh_copy_array)")],
   tests=False, since="0.2")

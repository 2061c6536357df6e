# SPDX-License-Identifier: BSD-3-Clause
# Solver integration: boundary faces, sets, meshes from solver arrays, block lattices.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 60

section("Solver integration: boundary faces, sets, meshes from solver memory, block lattices",
        "A mesh handle carries sets beside its hexes, as solvers label meshes: node sets (vertex\n"
        "ids), side sets (hex faces, each a hex id and a local face 0..5) and element blocks\n"
        "(disjoint groups of hexes). Each has an integer id >= 1, unique per kind, and a name.\n"
        "Readers fill them from the file (MEDIT references, Gmsh physical groups, Exodus II blocks\n"
        "and sets, CGNS sections and boundary conditions, a VTK integer cell array \"block_id\");\n"
        "hxs_mesh_write writes them to every format that can hold them (VTK: blocks only, as\n"
        "\"block_id\"; OVM: none). Sets never change a handle: the hxs_mesh_with_* calls return a\n"
        "new mesh. Local faces (u, v, w the parametric axes of the hex corner figure): 0: u=0\n"
        "(corners 0 4 7 3), 1: u=1 (1 2 6 5), 2: v=0 (0 1 5 4), 3: v=1 (3 7 6 2), 4: w=0 (0 3 2 1),\n"
        "5: w=1 (4 5 6 7), each counter-clockwise seen from outside the hex. Face numbers are not\n"
        "ids: they stay 0..5 in Fortran.\n"
        "Block lattices: each non-degenerate base-complex component as a structured block, its\n"
        "hexes and (ni+1)(nj+1)(nk+1) vertices in (i,j,k) order (i fastest), and the face-to-face\n"
        "connectivity between blocks with CGNS index transforms. Calls that need vertex ids take\n"
        "the mesh the structure was extracted from (HXS_ERROR_INVALID_ARGUMENT if its counts differ).")

enum("hxs_set_kind", "Set kinds.", [
    ("HXS_SET_NODE", 0, "vertex ids"),
    ("HXS_SET_SIDE", 1, "(hex id, local face) pairs"),
    ("HXS_SET_ELEMENT_BLOCK", 2, "hex ids, ascending"),
])

function("hxs_mesh_copy_boundary_faces",
         "Copy the boundary as (owning hex, local face) pairs: 2*num_boundary_quads values, in the\n"
         "order of hxs_mesh_copy_boundary_quads (pair q is boundary quad q).",
         [Handle("mesh"), Copy("hxs_id", "out_faces", width=2, ids=[0])],
         statuses=[("INVALID_MESH", "a hex repeats a vertex")], since="0.2")

function("hxs_mesh_num_sets", "Number of sets of one kind.",
         [Handle("mesh"), Value("hxs_set_kind", "kind", "HXS_SET_NODE, HXS_SET_SIDE or HXS_SET_ELEMENT_BLOCK"),
          Count()], since="0.2")

function("hxs_mesh_get_set_info", "Id, name and size (entries: vertices, sides or hexes) of one set.", [
    Handle("mesh"),
    Value("hxs_set_kind", "kind", "the set kind"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_sets(kind)", index="sets"),
    ScalarOut("hxs_id", "out_id", "the set's id (>= 1)"),
    StaticTextOut("out_name", "the set's name, \"\" if unnamed; valid until the mesh is destroyed"),
    ScalarOut("hxs_id", "out_size", "its number of entries"),
], since="0.2", tests=False)

function("hxs_mesh_copy_node_set", "Copy node set `index`: its vertex ids.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_sets(HXS_SET_NODE)", index="sets"),
    Copy("hxs_id", "out_vertices", ids="all"),
], since="0.2", tests=False)

function("hxs_mesh_copy_side_set", "Copy side set `index`: (hex id, local face) pairs.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_sets(HXS_SET_SIDE)", index="sets"),
    Copy("hxs_id", "out_sides", width=2, ids=[0]),
], since="0.2", tests=False)

function("hxs_mesh_copy_element_block", "Copy element block `index`: its hex ids, ascending.", [
    Handle("mesh"),
    Value("hxs_id", "index", "0 <= index < hxs_mesh_num_sets(HXS_SET_ELEMENT_BLOCK)", index="sets"),
    Copy("hxs_id", "out_hexes", ids="all"),
], since="0.2", tests=False)

function("hxs_mesh_with_node_set", "A new mesh: `mesh` plus a node set (replacing one with the same id).", [
    Handle("mesh"),
    Value("hxs_id", "id", ">= 1", test="1"),
    Text("name", "UTF-8, may be \"\"", test="\"n\""),
    ArrayIn("hxs_id", "vertices", 1, "count", "count vertex ids, no repeats", ids=True),
    Value("hxs_id", "count", ">= 0"),
    HandleOut("mesh"),
], statuses=[("INVALID_ARGUMENT", "id < 1, a vertex out of range or repeated, a negative count"),
             ("OUT_OF_MEMORY", "")], ownership="the caller destroys *out_mesh", since="0.2")

function("hxs_mesh_with_side_set", "A new mesh: `mesh` plus a side set (replacing one with the same id).", [
    Handle("mesh"),
    Value("hxs_id", "id", ">= 1", test="1"),
    Text("name", "UTF-8, may be \"\"", test="\"s\""),
    ArrayIn("hxs_id", "hexes", 1, "count", "count hex ids", ids=True),
    ArrayIn("hxs_id", "faces", 1, "count", "count local faces 0..5, face k of hexes[k] (not ids: not shifted)"),
    Value("hxs_id", "count", ">= 0"),
    HandleOut("mesh"),
], statuses=[("INVALID_ARGUMENT", "id < 1, a hex out of range, a face outside 0..5, a repeated side"),
             ("OUT_OF_MEMORY", "")], ownership="the caller destroys *out_mesh", since="0.2")

function("hxs_mesh_with_element_block",
         "A new mesh: `mesh` plus an element block (replacing one with the same id).", [
             Handle("mesh"),
             Value("hxs_id", "id", ">= 1", test="1"),
             Text("name", "UTF-8, may be \"\"", test="\"b\""),
             ArrayIn("hxs_id", "hexes", 1, "count", "count hex ids, none in another block", ids=True),
             Value("hxs_id", "count", ">= 0"),
             HandleOut("mesh"),
         ], statuses=[("INVALID_ARGUMENT", "id < 1, a hex out of range, repeated or in another block"),
                      ("OUT_OF_MEMORY", "")], ownership="the caller destroys *out_mesh", since="0.2")

function("hxs_mesh_with_blocks_from_labels",
         "A new mesh whose element blocks come from one label per hex (a component id from\n"
         "hxs_structure_copy_hex_components, a material id): one block per distinct label, block id\n"
         "= label + id_offset (must be >= 1; labels are 0-based in C, 1-based in Fortran), name =\n"
         "name_prefix followed by the label. Replaces the mesh's blocks; other sets are kept.", [
             Handle("mesh"),
             ArrayIn("hxs_id", "labels", 1, "count", "num_hexes labels", ids=True),
             Value("hxs_id", "count", "must be the mesh's number of hexes"),
             Value("hxs_id", "id_offset", "added to each label to give the block id", test="1"),
             Text("name_prefix", "UTF-8, may be \"\"", test="\"component_\""),
             HandleOut("mesh"),
         ], statuses=[("INVALID_ARGUMENT", "count != num_hexes, a block id < 1"), ("OUT_OF_MEMORY", "")],
         ownership="the caller destroys *out_mesh", since="0.2")

struct("hxs_mesh_arrays",
       "Solver arrays for hxs_mesh_create_from(): ids as int32 or int64, 0- or 1-based,\n"
       "coordinates interleaved (xyz) or as three separate arrays (x, y, z). Exactly one of\n"
       "hexes32/hexes64 and exactly one of xyz / (x, y, z) must be set when there are hexes or\n"
       "vertices.", [
           field("hxs_id", "num_vertices", ">= 0; default 0", default="0"),
           field("hxs_id", "num_hexes", ">= 0; default 0", default="0"),
           field("const double*", "xyz", "3*num_vertices, interleaved; default NULL", default="NULL"),
           field("const double*", "x", "num_vertices each, when xyz is NULL; default NULL", default="NULL"),
           field("const double*", "y", "default NULL", default="NULL"),
           field("const double*", "z", "default NULL", default="NULL"),
           field("const int32_t*", "hexes32", "8*num_hexes ids, VTK_HEXAHEDRON order; default NULL", default="NULL"),
           field("const int64_t*", "hexes64", "the same, 64-bit; default NULL", default="NULL"),
           field("int32_t", "id_base", "0 (C, default) or 1 (Fortran, Exodus, MEDIT): the first vertex's id",
                 default="0"),
       ], since="0.2")

function("hxs_mesh_create_from",
         "Create a mesh from solver arrays, converting ids and coordinates in one pass into the\n"
         "mesh's own storage (one copy; the caller's arrays are not kept). NULL arrays: an empty mesh.", [
             Options("hxs_mesh_arrays", name="arrays"),
             HandleOut("mesh"),
         ], statuses=[("INVALID_ARGUMENT", "both or neither id array, both or neither coordinate layout,\n"
                       "negative counts, id_base not 0 or 1"),
                      ("OUT_OF_RANGE", "an id outside [id_base, num_vertices + id_base)"),
                      ("INVALID_MESH", "NaN or infinite coordinate"), ("OUT_OF_MEMORY", "")],
         ownership="the caller destroys *out_mesh", threads="any", since="0.2")

macro("HXS_BLOCK_INTERFACE_VALUES", "20", "Values per block interface in hxs_structure_copy_block_interfaces().")

function("hxs_structure_copy_lattice_hexes",
         "Copy component `component`'s hexes in lattice order: ni*nj*nk hex ids, i fastest (dims from\n"
         "hxs_structure_copy_component_dims).", [
             Handle("structure"),
             Value("hxs_id", "component", "0 <= component < hxs_structure_num_components()", index="components"),
             Copy("hxs_id", "out_hexes", ids="all"),
         ], statuses=[("INVALID_ARGUMENT", "a degenerate component")], since="0.2")

function("hxs_structure_copy_lattice_vertices",
         "Copy component `component`'s vertices in lattice order: (ni+1)(nj+1)(nk+1) vertex ids,\n"
         "vertex (i,j,k) at index i + (ni+1)(j + (nj+1)k).", [
             Handle("structure"),
             Handle("mesh", doc="the mesh the structure was extracted from"),
             Value("hxs_id", "component", "0 <= component < hxs_structure_num_components()", index="components"),
             Copy("hxs_id", "out_vertices", ids="all"),
         ], statuses=[("INVALID_ARGUMENT", "a degenerate component, another mesh")], since="0.2")

function("hxs_structure_num_block_interfaces",
         "Number of block interfaces: patches between two non-degenerate components.",
         [Handle("structure"), Handle("mesh", doc="the mesh the structure was extracted from"), Count()],
         statuses=[("INVALID_ARGUMENT", "another mesh")], since="0.2")

function("hxs_structure_copy_block_interfaces",
         "Copy the block interfaces, HXS_BLOCK_INTERFACE_VALUES per interface: patch, block a, block\n"
         "b (component ids), side of a, side of b (0..5 = -i, +i, -j, +j, -k, +k), a's vertex index\n"
         "range begin (i, j, k) and end (inclusive), b's begin and end, and the CGNS transform t[3]\n"
         "(a's axis d runs along b's axis |t[d]|-1, sign = direction: b = begin_b + T (x - begin_a)).\n"
         "Ids and positions are 1-based in Fortran, sides and the transform are not.", [
             Handle("structure"),
             Handle("mesh", doc="the mesh the structure was extracted from"),
             Copy("hxs_id", "out_values", width=20, ids=[0, 1, 2, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]),
         ], statuses=[("INVALID_ARGUMENT", "another mesh")], since="0.2")

function("hxs_structure_write_blocks",
         "Write the block lattices: .vtm (VTK multiblock of structured grids, one .vts per block in\n"
         "\"<path without .vtm>_blocks/\", point data vertex_id, cell data hex_id) or .cgns (one\n"
         "structured zone per block, interfaces as 1-to-1 connections; needs HXS_FEATURE_CGNS).\n"
         "Degenerate components are left out.", [
             Handle("structure"),
             Handle("mesh", doc="the mesh the structure was extracted from"),
             Text("path", "UTF-8 file name ending in .vtm or .cgns", test="HXS_TEST_OUTPUT_DIR \"/api_args.vtm\"",
                  file="write"),
         ], statuses=[("INVALID_ARGUMENT", "another extension, another mesh"), ("UNSUPPORTED", ".cgns without CGNS"),
                      ("IO", "")], since="0.2")

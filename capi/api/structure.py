# SPDX-License-Identifier: BSD-3-Clause
# Structure: singularity graph, base-complex, sheets and chords.
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 50

section("Structure",
        "An hxs_structure_t holds the global structure of a mesh (dissertation ch. 2 and §6.1),\n"
        "extracted once by hxs_structure_extract() and immutable afterwards; it owns its data and\n"
        "outlives the mesh (only the two write functions need the mesh again).\n"
        "- Singularity graph: singular edges are maximal chains of irregular mesh edges (interior\n"
        "  valence != 4, boundary valence != 2) of one valence and kind, split wherever the valence\n"
        "  or the interior/boundary status changes; open ones end at singular nodes, closed ones are\n"
        "  loops. A plain box has 12 singular edges (valence 1) and 8 singular nodes.\n"
        "- Base-complex: nodes (mesh vertices), edges (chains of mesh edges between nodes, singular\n"
        "  or regular), patches (quad sets bounded by 4 edges, between one or two components) and\n"
        "  components (hexes flood-filled between patches). Each component is a structured block:\n"
        "  every hex has its (i,j,k) inside it, every component its dimensions and 8 corners. A\n"
        "  component that is not a topological cube is reported as degenerate (never an error).\n"
        "- Sheets (classes of parallel base-complex edges) and chords (classes of opposite patches),\n"
        "  each with its components, middle and side parts, open or closed, and its configuration.\n"
        "Ids of all these are 0-based and numbered deterministically. Counts equal those of the\n"
        "reference implementation the dissertation's published numbers come from.")

handle("structure", "A mesh's structure (hxs_structure_extract); destroy with hxs_structure_destroy.")

struct("hxs_structure_options", "Options for hxs_structure_extract().", [
    field("hxs_progress_fn", "progress", "called with fractions 0..1; non-zero return cancels; default NULL",
          default="NULL"),
    field("void*", "user_data", "passed to progress; default NULL", default="NULL"),
    field("size_t", "memory_limit_bytes", "working memory allowed, bytes; 0 (default) = no limit: a request\n"
          "whose estimate (from the counts and options) exceeds it fails with HXS_ERROR_OUT_OF_MEMORY\n"
          "before its large allocations", default="0", since="0.2"),
])

EXTRACT_STATUSES = [
    ("INVALID_MESH", "not valid for structure (hxs_validation_report.valid_for_structure: a hex\n"
     "repeating a vertex, duplicate hexes, not manifold, an open boundary, inconsistent orientation):\n"
     "the message names the first offending hex, quad, edge or vertex"),
    ("UNSUPPORTED", "more than 2^31-1 elements"), ("OUT_OF_MEMORY", "")]
function("hxs_structure_extract", "Extract the singularity graph, base-complex, sheets and chords of a mesh.",
         [Handle("mesh", doc="a manifold hex mesh (inverted or poor elements are fine)"), Options("hxs_structure_options"),
          HandleOut("structure")],
         statuses=EXTRACT_STATUSES + [("CANCELLED", "the progress callback returned non-zero; no structure")],
         ownership="the caller destroys *out_structure with hxs_structure_destroy",
         threads="per handle (the mesh may be used concurrently by const calls)", since="0.2")
function("hxs_structure_destroy", "Destroy a structure. NULL is a no-op.", [Handle("structure", mutable=True)],
         returns="void", threads="per handle (never while the structure is in use)")

for what, doc in [("singular_edges", "singular edges of the singularity graph"),
                  ("singular_nodes", "singular nodes of the singularity graph"),
                  ("nodes", "base-complex nodes"), ("edges", "base-complex edges"),
                  ("patches", "base-complex patches"),
                  ("components", "base-complex components (|BC|, the structure's complexity)"),
                  ("sheets", "base-complex sheets"), ("chords", "base-complex chords"),
                  ("degenerate_components", "components that are not topological cubes")]:
    function("hxs_structure_num_" + what, "Number of %s." % doc, [Handle("structure"), Count()])

struct("hxs_structure_summary",
       "The counts of a structure in one call (what `hexstruct structure --json` prints). Set\n"
       "struct_size (hxs_structure_summary_init) before the call.", [
           field("hxs_id", "num_hexes", "hexes of the mesh it was extracted from"),
           field("hxs_id", "num_singular_edges", ""),
           field("hxs_id", "num_closed_singular_edges", "singular edges that are loops"),
           field("hxs_id", "num_singular_nodes", ""),
           field("int32_t", "max_singular_valence", "the largest valence of a singular edge, 0 if none\n"
                 "(hxs_structure_num_singular_edges_of_valence() counts each)"),
           field("int32_t", "reserved", "0"),
           field("hxs_id", "num_nodes", "base-complex nodes"),
           field("hxs_id", "num_edges", "base-complex edges"),
           field("hxs_id", "num_patches", ""),
           field("hxs_id", "num_components", "|BC|"),
           field("hxs_id", "num_degenerate_components", "components that are not topological cubes"),
           field("hxs_id", "num_sheets", ""),
           field("hxs_id", "num_closed_sheets", "sheets with no middle edge on the boundary"),
           field("hxs_id", "num_regular_sheets", "configuration HXS_CONFIGURATION_REGULAR"),
           field("hxs_id", "num_tangled_sheets", "configuration bit HXS_CONFIGURATION_TANGLED"),
           field("hxs_id", "num_chords", ""),
           field("hxs_id", "num_closed_chords", "chords with no middle patch on the boundary"),
           field("hxs_id", "num_regular_chords", ""),
           field("hxs_id", "num_tangled_chords", ""),
       ], role="report", since="0.2")
function("hxs_structure_get_summary", "All counts of a structure.",
         [Handle("structure"), Report("hxs_structure_summary", "out_summary")], since="0.2")

function("hxs_structure_num_singular_edges_of_valence",
         "Number of singular edges of a valence (interior and boundary ones together).", [
             Handle("structure"),
             Value("int32_t", "valence", "hexes around each of the edge's mesh edges, >= 1", test="1"),
             Count()], statuses=[("INVALID_ARGUMENT", "valence < 1")])

function("hxs_structure_copy_singular_edge_values",
         "Copy the singular edges' values: 3 each: valence, boundary (0/1), closed (0/1).",
         [Handle("structure"), Copy("hxs_id", "out_values", width=3)], since="0.2")
function("hxs_structure_copy_singular_edge_nodes",
         "Copy the singular edges' end nodes: 2 singular node ids each, start and end (HXS_ID_INVALID\n"
         "for a loop without node; a loop through one node has it at both ends).",
         [Handle("structure"), Copy("hxs_id", "out_nodes", width=2, ids="all")], since="0.2")
function("hxs_structure_copy_singular_edge_offsets",
         "The singular edges as vertex chains (ragged): num_singular_edges+1 offsets; edge s has the\n"
         "mesh vertices offsets[s] .. offsets[s+1]-1 of hxs_structure_copy_singular_edge_vertices(),\n"
         "k+1 vertices for k mesh edges, the first repeated at the end of a closed edge.",
         [Handle("structure"), Copy("hxs_id", "out_offsets", ids="all")])
function("hxs_structure_copy_singular_edge_vertices",
         "The mesh vertices of the singular edges' chains, see hxs_structure_copy_singular_edge_offsets().",
         [Handle("structure"), Copy("hxs_id", "out_vertices", ids="all")])
function("hxs_structure_copy_singular_nodes", "Copy the mesh vertex of every singular node (num_singular_nodes values).",
         [Handle("structure"), Copy("hxs_id", "out_vertices", ids="all")])
function("hxs_structure_copy_nodes", "Copy the mesh vertex of every base-complex node (num_nodes values).",
         [Handle("structure"), Copy("hxs_id", "out_vertices", ids="all")])
function("hxs_structure_copy_edge_nodes", "Copy the base-complex edges' end nodes: 2 node ids each, start and end.",
         [Handle("structure"), Copy("hxs_id", "out_nodes", width=2, ids="all")], since="0.2")
function("hxs_structure_copy_edge_singular_edges",
         "Copy the singular edge every base-complex edge lies on (num_edges ids; HXS_ID_INVALID if regular).",
         [Handle("structure"), Copy("hxs_id", "out_singular_edges", ids="all")], since="0.2")
function("hxs_structure_copy_edge_boundary", "Copy whether each base-complex edge is on the boundary (num_edges 0/1 values).",
         [Handle("structure"), Copy("hxs_id", "out_flags")], since="0.2")
function("hxs_structure_copy_edge_offsets",
         "The base-complex edges as vertex chains (ragged), as the singular-edge pair: num_edges+1\n"
         "offsets into hxs_structure_copy_edge_vertices().",
         [Handle("structure"), Copy("hxs_id", "out_offsets", ids="all")])
function("hxs_structure_copy_edge_vertices",
         "The mesh vertices of each base-complex edge's chain, from its start node to its end node.",
         [Handle("structure"), Copy("hxs_id", "out_vertices", ids="all")])
function("hxs_structure_copy_patch_nodes",
         "Copy the patches' corners: 4 node ids each in cyclic order (HXS_ID_INVALID for a degenerate patch).",
         [Handle("structure"), Copy("hxs_id", "out_nodes", width=4, ids="all")], since="0.2")
function("hxs_structure_copy_patch_components",
         "Copy the patches' components: 2 component ids each (the second HXS_ID_INVALID on the boundary).",
         [Handle("structure"), Copy("hxs_id", "out_components", width=2, ids="all")], since="0.2")
function("hxs_structure_copy_hex_components", "Copy the component of every hex (num_hexes values).",
         [Handle("structure"), Copy("hxs_id", "out_components", ids="all")])
function("hxs_structure_copy_hex_ijk",
         "Copy every hex's (i,j,k) inside its component's block: 3*num_hexes values, 0 <= i < ni\n"
         "etc.; -1 -1 -1 for hexes of degenerate components.",
         [Handle("structure"), Copy("hxs_id", "out_ijk", width=3, ids="all")])
function("hxs_structure_copy_component_dims",
         "Copy every component's block dimensions (ni, nj, nk): 3*num_components values, 0 0 0 for a\n"
         "degenerate component.", [Handle("structure"), Copy("hxs_id", "out_dims", width=3)])
function("hxs_structure_copy_component_corners",
         "Copy every component's 8 corner vertices (mesh vertex ids) in VTK_HEXAHEDRON order: corner\n"
         "0 at block position (0,0,0), 1 at (ni,0,0), 2 at (ni,nj,0), 3 at (0,nj,0), 4..7 the same at\n"
         "nk. 8*num_components values, HXS_ID_INVALID for a degenerate component.",
         [Handle("structure"), Copy("hxs_id", "out_vertices", width=8, ids="all")])
function("hxs_structure_copy_degenerate_components",
         "Copy the ids of the degenerate components (not topological cubes), ascending.",
         [Handle("structure"), Copy("hxs_id", "out_ids", ids="all")])
function("hxs_structure_copy_problems",
         "Why components or patches are degenerate, one line each (\"component 7 (12 hexes) is not a\n"
         "topological cube: ...\"); \"\" if none.", [Handle("structure"), TextOut()], since="0.2")

enum("hxs_configuration", "Sheet and chord configurations (§6.1.2.1), a bit set; 0 = regular.", [
    ("HXS_CONFIGURATION_REGULAR", 0, ""),
    ("HXS_CONFIGURATION_TANGENT_NODE", 1, "a node on more than one middle edge / middle patch"),
    ("HXS_CONFIGURATION_TANGENT_EDGE", 2, "a side edge with its components in several runs"),
    ("HXS_CONFIGURATION_TANGENT_PATCH", 4, "a side patch with members on both sides"),
    ("HXS_CONFIGURATION_TANGLED", 8, "a component in the sheet / chord twice"),
    ("HXS_CONFIGURATION_DEGENERATE", 16, "touches a degenerate component"),
])
enum("hxs_member",
     "The parts of a sheet or chord, for hxs_structure_copy_sheet_members(). For a sheet the\n"
     "middle edges are its class of parallel edges (SEm) and the middle patches those beside them\n"
     "(SPm); for a chord the middle patches are its class of parallel patches (CPm) and the middle\n"
     "edges theirs (CEm). Side parts are the components' other edges/patches (SEs/SPs, CEs/CPs).", [
         ("HXS_MEMBER_COMPONENTS", 0, ""), ("HXS_MEMBER_MIDDLE_EDGES", 1, ""), ("HXS_MEMBER_SIDE_EDGES", 2, ""),
         ("HXS_MEMBER_MIDDLE_PATCHES", 3, ""), ("HXS_MEMBER_SIDE_PATCHES", 4, ""), ("HXS_MEMBER_NODES", 5, ""),
         ("HXS_MEMBER_TANGLED_COMPONENTS", 6, ""), ("HXS_MEMBER_TANGENT_NODES", 7, ""),
         ("HXS_MEMBER_TANGENT_EDGES", 8, ""), ("HXS_MEMBER_TANGENT_PATCHES", 9, ""),
     ])

function("hxs_structure_copy_sheets",
         "Copy the sheets: 2 values each: closed (0/1: no middle edge on the boundary) and the\n"
         "hxs_configuration bits.", [Handle("structure"), Copy("hxs_id", "out_values", width=2)])
function("hxs_structure_copy_chords",
         "Copy the chords: 2 values each: closed (0/1: no middle patch on the boundary) and the\n"
         "hxs_configuration bits.", [Handle("structure"), Copy("hxs_id", "out_values", width=2)])
for which in ("sheet", "chord"):
    function("hxs_structure_copy_%s_members" % which, "Copy one part of a %s (ids ascending)." % which, [
        Handle("structure"),
        Value("hxs_id", which, "0 <= %s < hxs_structure_num_%ss()" % (which, which), index=which + "s"),
        Value("hxs_member", "kind", "an HXS_MEMBER_* part"),
        Copy("hxs_id", "out_ids", ids="all"),
    ])
function("hxs_structure_copy_edge_sheets",
         "Copy the sheet of every base-complex edge (num_edges values; each edge is in exactly one\n"
         "sheet's middle edges).", [Handle("structure"), Copy("hxs_id", "out_sheets", ids="all")])
function("hxs_structure_copy_patch_chords",
         "Copy the chord of every patch (num_patches values; each patch is in exactly one chord's\n"
         "middle patches).", [Handle("structure"), Copy("hxs_id", "out_chords", ids="all")])

for what, doc in [("singular_edges", "Write the singular edges as legacy VTK polylines (ASCII) for viewing,\n"
                   "atomically. Cell data: valence, boundary, closed, singular_edge."),
                  ("wireframe", "Write the base-complex wireframe (one polyline per base-complex edge) as legacy\n"
                   "VTK, atomically. Cell data: valence (components around), singular_valence (0 if regular),\n"
                   "sheet, boundary, edge.")]:
    function("hxs_structure_write_" + what, doc, [
        Handle("structure"),
        Handle("mesh", doc="the mesh the structure was extracted from (for the coordinates)"),
        Text("path", "UTF-8 file name", test="HXS_TEST_OUTPUT_DIR \"/api_args_structure.vtk\"", file="write"),
    ], statuses=[("INVALID_ARGUMENT", "NULL path, another mesh"), ("IO", "")])

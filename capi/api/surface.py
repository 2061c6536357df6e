# SPDX-License-Identifier: BSD-3-Clause
# Triangle surfaces (the input of generation).
from hexstruct_api import *

HEADER = "hexstruct"
ORDER = 30

section("Triangle surfaces (input of generation)",
        "An hxs_surface_t holds a triangle surface read from OFF, OBJ, STL or PLY.")

handle("surface", "A triangle surface; destroy with hxs_surface_destroy.")

function("hxs_surface_read", "Read a triangle surface (OFF, OBJ, STL, PLY; polygons are refused).", [
    Text("path", "UTF-8 file name", test="HXS_TEST_DATA_DIR \"/cube.off\"", file="read"),
    HandleOut("surface"),
], statuses=[("IO", ""), ("FORMAT", "malformed, truncated, polygons, NaN/Inf, ids out of range: the\n"
                       "message names file and line (or byte)"), ("UNSUPPORTED", "binary OFF")],
   ownership="the caller destroys *out_surface with hxs_surface_destroy", threads="any")
function("hxs_surface_num_vertices", "Number of vertices.", [Handle("surface"), Count()])
function("hxs_surface_num_triangles", "Number of triangles.", [Handle("surface"), Count()])
function("hxs_surface_copy_vertices", "Copy the coordinates: 3*num_vertices doubles, xyz interleaved.",
         [Handle("surface"), Copy("double", "out_coordinates", width=3)])
function("hxs_surface_copy_triangles", "Copy the triangles: 3*num_triangles vertex ids.",
         [Handle("surface"), Copy("hxs_id", "out_ids", width=3, ids="all")])
function("hxs_surface_destroy", "Destroy a surface. NULL is a no-op.", [Handle("surface", mutable=True)],
         returns="void", threads="per handle (never while the surface is in use)")

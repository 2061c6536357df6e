# SPDX-License-Identifier: BSD-3-Clause
# hxs_generate: sweep hex-meshing (dissertation ch. 4). Linked only into libhexstruct_generate,
# never into hxs_impl/libhexstruct: TetGen is AGPL-3, CGAL's parameterisation GPL-3.
hxs_add_concept(hxs_generate generate DEPENDS hxs_core hxs_io hxs_quality hxs_structure hxs_optimize)
target_include_directories(hxs_generate SYSTEM PRIVATE ${HXS_TETGEN_INCLUDE_DIR} ${HXS_CHOLMOD_INCLUDE_DIR})
target_compile_definitions(hxs_generate PRIVATE TETLIBRARY)
target_link_libraries(hxs_generate PRIVATE ${HXS_TETGEN_LIBRARY} CGAL::CGAL ${HXS_CHOLMOD_LIBRARY})

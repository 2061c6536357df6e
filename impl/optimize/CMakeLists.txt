# SPDX-License-Identifier: BSD-3-Clause
# Surface model (own bounding-volume tree: the core links no CGAL), constrained untangling and
# quality optimisation of hex meshes.
hxs_add_concept(hxs_optimize optimize DEPENDS hxs_core hxs_quality)

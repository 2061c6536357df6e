# SPDX-License-Identifier: BSD-3-Clause
# Structure simplification (dissertation ch. 6): base-complex sheet and chord collapse, ranking,
# topology constraints, the removal sequence and the binary search for the simplest mesh that
# passes the quality test after optimisation.
hxs_add_concept(hxs_simplify simplify DEPENDS hxs_core hxs_quality hxs_structure hxs_param hxs_optimize)

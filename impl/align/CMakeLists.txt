# SPDX-License-Identifier: BSD-3-Clause
# Alignment of singularities (dissertation ch. 5): misalignment candidates, their ranking and
# correction by zig-zag face sheets, then re-parameterisation and optimisation through param.
hxs_add_concept(hxs_align align DEPENDS hxs_core hxs_quality hxs_structure hxs_optimize hxs_param)

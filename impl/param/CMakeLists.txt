# SPDX-License-Identifier: BSD-3-Clause
# Re-parameterisation of a mesh over its base-complex: per-sheet resolutions from a target
# element count (dissertation Eq. 5.3–5.4) and conforming re-sampling of every component.
hxs_add_concept(hxs_param param DEPENDS hxs_core hxs_quality hxs_structure hxs_optimize)

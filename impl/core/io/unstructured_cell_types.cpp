// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/unstructured_cell_types.hpp"

namespace hxs::vtk_cell {
namespace {

struct CellTypeInfo {
  int code;
  const char* name;
  int nodes;
};

constexpr CellTypeInfo kTypes[] = {
    {0, "empty cell", 0},
    {1, "vertex", 1},
    {2, "poly-vertex", -1},
    {3, "line", 2},
    {4, "poly-line", -1},
    {5, "triangle", 3},
    {6, "triangle strip", -1},
    {7, "polygon", -1},
    {8, "pixel", 4},
    {9, "quad", 4},
    {10, "tetra", 4},
    {11, "voxel", 8},
    {12, "hexahedron", 8},
    {13, "wedge", 6},
    {14, "pyramid", 5},
    {15, "pentagonal prism", 10},
    {16, "hexagonal prism", 12},
    {21, "quadratic edge", 3},
    {22, "quadratic triangle", 6},
    {23, "quadratic quad", 8},
    {24, "quadratic tetra", 10},
    {25, "quadratic hexahedron", 20},
    {26, "quadratic wedge", 15},
    {27, "quadratic pyramid", 13},
    {28, "biquadratic quad", 9},
    {29, "triquadratic hexahedron", 27},
    {30, "quadratic-linear quad", 6},
    {31, "quadratic-linear wedge", 12},
    {32, "biquadratic-quadratic wedge", 18},
    {33, "biquadratic-quadratic hexahedron", 24},
    {34, "biquadratic triangle", 7},
    {35, "cubic line", 4},
    {36, "quadratic polygon", -1},
    {37, "triquadratic pyramid", 19},
    {41, "convex point set", -1},
    {42, "polyhedron", -1},
    {51, "parametric curve", -1},
    {52, "parametric surface", -1},
    {53, "parametric tri surface", -1},
    {54, "parametric quad surface", -1},
    {55, "parametric tetra region", -1},
    {56, "parametric hex region", -1},
    {60, "higher-order edge", -1},
    {61, "higher-order triangle", -1},
    {62, "higher-order quad", -1},
    {63, "higher-order polygon", -1},
    {64, "higher-order tetrahedron", -1},
    {65, "higher-order wedge", -1},
    {66, "higher-order pyramid", -1},
    {67, "higher-order hexahedron", -1},
    {68, "Lagrange curve", -1},
    {69, "Lagrange triangle", -1},
    {70, "Lagrange quadrilateral", -1},
    {71, "Lagrange tetrahedron", -1},
    {72, "Lagrange hexahedron", -1},
    {73, "Lagrange wedge", -1},
    {74, "Lagrange pyramid", -1},
    {75, "Bezier curve", -1},
    {76, "Bezier triangle", -1},
    {77, "Bezier quadrilateral", -1},
    {78, "Bezier tetrahedron", -1},
    {79, "Bezier hexahedron", -1},
    {80, "Bezier wedge", -1},
    {81, "Bezier pyramid", -1},
};

const CellTypeInfo* find(int64_t type) {
  for (const CellTypeInfo& t : kTypes)
    if (t.code == type) return &t;
  return nullptr;
}

}  // namespace

const char* name(int64_t type) {
  const CellTypeInfo* t = find(type);
  return t ? t->name : nullptr;
}

int nodes(int64_t type) {
  const CellTypeInfo* t = find(type);
  return t ? t->nodes : -1;
}

std::string describe(int64_t type) {
  const char* n = name(type);
  return "type " + std::to_string(type) + " (" + (n ? n : "unknown") + ")";
}

}  // namespace hxs::vtk_cell

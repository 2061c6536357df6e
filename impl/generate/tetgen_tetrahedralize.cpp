// SPDX-License-Identifier: BSD-3-Clause
#include "generate/tetgen_tetrahedralize.hpp"

#include <tetgen.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace hxs {

namespace {

void fill_plc(const TriangleSurface& surface, tetgenio& in) {
  const int64_t nv = surface.num_vertices(), nt = surface.num_triangles();
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(nv);
  in.pointlist = new REAL[3 * nv];
  for (int64_t i = 0; i < 3 * nv; ++i) in.pointlist[i] = surface.coordinates[i];
  in.numberoffacets = static_cast<int>(nt);
  in.facetlist = new tetgenio::facet[nt];
  for (int64_t t = 0; t < nt; ++t) {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = static_cast<int>(surface.triangles[3 * t + k]);
  }
}

void run_tetgen(const char* switches, tetgenio& in, tetgenio& out) {
  try {
    tetrahedralize(const_cast<char*>(switches), &in, &out);
  } catch (int code) {
    if (code == 3)
      throw Error(ErrorCode::InvalidMesh, "self-intersecting surface: TetGen found intersecting triangles");
    if (code == 4 || code == 5)
      throw Error(ErrorCode::InvalidMesh,
                  "surface has (nearly) touching or very small features: TetGen refused it (code " +
                      std::to_string(code) + ")");
    if (code == 1) throw Error(ErrorCode::OutOfMemory, "TetGen ran out of memory");
    throw Error(ErrorCode::NotConverged, "TetGen failed with code " + std::to_string(code));
  }
}

}  // namespace

TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double max_edge) {
  if (!(max_edge > 0) || !std::isfinite(max_edge))
    throw Error(ErrorCode::InvalidArgument, "target tet edge must be positive and finite");
  const int64_t nv = surface.num_vertices();
  tetgenio in, out;
  fill_plc(surface, in);
  // p: PLC, q2: radius-edge ratio bound, a: max volume (a regular tet of the edge), Y: keep the
  // boundary triangles, z: 0-based, Q: quiet. Refinement under q grades the tets from the
  // boundary triangles' size up to max_edge inside.
  const double volume = max_edge * max_edge * max_edge / (6.0 * std::sqrt(2.0));
  char switches[96];
  std::snprintf(switches, sizeof switches, "pq2a%.10gYzQ", volume);
  run_tetgen(switches, in, out);
  if (out.numberoftetrahedra <= 0 || out.numberofpoints < nv)
    throw Error(ErrorCode::NotConverged, "TetGen produced no tetrahedra");
  if (out.numberofcorners != 4) throw Error(ErrorCode::Internal, "TetGen returned non-linear tetrahedra");
  TetMesh mesh;
  mesh.coordinates.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  for (int64_t i = 0; i < 3 * nv; ++i)
    if (mesh.coordinates[i] != surface.coordinates[i])
      throw Error(ErrorCode::InvalidMesh,
                  "TetGen moved or merged input vertex " + std::to_string(i / 3) + " (duplicate vertices?)");
  mesh.tets.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * static_cast<size_t>(out.numberoftetrahedra));
  mesh.boundary = surface;
  mesh.boundary_source.resize(static_cast<size_t>(surface.num_triangles()));
  for (size_t t = 0; t < mesh.boundary_source.size(); ++t) mesh.boundary_source[t] = static_cast<int64_t>(t);
  auto point = [&](int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&mesh.coordinates[3 * v]); };
  for (int64_t t = 0; t < mesh.num_tets(); ++t) {  // every tet positively oriented
    int64_t* v = &mesh.tets[4 * t];
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = point(v[k + 1]) - point(v[0]);
    if (e.determinant() < 0) std::swap(v[2], v[3]);
  }
  return mesh;
}

}  // namespace hxs

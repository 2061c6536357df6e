// SPDX-License-Identifier: BSD-3-Clause
#include "generate/tetgen_tetrahedralize.hpp"

#include <tetgen.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace hxs {

TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double target_edge) {
  if (!(target_edge > 0) || !std::isfinite(target_edge))
    throw Error(ErrorCode::InvalidArgument, "target tet edge must be positive and finite");
  const int64_t nv = surface.num_vertices(), nt = surface.num_triangles();
  tetgenio in, out;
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
  // p: PLC, q1.5: quality, a: max volume (regular tet of the target edge), Y: keep the
  // boundary, z: 0-based, Q: quiet.
  const double volume = target_edge * target_edge * target_edge / (6.0 * std::sqrt(2.0));
  char switches[96];
  std::snprintf(switches, sizeof switches, "pq1.5a%.10gYzQ", volume);
  try {
    tetrahedralize(switches, &in, &out);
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
  if (out.numberoftetrahedra <= 0 || out.numberofpoints < nv)
    throw Error(ErrorCode::NotConverged, "TetGen produced no tetrahedra");
  if (out.numberofcorners != 4) throw Error(ErrorCode::Internal, "TetGen returned non-linear tetrahedra");
  TetMesh mesh;
  mesh.coordinates.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  for (int64_t i = 0; i < 3 * nv; ++i)
    if (mesh.coordinates[i] != surface.coordinates[i])
      throw Error(ErrorCode::InvalidMesh,
                  "TetGen moved or merged input vertex " + std::to_string(i / 3) + " (duplicate vertices?)");
  mesh.tets.resize(4 * static_cast<size_t>(out.numberoftetrahedra));
  for (size_t i = 0; i < mesh.tets.size(); ++i) mesh.tets[i] = out.tetrahedronlist[i];
  // Make every tet positively oriented.
  for (int64_t t = 0; t < mesh.num_tets(); ++t) {
    int64_t* v = &mesh.tets[4 * t];
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &mesh.coordinates[3 * v[k]];
    double a[3], b[3], c[3];
    for (int d = 0; d < 3; ++d) a[d] = p[1][d] - p[0][d], b[d] = p[2][d] - p[0][d], c[d] = p[3][d] - p[0][d];
    double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    if (det < 0) std::swap(v[2], v[3]);
  }
  return mesh;
}

}  // namespace hxs

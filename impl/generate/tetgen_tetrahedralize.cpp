// SPDX-License-Identifier: BSD-3-Clause
#include "generate/tetgen_tetrahedralize.hpp"

#include <tetgen.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "generate/surface_tree.hpp"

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
  // Marker t + 1 on facet t: each output boundary face says which input triangle it lies on.
  in.facetmarkerlist = new int[nt];
  for (int64_t t = 0; t < nt; ++t) in.facetmarkerlist[t] = static_cast<int>(t + 1);
}

void run_tetgen(const char* switches, tetgenio& in, tetgenio& out, tetgenio* background) {
  try {
    tetrahedralize(const_cast<char*>(switches), &in, &out, nullptr, background);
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

TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double boundary_edge, double interior_edge) {
  if (!(boundary_edge > 0) || !std::isfinite(boundary_edge) || !std::isfinite(interior_edge))
    throw Error(ErrorCode::InvalidArgument, "target tet edge must be positive and finite");
  const int64_t nv = surface.num_vertices();
  tetgenio in, out;
  fill_plc(surface, in);
  // p: PLC, q1.5: quality, z: 0-based, Q: quiet; then either a: max volume (a regular tet of
  // the edge) or m: sizes from the background mesh. Without Y, TetGen refines the boundary
  // triangles too (points on them, so the geometry is the input's): level sets then meet the
  // surface at the tet size rather than at the input's resolution.
  char switches[96];
  if (interior_edge <= boundary_edge) {
    const double volume = boundary_edge * boundary_edge * boundary_edge / (6.0 * std::sqrt(2.0));
    std::snprintf(switches, sizeof switches, "pq1.5a%.10gzQ", volume);
    run_tetgen(switches, in, out, nullptr);
  } else {
    tetgenio background;
    run_tetgen("pq1.5zQ", in, background, nullptr);
    const SurfaceTree tree(surface.coordinates, surface.triangles);
    background.numberofpointmtrs = 1;
    background.pointmtrlist = new REAL[background.numberofpoints];
    for (int i = 0; i < background.numberofpoints; ++i) {
      const double d = tree.distance(Eigen::Map<const Eigen::Vector3d>(&background.pointlist[3 * i]));
      background.pointmtrlist[i] = std::min(interior_edge, boundary_edge + 0.5 * d);
    }
    run_tetgen("pq1.5mzQ", in, out, &background);
  }
  if (out.numberoftetrahedra <= 0 || out.numberofpoints < nv)
    throw Error(ErrorCode::NotConverged, "TetGen produced no tetrahedra");
  if (out.numberofcorners != 4) throw Error(ErrorCode::Internal, "TetGen returned non-linear tetrahedra");
  if (out.trifacemarkerlist == nullptr || out.numberoftrifaces <= 0)
    throw Error(ErrorCode::Internal, "TetGen returned no boundary faces");
  // Renumber: input vertices, then the other boundary points (by TetGen id), then the inside.
  const int64_t n = out.numberofpoints;
  for (int64_t i = 0; i < 3 * nv; ++i)
    if (out.pointlist[i] != surface.coordinates[i])
      throw Error(ErrorCode::InvalidMesh,
                  "TetGen moved or merged input vertex " + std::to_string(i / 3) + " (duplicate vertices?)");
  std::vector<uint8_t> on_boundary(static_cast<size_t>(n), 0);
  for (int64_t f = 0; f < 3 * static_cast<int64_t>(out.numberoftrifaces); ++f) on_boundary[out.trifacelist[f]] = 1;
  std::vector<int64_t> id(static_cast<size_t>(n), -1);
  int64_t next = 0;
  for (int64_t v = 0; v < nv; ++v) id[v] = next++;
  for (int64_t v = nv; v < n; ++v)
    if (on_boundary[v]) id[v] = next++;
  const int64_t nb = next;
  for (int64_t v = nv; v < n; ++v)
    if (!on_boundary[v]) id[v] = next++;
  TetMesh mesh;
  mesh.coordinates.resize(static_cast<size_t>(3 * n));
  for (int64_t v = 0; v < n; ++v)
    for (int d = 0; d < 3; ++d) mesh.coordinates[3 * id[v] + d] = out.pointlist[3 * v + d];
  mesh.tets.resize(4 * static_cast<size_t>(out.numberoftetrahedra));
  for (size_t i = 0; i < mesh.tets.size(); ++i) mesh.tets[i] = id[out.tetrahedronlist[i]];
  mesh.boundary.coordinates.assign(mesh.coordinates.begin(), mesh.coordinates.begin() + 3 * nb);
  auto point = [&](const std::vector<double>& c, int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&c[3 * v]); };
  for (int f = 0; f < out.numberoftrifaces; ++f) {
    const int marker = out.trifacemarkerlist[f];
    if (marker < 1 || marker > surface.num_triangles())
      throw Error(ErrorCode::Internal, "TetGen returned a boundary face on no input triangle");
    int64_t c[3];
    for (int k = 0; k < 3; ++k) c[k] = id[out.trifacelist[3 * f + k]];
    // Orient as the input triangle it lies on.
    const int64_t* t = &surface.triangles[3 * (marker - 1)];
    const Eigen::Vector3d want = (point(surface.coordinates, t[1]) - point(surface.coordinates, t[0]))
                                     .cross(point(surface.coordinates, t[2]) - point(surface.coordinates, t[0]));
    const Eigen::Vector3d have = (point(mesh.coordinates, c[1]) - point(mesh.coordinates, c[0]))
                                     .cross(point(mesh.coordinates, c[2]) - point(mesh.coordinates, c[0]));
    if (want.dot(have) < 0) std::swap(c[1], c[2]);
    mesh.boundary.triangles.insert(mesh.boundary.triangles.end(), {c[0], c[1], c[2]});
    mesh.boundary_source.push_back(marker - 1);
  }
  for (int64_t t = 0; t < mesh.num_tets(); ++t) {  // every tet positively oriented
    int64_t* v = &mesh.tets[4 * t];
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = point(mesh.coordinates, v[k + 1]) - point(mesh.coordinates, v[0]);
    if (e.determinant() < 0) std::swap(v[2], v[3]);
  }
  return mesh;
}

}  // namespace hxs

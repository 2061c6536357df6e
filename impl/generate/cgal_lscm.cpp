// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cgal_lscm.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <cmath>

#include "core/error.hpp"

namespace hxs {

std::vector<double> cgal_lscm(const Slice& slice) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using VertexIndex = Mesh::Vertex_index;
  namespace SMP = CGAL::Surface_mesh_parameterization;
  Mesh mesh;
  std::vector<VertexIndex> vertices;
  vertices.reserve(static_cast<size_t>(slice.num_vertices()));
  for (int64_t v = 0; v < slice.num_vertices(); ++v)
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(slice.coordinates[3 * v], slice.coordinates[3 * v + 1],
                                                       slice.coordinates[3 * v + 2])));
  for (int64_t t = 0; t < slice.num_triangles(); ++t)
    if (mesh.add_face(vertices[slice.triangles[3 * t]], vertices[slice.triangles[3 * t + 1]],
                      vertices[slice.triangles[3 * t + 2]]) == Mesh::null_face())
      throw Error(ErrorCode::NotConverged, "LSCM: a slice triangle is not manifold");
  const auto border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (border == Mesh::null_halfedge()) throw Error(ErrorCode::NotConverged, "LSCM: the slice has no border");
  auto uv = mesh.add_property_map<VertexIndex, Kernel::Point_2>("v:uv").first;
  const SMP::Error_code status = SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<Mesh>(), border, uv);
  if (status != SMP::OK)
    throw Error(ErrorCode::NotConverged, std::string("LSCM failed: ") + SMP::get_error_message(status));
  std::vector<double> flat(static_cast<size_t>(2 * slice.num_vertices()));
  for (int64_t v = 0; v < slice.num_vertices(); ++v) {
    flat[2 * v] = uv[vertices[v]].x();
    flat[2 * v + 1] = uv[vertices[v]].y();
    if (!std::isfinite(flat[2 * v]) || !std::isfinite(flat[2 * v + 1]))
      throw Error(ErrorCode::NotConverged, "LSCM produced a non-finite coordinate");
  }
  // Orientation and scale: counter-clockwise, with the 3D boundary length.
  double area = 0;
  for (int64_t t = 0; t < slice.num_triangles(); ++t) {
    const int64_t a = slice.triangles[3 * t], b = slice.triangles[3 * t + 1], c = slice.triangles[3 * t + 2];
    area += (flat[2 * b] - flat[2 * a]) * (flat[2 * c + 1] - flat[2 * a + 1]) -
            (flat[2 * c] - flat[2 * a]) * (flat[2 * b + 1] - flat[2 * a + 1]);
  }
  double length2 = 0, length3 = 0;
  const auto& loop = slice.boundary();
  for (size_t i = 0; i < loop.size(); ++i) {
    const int64_t a = loop[i], b = loop[(i + 1) % loop.size()];
    length2 += std::hypot(flat[2 * b] - flat[2 * a], flat[2 * b + 1] - flat[2 * a + 1]);
    length3 += std::sqrt(std::pow(slice.coordinates[3 * b] - slice.coordinates[3 * a], 2) +
                         std::pow(slice.coordinates[3 * b + 1] - slice.coordinates[3 * a + 1], 2) +
                         std::pow(slice.coordinates[3 * b + 2] - slice.coordinates[3 * a + 2], 2));
  }
  if (!(length2 > 0)) throw Error(ErrorCode::NotConverged, "LSCM collapsed the slice");
  const double scale = length3 / length2;
  for (int64_t v = 0; v < slice.num_vertices(); ++v) {
    flat[2 * v] *= (area < 0 ? -scale : scale);
    flat[2 * v + 1] *= scale;
  }
  return flat;
}

}  // namespace hxs

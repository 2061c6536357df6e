// SPDX-License-Identifier: BSD-3-Clause
#include "generate/tetgen_tetrahedralize.hpp"

#include <tetgen.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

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

[[noreturn]] void throw_tetgen_code(int code) {
  if (code == 3) throw Error(ErrorCode::InvalidMesh, "self-intersecting surface: TetGen found intersecting triangles");
  if (code == 4 || code == 5)
    throw Error(ErrorCode::InvalidMesh, "surface has (nearly) touching or very small features: TetGen refused it (code " +
                                            std::to_string(code) + ")");
  if (code == 1) throw Error(ErrorCode::OutOfMemory, "TetGen ran out of memory");
  throw Error(ErrorCode::NotConverged, "TetGen failed with code " + std::to_string(code));
}

// What the child sends back: a header, then the points and the tets.
struct TetgenHeader {
  int32_t code;  // TetGen's thrown code, 0 = success
  int32_t corners;
  int64_t points;
  int64_t tets;
};

bool write_all(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  for (size_t guard = 0; bytes > 0 && guard < (size_t(1) << 40); ++guard) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n, bytes -= static_cast<size_t>(n);
  }
  return bytes == 0;
}

// Debian's TetGen 1.5.0 keeps its assert()s, and on some refined surfaces (the shared
// cgal_joint and cgal_hand) its segment recovery or point location fails one and abort()s, which would end
// the caller's process. So TetGen runs in a forked child that sends the mesh back through a
// pipe, and a child that dies becomes an error. TetGen uses only malloc and stdio, which glibc
// keeps usable in the child of a threaded process; the child leaves with _exit (no atexit).
void run_tetgen(const char* switches, tetgenio& in, std::vector<double>& points, std::vector<int64_t>& tets) {
  int fds[2];
  if (::pipe(fds) != 0) throw Error(ErrorCode::Internal, "cannot create a pipe for TetGen");
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw Error(ErrorCode::OutOfMemory, "cannot fork the TetGen process");
  }
  if (child == 0) {
    ::close(fds[0]);
    TetgenHeader h{0, 0, 0, 0};
    tetgenio out;
    try {
      tetrahedralize(const_cast<char*>(switches), &in, &out);
    } catch (int code) {
      h.code = code == 0 ? -1 : code;
    } catch (...) {
      h.code = 1;  // std::bad_alloc
    }
    if (h.code == 0) h.corners = out.numberofcorners, h.points = out.numberofpoints, h.tets = out.numberoftetrahedra;
    bool ok = write_all(fds[1], &h, sizeof h);
    if (ok && h.code == 0) {
      ok = write_all(fds[1], out.pointlist, sizeof(REAL) * 3 * static_cast<size_t>(h.points));
      std::vector<int64_t> t(out.tetrahedronlist, out.tetrahedronlist + static_cast<size_t>(h.corners) * h.tets);
      ok = ok && write_all(fds[1], t.data(), sizeof(int64_t) * t.size());
    }
    ::_exit(ok ? 0 : 2);
  }
  ::close(fds[1]);
  std::vector<char> data;
  char buffer[1 << 16];
  for (size_t guard = 0; guard < (size_t(1) << 40); ++guard) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.insert(data.end(), buffer, buffer + n);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status))
    throw Error(ErrorCode::NotConverged,
                "TetGen stopped on this surface (signal " + std::to_string(WTERMSIG(status)) +
                    ": an internal assertion failed, as TetGen 1.5.0 may on some refined surfaces); try another "
                    "edge fraction or a surface with better-shaped triangles");
  TetgenHeader h{};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || data.size() < sizeof h)
    throw Error(ErrorCode::Internal, "the TetGen process did not return its mesh");
  std::memcpy(&h, data.data(), sizeof h);
  if (h.code != 0) throw_tetgen_code(h.code);
  if (h.corners != 4) throw Error(ErrorCode::Internal, "TetGen returned non-linear tetrahedra");
  const size_t point_bytes = sizeof(double) * 3 * static_cast<size_t>(h.points);
  const size_t tet_bytes = sizeof(int64_t) * 4 * static_cast<size_t>(h.tets);
  if (h.points < 0 || h.tets < 0 || data.size() != sizeof h + point_bytes + tet_bytes)
    throw Error(ErrorCode::Internal, "the TetGen process returned a truncated mesh");
  points.resize(3 * static_cast<size_t>(h.points));
  tets.resize(4 * static_cast<size_t>(h.tets));
  std::memcpy(points.data(), data.data() + sizeof h, point_bytes);
  std::memcpy(tets.data(), data.data() + sizeof h + point_bytes, tet_bytes);
}

}  // namespace

TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double max_edge) {
  if (!(max_edge > 0) || !std::isfinite(max_edge))
    throw Error(ErrorCode::InvalidArgument, "target tet edge must be positive and finite");
  const int64_t nv = surface.num_vertices();
  tetgenio in;
  fill_plc(surface, in);
  // p: PLC, q2: radius-edge ratio bound, a: max volume (a regular tet of the edge), Y: keep the
  // boundary triangles, z: 0-based, Q: quiet. Refinement under q grades the tets from the
  // boundary triangles' size up to max_edge inside.
  const double volume = max_edge * max_edge * max_edge / (6.0 * std::sqrt(2.0));
  char switches[96];
  std::snprintf(switches, sizeof switches, "pq2a%.10gYzQ", volume);
  TetMesh mesh;
  run_tetgen(switches, in, mesh.coordinates, mesh.tets);
  if (mesh.tets.empty() || mesh.num_vertices() < nv) throw Error(ErrorCode::NotConverged, "TetGen produced no tetrahedra");
  for (int64_t i = 0; i < 3 * nv; ++i)
    if (mesh.coordinates[i] != surface.coordinates[i])
      throw Error(ErrorCode::InvalidMesh,
                  "TetGen moved or merged input vertex " + std::to_string(i / 3) + " (duplicate vertices?)");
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

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/read_ovm.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/hex_reference.hpp"
#include "core/io/ovm_hex_numbering.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

using Quad = std::array<int64_t, 4>;

// The cycle rotated to start at its smallest id, so equal cycles compare equal.
Quad canonical(Quad q) {
  std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
  return q;
}

bool on_face(const Quad& f, int64_t v) { return std::find(f.begin(), f.end(), v) != f.end(); }

// True if `hex` (VTK order) has exactly these six outward faces.
bool matches(const std::array<Quad, 6>& faces, const std::array<int64_t, 8>& hex) {
  std::array<Quad, 6> want, got;
  for (int f = 0; f < 6; ++f) {
    Quad q;
    for (int k = 0; k < 4; ++k) q[static_cast<size_t>(k)] = hex[static_cast<size_t>(hex_ref::kFaceCorners[f][k])];
    want[static_cast<size_t>(f)] = canonical(q);
    got[static_cast<size_t>(f)] = canonical(faces[static_cast<size_t>(f)]);
  }
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  return want == got;
}

// The three faces (indices into ovm_hex::kFaces) that meet at each OVM corner.
struct CornerFaces {
  int faces[8][3];
};
constexpr CornerFaces corner_faces() {
  CornerFaces out{};
  for (int k = 0; k < 8; ++k) {
    int n = 0;
    for (int f = 0; f < 6; ++f)
      for (int j = 0; j < 4; ++j)
        if (ovm_hex::kFaces[f][j] == k) out.faces[k][n++] = f;
  }
  return out;
}
constexpr CornerFaces kCornerFaces = corner_faces();

// Cells written by OVM's HexahedralMesh (and by write_ovm) list their half-faces in OVM's
// order; then each corner is the one vertex its three faces share, which recovers the file's
// own corner numbering exactly.
bool corners_in_ovm_order(const std::array<Quad, 6>& faces, std::array<int64_t, 8>& hex) {
  for (int k = 0; k < 8; ++k) {
    const Quad& a = faces[static_cast<size_t>(kCornerFaces.faces[k][0])];
    const Quad& b = faces[static_cast<size_t>(kCornerFaces.faces[k][1])];
    const Quad& c = faces[static_cast<size_t>(kCornerFaces.faces[k][2])];
    int64_t found = -1;
    int hits = 0;
    for (const int64_t v : a)
      if (on_face(b, v) && on_face(c, v)) {
        found = v;
        ++hits;
      }
    if (hits != 1) return false;
    hex[static_cast<size_t>(ovm_hex::kOvmToVtk[k])] = found;
  }
  return true;
}

// Rebuilds the hex (VTK order) from its six faces, given as outward cycles (counter-clockwise
// seen from outside); returns a reason on failure.
const char* hex_from_quads(const std::array<Quad, 6>& faces, std::array<int64_t, 8>& hex) {
  std::array<int64_t, 24> from{}, to{};
  int n = 0;
  for (const Quad& f : faces)
    for (int k = 0; k < 4; ++k) {
      from[static_cast<size_t>(n)] = f[static_cast<size_t>(k)];
      to[static_cast<size_t>(n)] = f[static_cast<size_t>((k + 1) % 4)];
      if (from[static_cast<size_t>(n)] == to[static_cast<size_t>(n)]) return "a face repeats a vertex";
      ++n;
    }
  std::array<int64_t, 24> sorted = from;
  std::sort(sorted.begin(), sorted.end());
  if (std::unique(sorted.begin(), sorted.end()) - sorted.begin() != 8) return "it does not have 8 distinct vertices";
  // Closed and consistently oriented: every directed edge once, and its reverse once.
  std::array<std::pair<int64_t, int64_t>, 24> directed;
  for (size_t i = 0; i < 24; ++i) directed[i] = {from[i], to[i]};
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i < 24; ++i) {
    if (i + 1 < 24 && directed[i] == directed[i + 1]) return "its faces are not consistently oriented";
    if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(directed[i].second, directed[i].first)))
      return "its faces do not close up";
  }
  if (corners_in_ovm_order(faces, hex) && matches(faces, hex)) return nullptr;
  // Any other face order: the first face is the bottom (0 3 2 1 seen from outside) and each
  // bottom corner's neighbour off the bottom is the corner above it.
  const Quad& bottom = faces[0];
  hex[0] = bottom[0];
  hex[1] = bottom[3];
  hex[2] = bottom[2];
  hex[3] = bottom[1];
  for (size_t c = 0; c < 4; ++c) {
    int found = 0;
    for (size_t i = 0; i < 24; ++i) {
      if (from[i] != hex[c] || on_face(bottom, to[i])) continue;
      hex[c + 4] = to[i];
      ++found;
    }
    if (found != 1) return "it is not a hexahedron";
  }
  if (!matches(faces, hex)) return "it is not a hexahedron";
  return nullptr;
}

bool is_property_keyword(std::string_view t) {
  for (const char* k : {"vprop", "eprop", "heprop", "fprop", "hfprop", "cprop", "mprop"})
    if (iequals(t, k)) return true;
  return false;
}

int64_t section_count(TextScanner& s, const char* keyword, const char* what) {
  const std::string_view kw = s.next_token(keyword);
  if (!iequals(kw, keyword)) s.fail(std::string("expected the ") + keyword + " section, found " + quote_token(kw));
  s.expect_end_of_line(keyword);
  const int64_t n = s.next_count(what);
  s.expect_end_of_line(what);
  return n;
}

}  // namespace

ReadResult read_ovm(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes, '#');
  if (s.at_end()) s.fail("empty file");
  if (iequals(s.peek_token(), "OVM")) {
    s.next_token("OVM");
    const std::string_view kind = s.next_token("ASCII");
    if (iequals(kind, "BINARY")) throw Error(ErrorCode::Unsupported, s.message("binary OVM files are not supported"));
    if (!iequals(kind, "ASCII")) s.fail("expected 'OVM ASCII', found 'OVM " + std::string(kind) + "'");
    s.expect_end_of_line("the OVM header");
  } else if (!iequals(s.peek_token(), "Vertices")) {
    const std::string_view first = s.next_token("OVM");
    s.fail("not an OVM file: expected 'OVM ASCII' or Vertices, found " + quote_token(first));
  }

  ReadResult out;
  out.format = MeshFormat::Ovm;
  const int64_t nv = section_count(s, "Vertices", "the vertex count");
  s.check_fits(nv, 6, "vertex");
  require_mesh_limit(nv, "vertices", s.file() + ":" + std::to_string(s.line()));  // after the file-size check
  std::vector<double> xyz(static_cast<size_t>(3 * nv));
  for (int64_t i = 0; i < nv; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double v = s.next_double("a coordinate");
      if (!std::isfinite(v))
        s.fail("vertex " + std::to_string(i) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
      xyz[static_cast<size_t>(3 * i + k)] = v;
    }
    s.expect_end_of_line("a vertex's 3 coordinates");
  }

  const int64_t ne = section_count(s, "Edges", "the edge count");
  s.check_fits(ne, 4, "edge");
  std::vector<int64_t> edges(static_cast<size_t>(2 * ne));
  for (int64_t e = 0; e < ne; ++e) {
    for (int k = 0; k < 2; ++k) {
      const int64_t v = s.next_int("an edge's vertex");
      if (v < 0 || v >= nv) s.fail("edge " + std::to_string(e) + " uses vertex " + std::to_string(v) + " of " + std::to_string(nv));
      edges[static_cast<size_t>(2 * e + k)] = v;
    }
    if (edges[static_cast<size_t>(2 * e)] == edges[static_cast<size_t>(2 * e + 1)])
      s.fail("edge " + std::to_string(e) + " joins vertex " + std::to_string(edges[static_cast<size_t>(2 * e)]) + " to itself");
    s.expect_end_of_line("an edge's 2 vertices");
  }
  auto from_vertex = [&](int64_t he) { return edges[static_cast<size_t>(2 * (he >> 1) + (he & 1))]; };
  auto to_vertex = [&](int64_t he) { return edges[static_cast<size_t>(2 * (he >> 1) + 1 - (he & 1))]; };

  const int64_t nf = section_count(s, "Faces", "the face count");
  s.check_fits(nf, 8, "face");
  std::vector<int64_t> face_offsets(1, 0);
  face_offsets.reserve(static_cast<size_t>(nf) + 1);
  std::vector<int64_t> face_vertices;  // from-vertex of each half-edge, face by face
  face_vertices.reserve(static_cast<size_t>(4 * nf));  // hex meshes: quads
  for (int64_t f = 0; f < nf; ++f) {
    const int64_t k = s.next_count("a face's half-edge count");
    if (k < 3) s.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " half-edges; a face needs at least 3");
    s.check_fits(k, 2, "half-edge");
    int64_t first = -1, previous = -1;
    for (int64_t j = 0; j < k; ++j) {
      const int64_t he = s.next_int("a half-edge id");
      if (he < 0 || he >= 2 * ne)
        s.fail("face " + std::to_string(f) + " uses half-edge " + std::to_string(he) + " of " + std::to_string(2 * ne));
      if (j == 0) first = he;
      if (previous >= 0 && to_vertex(previous) != from_vertex(he))
        s.fail("face " + std::to_string(f) + ": half-edge " + std::to_string(he) + " does not start where half-edge " +
               std::to_string(previous) + " ends");
      face_vertices.push_back(from_vertex(he));
      previous = he;
    }
    if (to_vertex(previous) != from_vertex(first))
      s.fail("face " + std::to_string(f) + ": its half-edges do not close into a cycle");
    face_offsets.push_back(static_cast<int64_t>(face_vertices.size()));
    s.expect_end_of_line("a face's half-edges");
  }

  const int64_t nc = section_count(s, "Polyhedra", "the polyhedron count");
  s.check_fits(nc, 8, "polyhedron");
  require_mesh_limit(nc, "polyhedra", s.file() + ":" + std::to_string(s.line()));  // after the file-size check
  std::vector<int64_t> hexes;
  hexes.reserve(static_cast<size_t>(8 * nc));
  int64_t skipped = 0;
  for (int64_t c = 0; c < nc; ++c) {
    const int64_t k = s.next_count("a polyhedron's half-face count");
    const size_t cell_at = s.token_start();
    if (k < 4) s.fail("polyhedron " + std::to_string(c) + " has " + std::to_string(k) + " half-faces; a cell needs at least 4");
    s.check_fits(k, 2, "half-face");
    bool hex_candidate = k == 6;
    std::array<Quad, 6> quads{};
    for (int64_t j = 0; j < k; ++j) {
      const int64_t hf = s.next_int("a half-face id");
      if (hf < 0 || hf >= 2 * nf)
        s.fail("polyhedron " + std::to_string(c) + " uses half-face " + std::to_string(hf) + " of " + std::to_string(2 * nf));
      const int64_t f = hf >> 1;
      const int64_t begin = face_offsets[static_cast<size_t>(f)];
      const int64_t size = face_offsets[static_cast<size_t>(f) + 1] - begin;
      if (size != 4) hex_candidate = false;
      if (hex_candidate) {
        Quad& q = quads[static_cast<size_t>(j)];
        for (int i = 0; i < 4; ++i) q[static_cast<size_t>(i)] = face_vertices[static_cast<size_t>(begin + i)];
        // OVM half-faces point into the cell; hex_from_quads works with outward cycles, which
        // are the reverse: half-face 2i (face i as listed) is reversed, 2i+1 is the listing.
        if (!(hf & 1)) std::reverse(q.begin(), q.end());
      }
    }
    s.expect_end_of_line("a polyhedron's half-faces");
    if (!hex_candidate) {
      ++skipped;
      continue;
    }
    std::array<int64_t, 8> hex{};
    if (const char* why = hex_from_quads(quads, hex))
      s.fail_at(cell_at, "polyhedron " + std::to_string(c) + " has 6 quadrilateral half-faces but " + why);
    hexes.insert(hexes.end(), hex.begin(), hex.end());
  }
  if (!s.at_end()) {
    const std::string_view t = s.next_token("a property");
    if (!is_property_keyword(t)) s.fail("unexpected " + quote_token(t) + " after the Polyhedra section");
    out.notes.push_back("ignored the OVM properties from line " + std::to_string(s.line()));
  }
  if (skipped > 0)
    out.notes.push_back("skipped " + std::to_string(skipped) + " polyhedra that are not hexahedra (not 6 quadrilaterals)");
  if (hexes.empty()) out.notes.push_back("the file has no hexahedra: the mesh is empty");
  out.mesh = HexMesh(std::move(xyz), std::move(hexes));
  return out;
}

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/read_medit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

// Sections skipped with their number of values per entry (3-D meshes).
struct SkippedSection {
  const char* keyword;
  int values;
};
constexpr SkippedSection kSkipped[] = {
    {"Edges", 3},
    {"Triangles", 4},
    {"Tetrahedra", 5},
    {"Prisms", 7},
    {"Pentahedra", 7},
    {"Pyramids", 6},
    {"Corners", 1},
    {"Ridges", 1},
    {"RequiredVertices", 1},
    {"RequiredEdges", 1},
    {"RequiredTriangles", 1},
    {"RequiredQuadrilaterals", 1},
    {"RequiredTetrahedra", 1},
    {"RequiredHexahedra", 1},
    {"Normals", 3},
    {"Tangents", 3},
    {"NormalAtVertices", 2},
    {"NormalAtTriangleVertices", 3},
    {"NormalAtQuadrilateralVertices", 3},
    {"TangentAtVertices", 2},
    {"TangentAtEdges", 3},
    {"EdgesP2", 4},
    {"TrianglesP2", 7},
    {"QuadrilateralsQ2", 10},
    {"TetrahedraP2", 11},
    {"HexahedraQ2", 28},
};

}  // namespace

ReadResult read_medit(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes, '#');
  if (s.at_end()) s.fail("empty file");
  const std::string_view magic = s.next_token("MeshVersionFormatted");
  if (!iequals(magic, "MeshVersionFormatted"))
    s.fail("not a MEDIT file: expected MeshVersionFormatted, found " + quote_token(magic));
  const int64_t version = s.next_int("the MEDIT version");
  if (version < 1 || version > 4) s.fail("unknown MEDIT version " + std::to_string(version));

  ReadResult out;
  out.format = MeshFormat::Medit;
  int64_t dimension = 0;
  std::vector<double> xyz;
  std::vector<int64_t> vertex_refs;
  std::vector<int64_t> hexes;
  std::vector<int64_t> hex_refs;
  bool have_vertices = false, have_hexes = false;
  size_t hex_data = 0;
  std::vector<int64_t> quads;  // 4 ids + ref per quad with a non-zero ref
  std::vector<size_t> quad_at;
  int64_t unreferenced_quads = 0;
  bool ended = false;
  while (!s.at_end()) {
    const std::string_view kw = s.next_token("a MEDIT keyword");
    const size_t kw_at = s.token_start();
    if (iequals(kw, "End")) {
      ended = true;
      break;
    }
    if (iequals(kw, "Dimension")) {
      if (dimension != 0) s.fail("a second Dimension");
      dimension = s.next_int("the dimension");
      if (dimension != 3)
        s.fail("Dimension " + std::to_string(dimension) + ": only 3-D meshes can hold hexahedra");
      continue;
    }
    if (iequals(kw, "MeshVersionFormatted")) s.fail("a second MeshVersionFormatted");
    if (dimension == 0) s.fail(std::string(quote_token(kw)) + " before Dimension");
    if (iequals(kw, "Vertices")) {
      if (have_vertices) s.fail("a second Vertices section");
      have_vertices = true;
      const int64_t n = s.next_count("the vertex count");
      s.check_fits(n, 8, "vertex");
      require_mesh_limit(n, "vertices", s.file() + ":" + std::to_string(s.line()));  // after the file-size check
      xyz.resize(static_cast<size_t>(3 * n));
      vertex_refs.resize(static_cast<size_t>(n));
      for (int64_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
          const double v = s.next_double("a coordinate");
          if (!std::isfinite(v))
            s.fail("vertex " + std::to_string(i + 1) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
          xyz[static_cast<size_t>(3 * i + k)] = v;
        }
        vertex_refs[static_cast<size_t>(i)] = s.next_int("a vertex reference");
      }
      continue;
    }
    if (iequals(kw, "Hexahedra")) {
      if (have_hexes) s.fail("a second Hexahedra section");
      have_hexes = true;
      const int64_t n = s.next_count("the hexahedron count");
      s.check_fits(n, 18, "hexahedron");
      require_mesh_limit(n, "hexahedra", s.file() + ":" + std::to_string(s.line()));  // after the file-size check
      hexes.resize(static_cast<size_t>(8 * n));
      hex_refs.resize(static_cast<size_t>(n));
      hex_data = s.offset();
      for (int64_t i = 0; i < n; ++i) {
        for (int k = 0; k < 8; ++k) {
          hexes[static_cast<size_t>(8 * i + k)] = s.next_int("a vertex id");
          if (i == 0 && k == 0) hex_data = s.token_start();
        }
        hex_refs[static_cast<size_t>(i)] = s.next_int("a hexahedron reference");
      }
      continue;
    }
    if (iequals(kw, "Quadrilaterals") || iequals(kw, "Quads")) {
      const int64_t n = s.next_count("the quadrilateral count");
      s.check_fits(n, 10, "quadrilateral");
      for (int64_t i = 0; i < n; ++i) {
        int64_t q[5];
        for (int k = 0; k < 5; ++k) q[k] = s.next_int(k < 4 ? "a vertex id" : "a quadrilateral reference");
        if (q[4] == 0) {
          ++unreferenced_quads;
          continue;
        }
        quads.insert(quads.end(), q, q + 5);
        quad_at.push_back(s.token_start());
      }
      continue;
    }
    const SkippedSection* skipped = nullptr;
    for (const SkippedSection& k : kSkipped)
      if (iequals(kw, k.keyword)) skipped = &k;
    if (!skipped) s.fail("unknown MEDIT section " + quote_token(kw));
    const int64_t n = s.next_count("the entry count");
    s.check_fits(n, 2 * skipped->values, "entry");
    for (int64_t i = 0; i < n * skipped->values; ++i) s.next_double("a value");
    out.notes.push_back("skipped " + std::to_string(n) + " " + skipped->keyword + " (line " +
                        std::to_string(s.line_at(kw_at)) + ")");
  }
  if (!ended) s.fail_at(bytes.size(), "missing End (truncated file?)");
  if (!s.at_end()) s.fail("unexpected " + quote_token(s.peek_token()) + " after End");
  if (!have_vertices) s.fail_at(0, "no Vertices section");

  // Ids are checked once both sections are known (Hexahedra may come first); a failing id's
  // line is found by re-scanning the section.
  const int64_t nv = static_cast<int64_t>(vertex_refs.size());
  for (size_t i = 0; i < hexes.size(); ++i) {
    const int64_t id = hexes[i];
    if (id < 1 || id > nv) {
      const int64_t token = static_cast<int64_t>(i / 8) * 9 + static_cast<int64_t>(i % 8);
      s.fail_at(s.token_offset(hex_data, token), "hexahedron " + std::to_string(i / 8 + 1) + " uses vertex " +
                                                      std::to_string(id) + " of " + std::to_string(nv));
    }
    hexes[i] = id - 1;
  }
  auto add_refs = [&](const std::vector<int64_t>& refs, bool on_cells) {
    bool any = false;
    for (const int64_t r : refs) any = any || r != 0;
    if (!any) return;
    DataArray a;
    a.name = "ref";
    a.on_cells = on_cells;
    a.components = 1;
    // References are integers: written to VTK files as int (or 64-bit when one needs it).
    a.type = DataType::Int32;
    for (const int64_t r : refs)
      if (r > INT32_MAX || r < INT32_MIN) a.type = DataType::Int64;
    a.values.assign(refs.begin(), refs.end());
    out.arrays.push_back(std::move(a));
  };
  add_refs(vertex_refs, false);
  add_refs(hex_refs, true);
  if (hexes.empty()) out.notes.push_back("the file has no hexahedra: the mesh is empty");
  if (unreferenced_quads > 0)
    out.notes.push_back("skipped " + std::to_string(unreferenced_quads) + " Quadrilaterals with reference 0");
  out.mesh = HexMesh(std::move(xyz), std::move(hexes));
  // References become sets: non-zero vertex refs node sets, non-zero hex refs element blocks,
  // referenced quadrilaterals side sets (each must be a face of a hexahedron).
  std::map<int64_t, NodeSet> node_sets;
  for (size_t v = 0; v < vertex_refs.size(); ++v)
    if (vertex_refs[v] != 0) node_sets[vertex_refs[v]].vertices.push_back(static_cast<int64_t>(v));
  std::map<int64_t, ElementBlock> blocks;
  for (size_t h = 0; h < hex_refs.size(); ++h)
    if (hex_refs[h] != 0) blocks[hex_refs[h]].hexes.push_back(static_cast<int64_t>(h));
  std::map<int64_t, SideSet> side_sets;
  for (size_t i = 0; i < quad_at.size(); ++i) {
    std::array<int64_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      const int64_t id = quads[5 * i + static_cast<size_t>(k)];
      if (id < 1 || id > nv)
        s.fail_at(quad_at[i], "quadrilateral uses vertex " + std::to_string(id) + " of " + std::to_string(nv));
      q[static_cast<size_t>(k)] = id - 1;
    }
    const std::optional<HexFace> f = find_hex_face(out.mesh, q);
    if (!f) s.fail_at(quad_at[i], "quadrilateral with reference " + std::to_string(quads[5 * i + 4]) +
                                      " is not a face of any hexahedron");
    std::vector<HexFace>& sides = side_sets[quads[5 * i + 4]].sides;
    if (std::find(sides.begin(), sides.end(), *f) == sides.end()) sides.push_back(*f);
  }
  auto take = [](auto& by_ref, auto& into) {
    for (auto& [ref, set] : by_ref) {
      if (ref < 1) continue;  // set ids are >= 1; negative refs stay in the "ref" arrays only
      set.id = ref;
      into.push_back(std::move(set));
    }
  };
  take(node_sets, out.sets.node_sets);
  take(side_sets, out.sets.side_sets);
  take(blocks, out.sets.element_blocks);
  return out;
}

}  // namespace hxs

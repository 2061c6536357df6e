// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/gmsh_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

constexpr int kPoint = 15, kLine = 1, kTriangle = 2, kQuad = 3, kHex = 5;

// Nodes per element of the fixed-size Gmsh element types (1..31 and 92/93); 0 = unknown.
int nodes_of_type(int64_t type) {
  static constexpr int table[] = {0,  2,  3,  4, 4,  8,  6,  5,  3,   6,  9,  10, 27, 18, 14, 1,
                                  8,  20, 15, 13, 9, 10, 12, 15, 15, 21, 4,  5,  6,  20, 35, 56};
  if (type >= 1 && type < static_cast<int64_t>(sizeof table / sizeof table[0])) return table[type];
  if (type == 92) return 64;
  if (type == 93) return 125;
  return 0;
}

const char* type_name(int64_t type) {
  switch (type) {
    case kPoint: return "point";
    case kLine: return "line";
    case kTriangle: return "triangle";
    case kQuad: return "quadrangle";
    case 4: return "tetrahedron";
    case kHex: return "hexahedron";
    case 6: return "prism";
    case 7: return "pyramid";
    default: return "higher-order or other";
  }
}

struct TaggedQuad {
  std::array<int64_t, 4> nodes;  // node tags
  std::vector<int64_t> physicals;
  size_t at = 0;
};

class GmshParser {
 public:
  GmshParser(const std::string& file, std::string_view bytes) : s_(file, bytes) {}
  ReadResult parse();

 private:
  void parse_format();
  void parse_physical_names();
  void parse_entities();
  void parse_nodes_v2();
  void parse_nodes_v4();
  void parse_elements_v2();
  void parse_elements_v4();
  void add_element(int64_t tag, int64_t type, const std::vector<int64_t>& tags_of_nodes,
                   const std::vector<int64_t>& physicals, int dim, size_t at);
  void expect_end(const char* section);
  void skip_section(std::string_view name);
  int64_t node_index(int64_t tag, size_t at);
  void build_sets();

  TextScanner s_;
  int version_ = 0;  // 2 or 4
  ReadResult out_;
  std::map<std::pair<int, int64_t>, std::string> names_;  // (dim, physical tag) → name
  std::map<std::pair<int, int64_t>, std::vector<int64_t>> entity_physicals_;  // v4
  std::vector<double> xyz_;
  std::unordered_map<int64_t, int64_t> node_of_tag_;
  bool have_nodes_ = false, have_elements_ = false;
  std::vector<int64_t> hex_tags_;  // 8 node tags per hex, resolved after all nodes are known
  std::vector<size_t> hex_at_;
  std::vector<int64_t> hex_block_;  // physical volume tag or 0
  std::vector<int64_t> hex_element_tag_;
  std::vector<TaggedQuad> quads_;
  std::map<int64_t, std::set<int64_t>> node_sets_;  // physical tag → node tags
  std::map<int64_t, int> skipped_;                  // element type → count
  int64_t hexes_in_two_volumes_ = 0;
};

void GmshParser::expect_end(const char* section) {
  const std::string want = std::string("$End") + section;
  const std::string_view t = s_.next_token(want.c_str());
  if (t != want) s_.fail("expected " + want + ", found " + quote_token(t));
}

void GmshParser::skip_section(std::string_view name) {
  const size_t at = s_.token_start();
  const std::string end = "$End" + std::string(name.substr(1));
  while (true) {
    if (s_.at_end()) s_.fail_at(at, "section " + quote_token(name) + " has no " + end + " (truncated file?)");
    if (s_.next_token(end.c_str()) == end) break;
  }
  out_.notes.push_back("skipped section " + std::string(name) + " (line " + std::to_string(s_.line_at(at)) + ")");
}

void GmshParser::parse_format() {
  const std::string_view magic = s_.next_token("$MeshFormat");
  if (magic != "$MeshFormat") s_.fail("not a Gmsh file: expected $MeshFormat, found " + quote_token(magic));
  const std::string_view v = s_.next_token("the format version");
  const size_t v_at = s_.token_start();
  const int64_t file_type = s_.next_int("the file type");
  const int64_t data_size = s_.next_int("the data size");
  if (v == "2" || v == "2.0" || v == "2.1" || v == "2.2") {
    version_ = 2;
  } else if (v == "4.1") {
    version_ = 4;
  } else {
    throw Error(ErrorCode::Unsupported, s_.message_at(v_at, "Gmsh format version " + quote_token(v) +
                                                                " is not read (2.2 and 4.1 are)"));
  }
  if (file_type != 0)
    throw Error(ErrorCode::Unsupported, s_.message_at(v_at, "binary Gmsh files are not read; save as ASCII"));
  if (data_size != 8 && data_size != 4) s_.fail("data size " + std::to_string(data_size) + " (expected 8)");
  expect_end("MeshFormat");
}

void GmshParser::parse_physical_names() {
  const int64_t n = s_.next_count("the physical name count");
  s_.check_fits(n, 6, "physical name");
  for (int64_t i = 0; i < n; ++i) {
    const int64_t dim = s_.next_int("a physical dimension");
    if (dim < 0 || dim > 3) s_.fail("physical dimension " + std::to_string(dim) + " (expected 0..3)");
    const int64_t tag = s_.next_int("a physical tag");
    std::string_view rest = s_.next_line();
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
    if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"')
      s_.fail("physical name of (" + std::to_string(dim) + ", " + std::to_string(tag) + ") must be in double quotes");
    names_[{static_cast<int>(dim), tag}] = std::string(rest.substr(1, rest.size() - 2));
  }
  expect_end("PhysicalNames");
}

void GmshParser::parse_entities() {
  int64_t counts[4];
  for (int d = 0; d < 4; ++d) counts[d] = s_.next_count("an entity count");
  for (int d = 0; d < 4; ++d) {
    s_.check_fits(counts[d], 8, "entity");
    for (int64_t i = 0; i < counts[d]; ++i) {
      const int64_t tag = s_.next_int("an entity tag");
      for (int k = 0; k < (d == 0 ? 3 : 6); ++k) s_.next_double("an entity coordinate");
      const int64_t np = s_.next_count("the physical tag count");
      s_.check_fits(np, 2, "physical tag");
      std::vector<int64_t>& phys = entity_physicals_[{d, tag}];
      for (int64_t k = 0; k < np; ++k) phys.push_back(std::abs(s_.next_int("a physical tag")));
      if (d > 0) {
        const int64_t nb = s_.next_count("the bounding entity count");
        s_.check_fits(nb, 2, "bounding entity");
        for (int64_t k = 0; k < nb; ++k) s_.next_int("a bounding entity tag");
      }
    }
  }
  expect_end("Entities");
}

void GmshParser::parse_nodes_v2() {
  const int64_t n = s_.next_count("the node count");
  s_.check_fits(n, 8, "node");
  require_mesh_limit(n, "nodes", s_.file() + ":" + std::to_string(s_.line()));
  xyz_.resize(static_cast<size_t>(3 * n));
  node_of_tag_.reserve(static_cast<size_t>(n));
  for (int64_t i = 0; i < n; ++i) {
    const int64_t tag = s_.next_int("a node tag");
    if (tag < 1) s_.fail("node tag " + std::to_string(tag) + " (tags are >= 1)");
    if (!node_of_tag_.emplace(tag, i).second) s_.fail("node tag " + std::to_string(tag) + " appears twice");
    for (int k = 0; k < 3; ++k) {
      const double v = s_.next_double("a coordinate");
      if (!std::isfinite(v)) s_.fail("node " + std::to_string(tag) + " has a non-finite coordinate " + "xyz"[k]);
      xyz_[static_cast<size_t>(3 * i + k)] = v;
    }
  }
  expect_end("Nodes");
}

void GmshParser::parse_nodes_v4() {
  const int64_t blocks = s_.next_count("the node block count");
  const int64_t n = s_.next_count("the node count");
  s_.next_int("the minimum node tag");
  s_.next_int("the maximum node tag");
  s_.check_fits(n, 8, "node");
  require_mesh_limit(n, "nodes", s_.file() + ":" + std::to_string(s_.line()));
  s_.check_fits(blocks, 8, "node block");
  xyz_.reserve(static_cast<size_t>(3 * n));
  node_of_tag_.reserve(static_cast<size_t>(n));
  int64_t read = 0;
  for (int64_t b = 0; b < blocks; ++b) {
    const int64_t dim = s_.next_int("an entity dimension");
    if (dim < 0 || dim > 3) s_.fail("entity dimension " + std::to_string(dim) + " (expected 0..3)");
    s_.next_int("an entity tag");
    const int64_t parametric = s_.next_int("the parametric flag");
    if (parametric != 0 && parametric != 1) s_.fail("parametric flag " + std::to_string(parametric));
    const int64_t m = s_.next_count("the block's node count");
    if (m > n - read) s_.fail("node blocks hold more than the " + std::to_string(n) + " nodes declared");
    std::vector<int64_t> tags(static_cast<size_t>(m));
    for (int64_t i = 0; i < m; ++i) {
      tags[static_cast<size_t>(i)] = s_.next_int("a node tag");
      const int64_t tag = tags[static_cast<size_t>(i)];
      if (tag < 1) s_.fail("node tag " + std::to_string(tag) + " (tags are >= 1)");
      if (!node_of_tag_.emplace(tag, read + i).second) s_.fail("node tag " + std::to_string(tag) + " appears twice");
    }
    for (int64_t i = 0; i < m; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double v = s_.next_double("a coordinate");
        if (!std::isfinite(v))
          s_.fail("node " + std::to_string(tags[static_cast<size_t>(i)]) + " has a non-finite coordinate " + "xyz"[k]);
        xyz_.push_back(v);
      }
      for (int64_t k = 0; k < (parametric ? dim : 0); ++k) s_.next_double("a parametric coordinate");
    }
    read += m;
  }
  if (read != n) s_.fail("node blocks hold " + std::to_string(read) + " nodes, the header declares " + std::to_string(n));
  expect_end("Nodes");
}

void GmshParser::add_element(int64_t tag, int64_t type, const std::vector<int64_t>& nodes,
                             const std::vector<int64_t>& physicals, int dim, size_t at) {
  if (type == kHex) {
    hex_element_tag_.push_back(tag);
    hex_tags_.insert(hex_tags_.end(), nodes.begin(), nodes.end());
    hex_at_.push_back(at);
    hex_block_.push_back(physicals.empty() ? 0 : physicals.front());
    if (physicals.size() > 1) ++hexes_in_two_volumes_;
    return;
  }
  if (type == kQuad && !physicals.empty()) {
    quads_.push_back({{nodes[0], nodes[1], nodes[2], nodes[3]}, physicals, at});
    return;
  }
  if ((dim == 0 || dim == 1) && !physicals.empty()) {
    for (const int64_t p : physicals) node_sets_[p].insert(nodes.begin(), nodes.end());
    return;
  }
  ++skipped_[static_cast<int>(type)];
}

void GmshParser::parse_elements_v2() {
  const int64_t n = s_.next_count("the element count");
  s_.check_fits(n, 8, "element");
  std::vector<int64_t> nodes, physicals;
  for (int64_t i = 0; i < n; ++i) {
    const int64_t tag = s_.next_int("an element tag");
    const size_t at = s_.token_start();
    const int64_t type = s_.next_int("an element type");
    const int count = nodes_of_type(type);
    if (count == 0) s_.fail("unknown Gmsh element type " + std::to_string(type));
    const int64_t ntags = s_.next_count("the element tag count");
    if (ntags > 64) s_.fail("an element with " + std::to_string(ntags) + " tags");
    physicals.clear();
    for (int64_t k = 0; k < ntags; ++k) {
      const int64_t t = s_.next_int("an element tag");
      if (k == 0 && t != 0) physicals.push_back(std::abs(t));
    }
    nodes.resize(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) nodes[static_cast<size_t>(k)] = s_.next_int("a node tag");
    const int dim = type == kPoint ? 0 : type == kLine || type == 8 || type == 26 || type == 27 || type == 28 ? 1 : 2;
    add_element(tag, type, nodes, physicals, dim, at);
  }
  expect_end("Elements");
}

void GmshParser::parse_elements_v4() {
  const int64_t blocks = s_.next_count("the element block count");
  const int64_t n = s_.next_count("the element count");
  s_.next_int("the minimum element tag");
  s_.next_int("the maximum element tag");
  s_.check_fits(n, 4, "element");
  s_.check_fits(blocks, 8, "element block");
  std::vector<int64_t> nodes;
  int64_t read = 0;
  for (int64_t b = 0; b < blocks; ++b) {
    const int64_t dim = s_.next_int("an entity dimension");
    if (dim < 0 || dim > 3) s_.fail("entity dimension " + std::to_string(dim) + " (expected 0..3)");
    const int64_t entity = s_.next_int("an entity tag");
    const int64_t type = s_.next_int("an element type");
    const int count = nodes_of_type(type);
    if (count == 0) s_.fail("unknown Gmsh element type " + std::to_string(type));
    const int64_t m = s_.next_count("the block's element count");
    if (m > n - read) s_.fail("element blocks hold more than the " + std::to_string(n) + " elements declared");
    s_.check_fits(m, 2 * (count + 1), "element");
    const auto found = entity_physicals_.find({static_cast<int>(dim), entity});
    static const std::vector<int64_t> none;
    const std::vector<int64_t>& physicals = found == entity_physicals_.end() ? none : found->second;
    nodes.resize(static_cast<size_t>(count));
    for (int64_t i = 0; i < m; ++i) {
      const int64_t tag = s_.next_int("an element tag");
      const size_t at = s_.token_start();
      for (int k = 0; k < count; ++k) nodes[static_cast<size_t>(k)] = s_.next_int("a node tag");
      add_element(tag, type, nodes, physicals, static_cast<int>(dim), at);
    }
    read += m;
  }
  if (read != n) s_.fail("element blocks hold " + std::to_string(read) + " elements, the header declares " + std::to_string(n));
  expect_end("Elements");
}

int64_t GmshParser::node_index(int64_t tag, size_t at) {
  const auto it = node_of_tag_.find(tag);
  if (it == node_of_tag_.end()) s_.fail_at(at, "element uses node " + std::to_string(tag) + ", which $Nodes does not define");
  return it->second;
}

void GmshParser::build_sets() {
  const HexMesh& mesh = out_.mesh;
  std::map<int64_t, ElementBlock> blocks;
  for (size_t h = 0; h < hex_block_.size(); ++h)
    if (hex_block_[h] != 0) blocks[hex_block_[h]].hexes.push_back(static_cast<int64_t>(h));
  auto name_of = [&](int dim, int64_t tag) {
    const auto it = names_.find({dim, tag});
    return it == names_.end() ? std::string() : it->second;
  };
  for (auto& [tag, b] : blocks) {
    b.id = tag;
    b.name = name_of(3, tag);
    out_.sets.element_blocks.push_back(std::move(b));
  }
  if (hexes_in_two_volumes_ > 0)
    out_.notes.push_back(std::to_string(hexes_in_two_volumes_) +
                         " hexes are in several physical volumes; each joined the first (element blocks are disjoint)");
  std::map<int64_t, SideSet> sides;
  for (const TaggedQuad& q : quads_) {
    std::array<int64_t, 4> v{};
    for (int k = 0; k < 4; ++k) v[static_cast<size_t>(k)] = node_index(q.nodes[static_cast<size_t>(k)], q.at);
    const std::optional<HexFace> f = find_hex_face(mesh, v);
    if (!f) s_.fail_at(q.at, "a quadrangle in physical surface " + std::to_string(q.physicals.front()) +
                                 " is not a face of any hexahedron");
    for (const int64_t p : q.physicals) {
      SideSet& s = sides[p];
      if (std::find(s.sides.begin(), s.sides.end(), *f) == s.sides.end()) s.sides.push_back(*f);
    }
  }
  for (auto& [tag, s] : sides) {
    s.id = tag;
    s.name = name_of(2, tag);
    out_.sets.side_sets.push_back(std::move(s));
  }
  for (auto& [tag, tags] : node_sets_) {
    NodeSet s;
    s.id = tag;
    s.name = name_of(0, tag);
    if (s.name.empty()) s.name = name_of(1, tag);
    for (const int64_t t : tags) s.vertices.push_back(node_index(t, 0));
    std::sort(s.vertices.begin(), s.vertices.end());
    out_.sets.node_sets.push_back(std::move(s));
  }
}

ReadResult GmshParser::parse() {
  if (s_.at_end()) s_.fail("empty file");
  out_.format = MeshFormat::Gmsh;
  parse_format();
  while (!s_.at_end()) {
    const std::string_view t = s_.next_token("a section");
    if (t.empty() || t.front() != '$') s_.fail("expected a $Section, found " + quote_token(t));
    if (t == "$PhysicalNames") {
      parse_physical_names();
    } else if (t == "$Entities" && version_ == 4) {
      parse_entities();
    } else if (t == "$Nodes") {
      if (have_nodes_) s_.fail("a second $Nodes section");
      have_nodes_ = true;
      version_ == 2 ? parse_nodes_v2() : parse_nodes_v4();
    } else if (t == "$Elements") {
      if (have_elements_) s_.fail("a second $Elements section");
      have_elements_ = true;
      version_ == 2 ? parse_elements_v2() : parse_elements_v4();
    } else if (t == "$MeshFormat") {
      s_.fail("a second $MeshFormat");
    } else if (t.size() > 4 && t.substr(0, 4) == "$End") {
      s_.fail("unexpected " + quote_token(t));
    } else {
      skip_section(t);
    }
  }
  if (!have_nodes_) s_.fail_at(s_.text().size(), "no $Nodes section (truncated file?)");
  if (!have_elements_) s_.fail_at(s_.text().size(), "no $Elements section (truncated file?)");
  // Hexes in element tag order (4.1 files group elements by entity, not by tag).
  std::vector<size_t> order(hex_at_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return hex_element_tag_[a] < hex_element_tag_[b]; });
  std::vector<int64_t> hexes(hex_tags_.size());
  std::vector<int64_t> blocks(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    for (size_t k = 0; k < 8; ++k) hexes[8 * i + k] = node_index(hex_tags_[8 * order[i] + k], hex_at_[order[i]]);
    blocks[i] = hex_block_[order[i]];
  }
  hex_block_ = std::move(blocks);
  for (const auto& [type, count] : skipped_)
    out_.notes.push_back("skipped " + std::to_string(count) + " elements of type " + std::to_string(type) + " (" +
                         type_name(type) + ")");
  if (hexes.empty()) out_.notes.push_back("the file has no hexahedra: the mesh is empty");
  out_.mesh = HexMesh(std::move(xyz_), std::move(hexes));
  build_sets();
  return std::move(out_);
}

// --- writing

void write_quoted_names(AtomicFileWriter& w, const MeshSets& sets) {
  const size_t n = sets.node_sets.size() + sets.side_sets.size() + sets.element_blocks.size();
  if (n == 0) return;
  w.write("$PhysicalNames\n");
  w.write_int(static_cast<int64_t>(n));
  w.write('\n');
  auto one = [&](int dim, int64_t id, const std::string& name) {
    w.write_int(dim);
    w.write(' ');
    w.write_int(id);
    w.write(" \"");
    std::string clean = name.empty() ? (dim == 3 ? "block_" : dim == 2 ? "sideset_" : "nodeset_") + std::to_string(id) : name;
    std::replace(clean.begin(), clean.end(), '"', '\'');
    std::replace(clean.begin(), clean.end(), '\n', ' ');
    w.write(clean);
    w.write("\"\n");
  };
  for (const NodeSet& s : sets.node_sets) one(0, s.id, s.name);
  for (const SideSet& s : sets.side_sets) one(2, s.id, s.name);
  for (const ElementBlock& b : sets.element_blocks) one(3, b.id, b.name);
  w.write("$EndPhysicalNames\n");
}

void write_ids(AtomicFileWriter& w, const int64_t* ids, int n, int64_t shift) {
  for (int k = 0; k < n; ++k) {
    w.write(' ');
    w.write_int(ids[k] + shift);
  }
  w.write('\n');
}

void write_v2(AtomicFileWriter& w, const HexMesh& mesh, const MeshSets& sets) {
  w.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  write_quoted_names(w, sets);
  w.write("$Nodes\n");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    w.write_int(v + 1);
    const auto p = mesh.point(VertexId(v));
    for (const double c : p) {
      w.write(' ');
      w.write_double(c);
    }
    w.write('\n');
  }
  w.write("$EndNodes\n$Elements\n");
  int64_t count = mesh.num_hexes();
  for (const SideSet& s : sets.side_sets) count += static_cast<int64_t>(s.sides.size());
  for (const NodeSet& s : sets.node_sets) count += static_cast<int64_t>(s.vertices.size());
  w.write_int(count);
  w.write('\n');
  const std::vector<int64_t> block = hex_block_index(mesh, sets);
  int64_t tag = 1;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    const int64_t b = block[static_cast<size_t>(h)];
    const int64_t phys = b < 0 ? 0 : sets.element_blocks[static_cast<size_t>(b)].id;
    w.write_int(tag++);
    w.write(" 5 2 ");
    w.write_int(phys);
    w.write(' ');
    w.write_int(phys == 0 ? 1 : phys);
    write_ids(w, mesh.hexes().data() + 8 * h, 8, 1);
  }
  for (const SideSet& s : sets.side_sets) {
    for (const HexFace& f : s.sides) {
      const std::array<int64_t, 4> q = hex_face_vertices(mesh, f);
      w.write_int(tag++);
      w.write(" 3 2 ");
      w.write_int(s.id);
      w.write(' ');
      w.write_int(s.id);
      write_ids(w, q.data(), 4, 1);
    }
  }
  for (const NodeSet& s : sets.node_sets) {
    for (const int64_t v : s.vertices) {
      w.write_int(tag++);
      w.write(" 15 2 ");
      w.write_int(s.id);
      w.write(' ');
      w.write_int(s.id);
      write_ids(w, &v, 1, 1);
    }
  }
  w.write("$EndElements\n");
}

void write_box(AtomicFileWriter& w, const HexMesh& mesh, const std::vector<int64_t>& vertices) {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (size_t i = 0; i < vertices.size(); ++i) {
    const auto p = mesh.point(VertexId(vertices[i]));
    for (int k = 0; k < 3; ++k) {
      lo[k] = i == 0 ? p[static_cast<size_t>(k)] : std::min(lo[k], p[static_cast<size_t>(k)]);
      hi[k] = i == 0 ? p[static_cast<size_t>(k)] : std::max(hi[k], p[static_cast<size_t>(k)]);
    }
  }
  for (const double c : lo) {
    w.write(' ');
    w.write_double(c);
  }
  for (const double c : hi) {
    w.write(' ');
    w.write_double(c);
  }
}

void write_v4(AtomicFileWriter& w, const HexMesh& mesh, const MeshSets& sets) {
  w.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  write_quoted_names(w, sets);
  const std::vector<int64_t> block = hex_block_index(mesh, sets);
  std::vector<std::vector<int64_t>> volume_hexes(sets.element_blocks.size() + 1);
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    const int64_t b = block[static_cast<size_t>(h)];
    volume_hexes[b < 0 ? sets.element_blocks.size() : static_cast<size_t>(b)].push_back(h);
  }
  // Volume entities: one per block (tag = index + 1), then one for unblocked hexes; a mesh
  // without hexes still gets one so that the nodes have an entity.
  std::vector<size_t> volumes;
  for (size_t i = 0; i < volume_hexes.size(); ++i)
    if (!volume_hexes[i].empty() || (i == volume_hexes.size() - 1 && volumes.empty())) volumes.push_back(i);
  std::vector<int64_t> all(static_cast<size_t>(mesh.num_vertices()));
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) all[static_cast<size_t>(v)] = v;
  w.write("$Entities\n");
  w.write_int(static_cast<int64_t>(sets.node_sets.size()));
  w.write(" 0 ");
  w.write_int(static_cast<int64_t>(sets.side_sets.size()));
  w.write(' ');
  w.write_int(static_cast<int64_t>(volumes.size()));
  w.write('\n');
  for (size_t i = 0; i < sets.node_sets.size(); ++i) {
    const NodeSet& s = sets.node_sets[i];
    w.write_int(static_cast<int64_t>(i + 1));
    const std::array<double, 3> p = s.vertices.empty() ? std::array<double, 3>{0, 0, 0} : mesh.point(VertexId(s.vertices[0]));
    for (const double c : p) {
      w.write(' ');
      w.write_double(c);
    }
    w.write(" 1 ");
    w.write_int(s.id);
    w.write('\n');
  }
  for (size_t i = 0; i < sets.side_sets.size(); ++i) {
    const SideSet& s = sets.side_sets[i];
    std::vector<int64_t> verts;
    for (const HexFace& f : s.sides)
      for (const int64_t v : hex_face_vertices(mesh, f)) verts.push_back(v);
    w.write_int(static_cast<int64_t>(i + 1));
    write_box(w, mesh, verts);
    w.write(" 1 ");
    w.write_int(s.id);
    w.write(" 0\n");
  }
  for (const size_t i : volumes) {
    w.write_int(static_cast<int64_t>(i + 1));
    write_box(w, mesh, all);
    if (i < sets.element_blocks.size()) {
      w.write(" 1 ");
      w.write_int(sets.element_blocks[i].id);
    } else {
      w.write(" 0");
    }
    w.write(" 0\n");
  }
  w.write("$EndEntities\n$Nodes\n1 ");
  w.write_int(mesh.num_vertices());
  w.write(" 1 ");
  w.write_int(mesh.num_vertices());
  w.write("\n3 ");
  w.write_int(static_cast<int64_t>(volumes.front() + 1));
  w.write(" 0 ");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    w.write_int(v + 1);
    w.write('\n');
  }
  w.write_point_lines(mesh.coordinates(), "\n");
  w.write("$EndNodes\n$Elements\n");
  int64_t count = mesh.num_hexes(), nblocks = 0;
  for (const size_t i : volumes) nblocks += volume_hexes[i].empty() ? 0 : 1;
  for (const SideSet& s : sets.side_sets) {
    count += static_cast<int64_t>(s.sides.size());
    ++nblocks;
  }
  for (const NodeSet& s : sets.node_sets) {
    count += static_cast<int64_t>(s.vertices.size());
    ++nblocks;
  }
  w.write_int(nblocks);
  w.write(' ');
  w.write_int(count);
  w.write(" 1 ");
  w.write_int(count);
  w.write('\n');
  // Hexes keep their ids: element tag = hex id + 1, whatever volume they sit in.
  for (const size_t i : volumes) {
    if (volume_hexes[i].empty()) continue;
    w.write("3 ");
    w.write_int(static_cast<int64_t>(i + 1));
    w.write(" 5 ");
    w.write_int(static_cast<int64_t>(volume_hexes[i].size()));
    w.write('\n');
    for (const int64_t h : volume_hexes[i]) {
      w.write_int(h + 1);
      write_ids(w, mesh.hexes().data() + 8 * h, 8, 1);
    }
  }
  int64_t tag = mesh.num_hexes() + 1;
  for (size_t i = 0; i < sets.side_sets.size(); ++i) {
    w.write("2 ");
    w.write_int(static_cast<int64_t>(i + 1));
    w.write(" 3 ");
    w.write_int(static_cast<int64_t>(sets.side_sets[i].sides.size()));
    w.write('\n');
    for (const HexFace& f : sets.side_sets[i].sides) {
      const std::array<int64_t, 4> q = hex_face_vertices(mesh, f);
      w.write_int(tag++);
      write_ids(w, q.data(), 4, 1);
    }
  }
  for (size_t i = 0; i < sets.node_sets.size(); ++i) {
    w.write("0 ");
    w.write_int(static_cast<int64_t>(i + 1));
    w.write(" 15 ");
    w.write_int(static_cast<int64_t>(sets.node_sets[i].vertices.size()));
    w.write('\n');
    for (const int64_t v : sets.node_sets[i].vertices) {
      w.write_int(tag++);
      write_ids(w, &v, 1, 1);
    }
  }
  w.write("$EndElements\n");
}

}  // namespace

ReadResult read_gmsh(const std::string& file, std::string_view bytes) { return GmshParser(file, bytes).parse(); }

void write_gmsh(const std::string& path, const HexMesh& mesh, const MeshSets& sets, int version) {
  if (version != 2 && version != 4)
    throw Error(ErrorCode::InvalidArgument, path + ": Gmsh version " + std::to_string(version) + " (2 or 4)");
  AtomicFileWriter w(path);
  if (version == 2)
    write_v2(w, mesh, sets);
  else
    write_v4(w, mesh, sets);
  w.commit();
}

}  // namespace hxs

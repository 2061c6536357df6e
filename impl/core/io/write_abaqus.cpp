// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_abaqus.hpp"

#include <set>

#include "core/io/atomic_file_writer.hpp"

namespace hxs {
namespace {

std::string abaqus_name(const std::string& name, const std::string& fallback, std::set<std::string>& used) {
  std::string out;
  for (const char c : name.empty() ? fallback : name) {
    if ((c >= 'a' && c <= 'z')) out += static_cast<char>(c - 'a' + 'A');
    else if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_') out += c;
    else out += '_';
  }
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) out = "S" + out;
  std::string unique = out;
  for (int k = 2; !used.insert(unique).second; ++k) unique = out + "_" + std::to_string(k);
  return unique;
}

// Ids 16 to a line, comma separated (the data line limit of the keyword format).
void write_id_lines(AtomicFileWriter& w, const std::vector<int64_t>& ids) {
  for (size_t i = 0; i < ids.size(); ++i) {
    w.write_int(ids[i] + 1);
    w.write((i + 1) % 16 == 0 || i + 1 == ids.size() ? "\n" : ", ");
  }
}

}  // namespace

int abaqus_face_label(int face) {
  static constexpr int labels[6] = {6, 4, 3, 5, 1, 2};
  return labels[face];
}

void write_abaqus(const std::string& path, const HexMesh& mesh, const MeshSets& sets) {
  AtomicFileWriter w(path);
  w.write("*HEADING\nhexstruct hex mesh\n*NODE\n");
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    w.write_int(v + 1);
    for (const double c : mesh.point(VertexId(v))) {
      w.write(", ");
      w.write_double(c);
    }
    w.write('\n');
  }
  std::set<std::string> used;
  const std::vector<int64_t> block = hex_block_index(mesh, sets);
  auto write_elements = [&](const std::vector<int64_t>& hexes, const std::string& elset) {
    if (hexes.empty()) return;
    w.write("*ELEMENT, TYPE=C3D8, ELSET=");
    w.write(elset);
    w.write('\n');
    for (const int64_t h : hexes) {
      w.write_int(h + 1);
      for (int k = 0; k < 8; ++k) {
        w.write(", ");
        w.write_int(mesh.hexes()[static_cast<size_t>(8 * h + k)] + 1);
      }
      w.write('\n');
    }
  };
  for (const ElementBlock& b : sets.element_blocks)
    write_elements(b.hexes, abaqus_name(b.name, "BLOCK_" + std::to_string(b.id), used));
  std::vector<int64_t> rest;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)
    if (block[static_cast<size_t>(h)] < 0) rest.push_back(h);
  write_elements(rest, abaqus_name("HEXES", "HEXES", used));
  for (const NodeSet& s : sets.node_sets) {
    w.write("*NSET, NSET=");
    w.write(abaqus_name(s.name, "NODESET_" + std::to_string(s.id), used));
    w.write('\n');
    write_id_lines(w, s.vertices);
  }
  for (const SideSet& s : sets.side_sets) {
    const std::string name = abaqus_name(s.name, "SIDESET_" + std::to_string(s.id), used);
    std::vector<std::string> elsets;
    for (int label = 1; label <= 6; ++label) {
      std::vector<int64_t> hexes;
      for (const HexFace& f : s.sides)
        if (abaqus_face_label(f.face) == label) hexes.push_back(f.hex);
      if (hexes.empty()) continue;
      elsets.push_back(name + "_S" + std::to_string(label));
      used.insert(elsets.back());
      w.write("*ELSET, ELSET=");
      w.write(elsets.back());
      w.write('\n');
      write_id_lines(w, hexes);
    }
    w.write("*SURFACE, TYPE=ELEMENT, NAME=");
    w.write(name);
    w.write('\n');
    for (const std::string& e : elsets) {
      w.write(e);
      w.write(", S");
      w.write(e.substr(e.size() - 1));
      w.write('\n');
    }
  }
  w.commit();
}

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/exodus_mesh_io.hpp"

#include <exodusII.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/check_netcdf_classic_header.hpp"
#include "core/io/atomic_file_writer.hpp"

namespace hxs {
namespace {

// Closes the file on every path out.
class ExodusFile {
 public:
  explicit ExodusFile(int id) : id_(id) {}
  ExodusFile(const ExodusFile&) = delete;
  ExodusFile& operator=(const ExodusFile&) = delete;
  ~ExodusFile() {
    if (id_ >= 0) ex_close(id_);
  }
  int id() const { return id_; }
  /// Closes now and reports failure (the last write happens here).
  bool close() {
    const int r = ex_close(id_);
    id_ = -1;
    return r >= 0;
  }

 private:
  int id_;
};

std::string last_exodus_error() {
  const char* msg = nullptr;
  const char* func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  std::string out;
  if (func && *func) out += func;
  if (msg && *msg) out += (out.empty() ? "" : ": ") + std::string(msg);
  return out.empty() ? "error " + std::to_string(code) : out;
}

bool is_hex_type(const char* type) {
  std::string t;
  for (const char* p = type; *p; ++p) t += static_cast<char>(*p >= 'a' && *p <= 'z' ? *p - 'a' + 'A' : *p);
  return t == "HEX" || t == "HEX8" || t == "HEXAHEDRON";
}

// Names of `count` entities of one kind; "" where none was written.
std::vector<std::string> read_names(int exoid, ex_entity_type kind, int64_t count) {
  std::vector<std::string> out(static_cast<size_t>(count));
  if (count == 0) return out;
  const int64_t len = std::max<int64_t>(ex_inquire_int(exoid, EX_INQ_DB_MAX_USED_NAME_LENGTH), 32);
  ex_set_max_name_length(exoid, static_cast<int>(len));
  std::vector<std::vector<char>> buffers(static_cast<size_t>(count), std::vector<char>(static_cast<size_t>(len) + 1, '\0'));
  std::vector<char*> ptrs;
  for (auto& b : buffers) ptrs.push_back(b.data());
  if (ex_get_names(exoid, kind, ptrs.data()) < 0) return out;
  for (size_t i = 0; i < out.size(); ++i) out[i] = std::string(buffers[i].data());
  return out;
}

}  // namespace

int exodus_side_of_face(int face) {
  static constexpr int sides[6] = {4, 2, 1, 3, 5, 6};
  return sides[face];
}

int face_of_exodus_side(int side) {
  static constexpr int faces[6] = {2, 1, 3, 0, 4, 5};
  return side >= 1 && side <= 6 ? faces[side - 1] : -1;
}

ReadResult read_exodus(const std::string& file, std::string_view bytes) {
  auto fail = [&](const std::string& problem) -> void {
    throw Error(ErrorCode::Format, file + ": Exodus: " + problem);
  };
  if (bytes.size() < 4) fail("not an Exodus II file (too short)");
  const bool classic = bytes.substr(0, 3) == "CDF";
  // libnetcdf trusts the header's sizes: check them first (fuzzing found hangs otherwise).
  if (classic) check_netcdf_classic_header(file, bytes);
  // Classic NetCDF stores every value in the file; NetCDF-4 (HDF5) may compress, so allow a
  // generous ratio there. Either way a lying header cannot make us allocate without bound.
  const double budget = static_cast<double>(bytes.size()) * (classic ? 1.0 : 1000.0) + 4096.0;
  int cpu_ws = 8, io_ws = 0;
  float version = 0;
  const int exoid = ex_open(file.c_str(), EX_READ | EX_ALL_INT64_API, &cpu_ws, &io_ws, &version);
  if (exoid < 0) fail("cannot open as Exodus II (" + last_exodus_error() + ")");
  ExodusFile f(exoid);
  char title[MAX_LINE_LENGTH + 1] = {0};
  int64_t dim = 0, num_nodes = 0, num_elem = 0, num_blocks = 0, num_node_sets = 0, num_side_sets = 0;
  if (ex_get_init(exoid, title, &dim, &num_nodes, &num_elem, &num_blocks, &num_node_sets, &num_side_sets) < 0)
    fail("cannot read the header (" + last_exodus_error() + ")");
  if (dim < 1 || dim > 3) fail("dimension " + std::to_string(dim));
  if (num_nodes < 0 || num_elem < 0 || num_blocks < 0 || num_node_sets < 0 || num_side_sets < 0)
    fail("negative counts in the header");
  require_mesh_limit(num_nodes, "nodes", file);
  const double value_bytes = classic ? 4.0 : 1.0;
  if (value_bytes * static_cast<double>(num_nodes) * static_cast<double>(dim) > budget ||
      value_bytes * static_cast<double>(num_elem) > budget)
    fail("the header declares " + std::to_string(num_nodes) + " nodes and " + std::to_string(num_elem) +
         " elements, more than a file of " + std::to_string(bytes.size()) + " bytes can hold");

  ReadResult out;
  out.format = MeshFormat::Exodus;
  std::vector<double> x(static_cast<size_t>(num_nodes)), y(x.size()), z(x.size(), 0.0);
  if (num_nodes > 0 && ex_get_coord(exoid, x.data(), dim > 1 ? y.data() : nullptr, dim > 2 ? z.data() : nullptr) < 0)
    fail("cannot read the coordinates (" + last_exodus_error() + ")");
  std::vector<double> xyz(3 * x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = dim > 1 ? y[i] : 0.0;
    xyz[3 * i + 2] = z[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(xyz[3 * i + static_cast<size_t>(k)]))
        fail("node " + std::to_string(i + 1) + " has a non-finite coordinate " + "xyz"[k]);
  }

  std::vector<int64_t> block_ids(static_cast<size_t>(num_blocks));
  if (num_blocks > 0 && ex_get_ids(exoid, EX_ELEM_BLOCK, block_ids.data()) < 0)
    fail("cannot read the element block ids (" + last_exodus_error() + ")");
  const std::vector<std::string> block_names = read_names(exoid, EX_ELEM_BLOCK, num_blocks);
  std::vector<int64_t> hex_of_element(static_cast<size_t>(num_elem), -1);  // file element → hex
  std::vector<int64_t> hexes;
  std::vector<int64_t> hex_blocks;  // indices into block_ids of the hex blocks read
  std::vector<int64_t> block_first_hex;
  int64_t element = 0;
  for (int64_t b = 0; b < num_blocks; ++b) {
    char type[MAX_STR_LENGTH + 1] = {0};
    int64_t n = 0, per = 0, edges = 0, faces = 0, attrs = 0;
    if (ex_get_block(exoid, EX_ELEM_BLOCK, block_ids[static_cast<size_t>(b)], type, &n, &per, &edges, &faces, &attrs) < 0)
      fail("cannot read element block " + std::to_string(block_ids[static_cast<size_t>(b)]) + " (" + last_exodus_error() + ")");
    if (n < 0 || per < 0 || n > num_elem - element)
      fail("element block " + std::to_string(block_ids[static_cast<size_t>(b)]) + " declares " + std::to_string(n) +
           " elements; the header declares " + std::to_string(num_elem) + " in all");
    if (!is_hex_type(type) || per != 8) {
      out.notes.push_back("skipped element block " + std::to_string(block_ids[static_cast<size_t>(b)]) + " (" +
                          std::to_string(n) + " elements of type " + type + ")");
      element += n;
      continue;
    }
    if (value_bytes * 8.0 * static_cast<double>(n) > budget) fail("element block larger than the file");
    std::vector<int64_t> conn(static_cast<size_t>(8 * n));
    if (n > 0 && ex_get_conn(exoid, EX_ELEM_BLOCK, block_ids[static_cast<size_t>(b)], conn.data(), nullptr, nullptr) < 0)
      fail("cannot read the connectivity of block " + std::to_string(block_ids[static_cast<size_t>(b)]) + " (" +
           last_exodus_error() + ")");
    const int64_t first = static_cast<int64_t>(hexes.size() / 8);
    for (size_t i = 0; i < conn.size(); ++i) {
      if (conn[i] < 1 || conn[i] > num_nodes)
        fail("element " + std::to_string(element + static_cast<int64_t>(i / 8) + 1) + " of block " +
             std::to_string(block_ids[static_cast<size_t>(b)]) + " uses node " + std::to_string(conn[i]) + " of " +
             std::to_string(num_nodes));
      hexes.push_back(conn[i] - 1);
    }
    for (int64_t i = 0; i < n; ++i) hex_of_element[static_cast<size_t>(element + i)] = first + i;
    hex_blocks.push_back(b);
    block_first_hex.push_back(first);
    element += n;
  }
  const int64_t nh = static_cast<int64_t>(hexes.size() / 8);

  // The element number map restores the writer's hex order when it permutes 1..#hexes.
  std::vector<int64_t> order(static_cast<size_t>(nh));  // file hex → final hex
  for (int64_t h = 0; h < nh; ++h) order[static_cast<size_t>(h)] = h;
  if (nh == num_elem && nh > 0) {
    std::vector<int64_t> map(static_cast<size_t>(num_elem));
    if (ex_get_elem_num_map(exoid, map.data()) >= 0) {
      std::vector<char> seen(static_cast<size_t>(nh), 0);
      bool permutation = true;
      for (const int64_t m : map) {
        if (m < 1 || m > nh || seen[static_cast<size_t>(m - 1)]) {
          permutation = false;
          break;
        }
        seen[static_cast<size_t>(m - 1)] = 1;
      }
      if (permutation)
        for (int64_t e = 0; e < num_elem; ++e) order[static_cast<size_t>(hex_of_element[static_cast<size_t>(e)])] = map[static_cast<size_t>(e)] - 1;
    }
  }
  std::vector<int64_t> sorted(hexes.size());
  for (int64_t h = 0; h < nh; ++h)
    std::copy_n(hexes.begin() + 8 * h, 8, sorted.begin() + 8 * order[static_cast<size_t>(h)]);
  for (int64_t& h : hex_of_element)
    if (h >= 0) h = order[static_cast<size_t>(h)];

  for (size_t i = 0; i < hex_blocks.size(); ++i) {
    ElementBlock block;
    const size_t b = static_cast<size_t>(hex_blocks[i]);
    block.id = block_ids[b];
    block.name = block_names[b];
    const int64_t end = i + 1 < block_first_hex.size() ? block_first_hex[i + 1] : nh;
    for (int64_t h = block_first_hex[i]; h < end; ++h) block.hexes.push_back(order[static_cast<size_t>(h)]);
    std::sort(block.hexes.begin(), block.hexes.end());
    if (block.id < 1) {
      out.notes.push_back("element block id " + std::to_string(block.id) + " is not >= 1: its hexes are unblocked");
      continue;
    }
    out.sets.element_blocks.push_back(std::move(block));
  }

  // Node sets.
  std::vector<int64_t> ids(static_cast<size_t>(std::max(num_node_sets, num_side_sets)));
  if (num_node_sets > 0 && ex_get_ids(exoid, EX_NODE_SET, ids.data()) < 0)
    fail("cannot read the node set ids (" + last_exodus_error() + ")");
  const std::vector<std::string> node_set_names = read_names(exoid, EX_NODE_SET, num_node_sets);
  for (int64_t i = 0; i < num_node_sets; ++i) {
    NodeSet s;
    s.id = ids[static_cast<size_t>(i)];
    s.name = node_set_names[static_cast<size_t>(i)];
    int64_t n = 0, df = 0;
    if (ex_get_set_param(exoid, EX_NODE_SET, s.id, &n, &df) < 0 || n < 0)
      fail("cannot read node set " + std::to_string(s.id) + " (" + last_exodus_error() + ")");
    if (value_bytes * static_cast<double>(n) > budget) fail("node set " + std::to_string(s.id) + " larger than the file");
    s.vertices.resize(static_cast<size_t>(n));
    if (n > 0 && ex_get_set(exoid, EX_NODE_SET, s.id, s.vertices.data(), nullptr) < 0)
      fail("cannot read node set " + std::to_string(s.id) + " (" + last_exodus_error() + ")");
    for (int64_t& v : s.vertices) {
      if (v < 1 || v > num_nodes)
        fail("node set " + std::to_string(s.id) + " holds node " + std::to_string(v) + " of " + std::to_string(num_nodes));
      --v;
    }
    std::sort(s.vertices.begin(), s.vertices.end());
    s.vertices.erase(std::unique(s.vertices.begin(), s.vertices.end()), s.vertices.end());
    if (s.id >= 1) out.sets.node_sets.push_back(std::move(s));
  }
  // Side sets.
  if (num_side_sets > 0 && ex_get_ids(exoid, EX_SIDE_SET, ids.data()) < 0)
    fail("cannot read the side set ids (" + last_exodus_error() + ")");
  const std::vector<std::string> side_set_names = read_names(exoid, EX_SIDE_SET, num_side_sets);
  for (int64_t i = 0; i < num_side_sets; ++i) {
    SideSet s;
    s.id = ids[static_cast<size_t>(i)];
    s.name = side_set_names[static_cast<size_t>(i)];
    int64_t n = 0, df = 0;
    if (ex_get_set_param(exoid, EX_SIDE_SET, s.id, &n, &df) < 0 || n < 0)
      fail("cannot read side set " + std::to_string(s.id) + " (" + last_exodus_error() + ")");
    if (value_bytes * 2.0 * static_cast<double>(n) > budget) fail("side set " + std::to_string(s.id) + " larger than the file");
    std::vector<int64_t> elems(static_cast<size_t>(n)), sides(static_cast<size_t>(n));
    if (n > 0 && ex_get_set(exoid, EX_SIDE_SET, s.id, elems.data(), sides.data()) < 0)
      fail("cannot read side set " + std::to_string(s.id) + " (" + last_exodus_error() + ")");
    int64_t dropped = 0;
    for (int64_t k = 0; k < n; ++k) {
      const int64_t e = elems[static_cast<size_t>(k)];
      if (e < 1 || e > num_elem)
        fail("side set " + std::to_string(s.id) + " names element " + std::to_string(e) + " of " + std::to_string(num_elem));
      const int face = face_of_exodus_side(static_cast<int>(sides[static_cast<size_t>(k)]));
      if (face < 0)
        fail("side set " + std::to_string(s.id) + " names side " + std::to_string(sides[static_cast<size_t>(k)]) +
             " of a hexahedron (1..6)");
      const int64_t h = hex_of_element[static_cast<size_t>(e - 1)];
      if (h < 0) {
        ++dropped;
        continue;
      }
      const HexFace side{h, face};
      if (std::find(s.sides.begin(), s.sides.end(), side) == s.sides.end()) s.sides.push_back(side);
    }
    if (dropped > 0)
      out.notes.push_back("side set " + std::to_string(s.id) + ": dropped " + std::to_string(dropped) +
                          " sides of elements that are not hexahedra");
    if (s.id >= 1) out.sets.side_sets.push_back(std::move(s));
  }

  // Variables of the last time step.
  const int64_t steps = ex_inquire_int(exoid, EX_INQ_TIME);
  if (steps > 0) {
    int num_vars = 0;
    if (ex_get_variable_param(exoid, EX_ELEM_BLOCK, &num_vars) >= 0 && num_vars > 0 && num_vars < 100000 && nh > 0) {
      std::vector<int> truth(static_cast<size_t>(num_blocks * num_vars), 1);
      ex_get_truth_table(exoid, EX_ELEM_BLOCK, static_cast<int>(num_blocks), num_vars, truth.data());
      const std::vector<std::string> names = [&] {
        std::vector<std::string> n(static_cast<size_t>(num_vars));
        for (int v = 0; v < num_vars; ++v) {
          char name[256] = {0};
          ex_get_variable_name(exoid, EX_ELEM_BLOCK, v + 1, name);
          n[static_cast<size_t>(v)] = name;
        }
        return n;
      }();
      for (int v = 0; v < num_vars; ++v) {
        bool everywhere = true;
        for (const int64_t b : hex_blocks) everywhere = everywhere && truth[static_cast<size_t>(b * num_vars + v)] != 0;
        if (!everywhere) {
          out.notes.push_back("element variable '" + names[static_cast<size_t>(v)] + "' is not defined on every hex block: skipped");
          continue;
        }
        DataArray a;
        a.name = names[static_cast<size_t>(v)].empty() ? "element_variable_" + std::to_string(v + 1) : names[static_cast<size_t>(v)];
        a.on_cells = true;
        a.values.assign(static_cast<size_t>(nh), 0.0);
        for (size_t i = 0; i < hex_blocks.size(); ++i) {
          const int64_t first = block_first_hex[i];
          const int64_t end = i + 1 < block_first_hex.size() ? block_first_hex[i + 1] : nh;
          std::vector<double> vals(static_cast<size_t>(end - first));
          if (!vals.empty() && ex_get_var(exoid, static_cast<int>(steps), EX_ELEM_BLOCK, v + 1,
                                          block_ids[static_cast<size_t>(hex_blocks[i])], end - first, vals.data()) < 0)
            fail("cannot read element variable '" + a.name + "' (" + last_exodus_error() + ")");
          for (int64_t h = first; h < end; ++h) a.values[static_cast<size_t>(order[static_cast<size_t>(h)])] = vals[static_cast<size_t>(h - first)];
        }
        out.arrays.push_back(std::move(a));
      }
    }
    int num_nodal = 0;
    if (ex_get_variable_param(exoid, EX_NODAL, &num_nodal) >= 0 && num_nodal > 0 && num_nodal < 100000) {
      for (int v = 0; v < num_nodal; ++v) {
        char name[256] = {0};
        ex_get_variable_name(exoid, EX_NODAL, v + 1, name);
        DataArray a;
        a.name = *name ? name : "nodal_variable_" + std::to_string(v + 1);
        a.on_cells = false;
        a.values.resize(static_cast<size_t>(num_nodes));
        if (num_nodes > 0 && ex_get_var(exoid, static_cast<int>(steps), EX_NODAL, v + 1, 1, num_nodes, a.values.data()) < 0)
          fail("cannot read nodal variable '" + a.name + "' (" + last_exodus_error() + ")");
        out.arrays.push_back(std::move(a));
      }
    }
  }
  if (nh == 0) out.notes.push_back("the file has no hexahedra: the mesh is empty");
  out.mesh = HexMesh(std::move(xyz), std::move(sorted));
  return out;
}

void write_exodus(const std::string& path, const HexMesh& mesh, const MeshSets& sets,
                  const std::vector<DataArray>& arrays) {
  AtomicFileWriter temp(path);  // reserves a unique name beside the target; the library writes it
  auto fail = [&](const std::string& what) -> void {
    throw Error(ErrorCode::Io, path + ": Exodus: cannot " + what + " (" + last_exodus_error() + ")");
  };
  const int64_t nv = mesh.num_vertices(), nh = mesh.num_hexes();
  const std::vector<int64_t> block_of = hex_block_index(mesh, sets);
  struct Block {
    int64_t id;
    std::string name;
    std::vector<int64_t> hexes;
  };
  std::vector<Block> blocks;
  int64_t max_id = 0;
  for (const ElementBlock& b : sets.element_blocks) {
    blocks.push_back({b.id, b.name, b.hexes});
    std::sort(blocks.back().hexes.begin(), blocks.back().hexes.end());
    max_id = std::max(max_id, b.id);
  }
  std::vector<int64_t> rest;
  for (int64_t h = 0; h < nh; ++h)
    if (block_of[static_cast<size_t>(h)] < 0) rest.push_back(h);
  if (!rest.empty() || blocks.empty()) blocks.push_back({max_id + 1, "unblocked", rest});
  blocks.erase(std::remove_if(blocks.begin(), blocks.end(), [&](const Block& b) { return b.hexes.empty() && nh > 0; }),
               blocks.end());
  // File element number (1-based, block by block) of every hex.
  std::vector<int64_t> element_of(static_cast<size_t>(nh));
  std::vector<int64_t> number_map;
  for (const Block& b : blocks)
    for (const int64_t h : b.hexes) {
      number_map.push_back(h + 1);
      element_of[static_cast<size_t>(h)] = static_cast<int64_t>(number_map.size());
    }

  int cpu_ws = 8, io_ws = 8;
  const int exoid = ex_create(temp.temporary_path().c_str(), EX_CLOBBER | EX_ALL_INT64_API, &cpu_ws, &io_ws);
  if (exoid < 0) fail("create " + temp.temporary_path());
  ExodusFile f(exoid);
  ex_set_max_name_length(exoid, 80);
  if (ex_put_init(exoid, "hexstruct hex mesh", 3, nv, nh, static_cast<int64_t>(blocks.size()),
                  static_cast<int64_t>(sets.node_sets.size()), static_cast<int64_t>(sets.side_sets.size())) < 0)
    fail("write the header");
  std::vector<double> x(static_cast<size_t>(nv)), y(x.size()), z(x.size());
  for (int64_t v = 0; v < nv; ++v) {
    const auto p = mesh.point(VertexId(v));
    x[static_cast<size_t>(v)] = p[0];
    y[static_cast<size_t>(v)] = p[1];
    z[static_cast<size_t>(v)] = p[2];
  }
  if (nv > 0 && ex_put_coord(exoid, x.data(), y.data(), z.data()) < 0) fail("write the coordinates");
  char cx[] = "x", cy[] = "y", cz[] = "z";
  char* coord_names[] = {cx, cy, cz};
  ex_put_coord_names(exoid, coord_names);
  for (const Block& b : blocks) {
    if (ex_put_block(exoid, EX_ELEM_BLOCK, b.id, "HEX8", static_cast<int64_t>(b.hexes.size()), 8, 0, 0, 0) < 0)
      fail("write element block " + std::to_string(b.id));
    std::vector<int64_t> conn;
    conn.reserve(8 * b.hexes.size());
    for (const int64_t h : b.hexes)
      for (int k = 0; k < 8; ++k) conn.push_back(mesh.hexes()[static_cast<size_t>(8 * h + k)] + 1);
    if (!conn.empty() && ex_put_conn(exoid, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr) < 0)
      fail("write the connectivity of block " + std::to_string(b.id));
    if (!b.name.empty() && ex_put_name(exoid, EX_ELEM_BLOCK, b.id, b.name.c_str()) < 0)
      fail("write the name of block " + std::to_string(b.id));
  }
  if (nh > 0 && ex_put_elem_num_map(exoid, number_map.data()) < 0) fail("write the element number map");
  for (const NodeSet& s : sets.node_sets) {
    if (ex_put_set_param(exoid, EX_NODE_SET, s.id, static_cast<int64_t>(s.vertices.size()), 0) < 0)
      fail("write node set " + std::to_string(s.id));
    std::vector<int64_t> ids;
    for (const int64_t v : s.vertices) ids.push_back(v + 1);
    if (!ids.empty() && ex_put_set(exoid, EX_NODE_SET, s.id, ids.data(), nullptr) < 0)
      fail("write node set " + std::to_string(s.id));
    if (!s.name.empty()) ex_put_name(exoid, EX_NODE_SET, s.id, s.name.c_str());
  }
  for (const SideSet& s : sets.side_sets) {
    if (ex_put_set_param(exoid, EX_SIDE_SET, s.id, static_cast<int64_t>(s.sides.size()), 0) < 0)
      fail("write side set " + std::to_string(s.id));
    std::vector<int64_t> elems, sides;
    for (const HexFace& side : s.sides) {
      elems.push_back(element_of[static_cast<size_t>(side.hex)]);
      sides.push_back(exodus_side_of_face(side.face));
    }
    if (!elems.empty() && ex_put_set(exoid, EX_SIDE_SET, s.id, elems.data(), sides.data()) < 0)
      fail("write side set " + std::to_string(s.id));
    if (!s.name.empty()) ex_put_name(exoid, EX_SIDE_SET, s.id, s.name.c_str());
  }
  // Variables: one per component.
  struct Variable {
    std::string name;
    const DataArray* array;
    int component;
  };
  std::vector<Variable> element_vars, nodal_vars;
  for (const DataArray& a : arrays)
    for (int c = 0; c < a.components; ++c)
      (a.on_cells ? element_vars : nodal_vars)
          .push_back({a.components == 1 ? a.name : a.name + "_" + std::to_string(c), &a, c});
  if (!element_vars.empty() || !nodal_vars.empty()) {
    const double time = 0.0;
    if (ex_put_time(exoid, 1, &time) < 0) fail("write the time step");
  }
  auto put_names = [&](ex_entity_type kind, const std::vector<Variable>& vars) {
    if (vars.empty()) return;
    if (ex_put_variable_param(exoid, kind, static_cast<int>(vars.size())) < 0) fail("declare the variables");
    for (size_t i = 0; i < vars.size(); ++i)
      if (ex_put_variable_name(exoid, kind, static_cast<int>(i + 1), vars[i].name.c_str()) < 0)
        fail("name variable " + vars[i].name);
  };
  put_names(EX_ELEM_BLOCK, element_vars);
  put_names(EX_NODAL, nodal_vars);
  for (size_t i = 0; i < element_vars.size(); ++i) {
    const Variable& v = element_vars[i];
    for (const Block& b : blocks) {
      std::vector<double> vals;
      for (const int64_t h : b.hexes)
        vals.push_back(v.array->values[static_cast<size_t>(h * v.array->components + v.component)]);
      if (!vals.empty() && ex_put_var(exoid, 1, EX_ELEM_BLOCK, static_cast<int>(i + 1), b.id,
                                      static_cast<int64_t>(vals.size()), vals.data()) < 0)
        fail("write element variable " + v.name);
    }
  }
  for (size_t i = 0; i < nodal_vars.size(); ++i) {
    const Variable& v = nodal_vars[i];
    std::vector<double> vals(static_cast<size_t>(nv));
    for (int64_t p = 0; p < nv; ++p) vals[static_cast<size_t>(p)] = v.array->values[static_cast<size_t>(p * v.array->components + v.component)];
    if (nv > 0 && ex_put_var(exoid, 1, EX_NODAL, static_cast<int>(i + 1), 1, nv, vals.data()) < 0)
      fail("write nodal variable " + v.name);
  }
  if (!f.close()) fail("close the file");
  temp.commit_written_file();
}

}  // namespace hxs

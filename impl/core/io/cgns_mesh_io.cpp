// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/cgns_mesh_io.hpp"

#include <cgnslib.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/cgns_hdf5_session.hpp"

namespace hxs {
namespace {

class CgnsFile {
 public:
  explicit CgnsFile(int fn) : fn_(fn) {}
  CgnsFile(const CgnsFile&) = delete;
  CgnsFile& operator=(const CgnsFile&) = delete;
  ~CgnsFile() {
    if (fn_ >= 0) cg_close(fn_);
  }
  bool close() {
    const int r = cg_close(fn_);
    fn_ = -1;
    return r == CG_OK;
  }

 private:
  int fn_;
};

std::string cgns_error() {
  const char* e = cg_get_error();
  return e && *e ? e : "unknown error";
}

std::string section_name(const std::string& name, const std::string& fallback) {
  std::string out = name.empty() ? fallback : name;
  if (out.size() > 32) out.resize(32);  // CGNS names hold 32 characters
  for (char& c : out)
    if (c == '/') c = '_';
  return out;
}

}  // namespace

void write_cgns(const std::string& path, const HexMesh& mesh, const MeshSets& sets) {
  auto fail = [&](const std::string& what) -> void {
    throw Error(ErrorCode::Io, path + ": CGNS: cannot " + what + " (" + cgns_error() + ")");
  };
  const int64_t nv = mesh.num_vertices(), nh = mesh.num_hexes();
  int64_t faces = 0;
  for (const SideSet& s : sets.side_sets) faces += static_cast<int64_t>(s.sides.size());
  if (nv > std::numeric_limits<cgsize_t>::max() || nh + faces > std::numeric_limits<cgsize_t>::max())
    throw Error(ErrorCode::Unsupported, path + ": this CGNS library stores sizes in 32 bits; the mesh is too large");
  AtomicFileWriter temp(path);
  CgnsHdf5Session hdf5;
  if (cg_set_file_type(CG_FILE_HDF5) != CG_OK) fail("select HDF5 files");
  int fn = -1;
  if (cg_open(temp.temporary_path().c_str(), CG_MODE_WRITE, &fn) != CG_OK) {
    hdf5.close_files_left_open(temp.temporary_path());
    fail("create " + temp.temporary_path());
  }
  CgnsFile file(fn);
  int B = 0, Z = 0, C = 0, S = 0, BC = 0;
  if (cg_base_write(fn, "hexstruct", 3, 3, &B) != CG_OK) fail("write the base");
  cgsize_t size[3] = {static_cast<cgsize_t>(nv), static_cast<cgsize_t>(nh), 0};
  if (cg_zone_write(fn, B, "hexes", size, CGNS_ENUMV(Unstructured), &Z) != CG_OK) fail("write the zone");
  std::vector<double> c(static_cast<size_t>(nv));
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  for (int k = 0; k < 3; ++k) {
    for (int64_t v = 0; v < nv; ++v) c[static_cast<size_t>(v)] = mesh.coordinates()[static_cast<size_t>(3 * v + k)];
    if (cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), names[k], c.data(), &C) != CG_OK) fail("write coordinates");
  }
  // Hexes keep their order. Runs of consecutive hexes in one block become HEXA_8 sections
  // (the volume groups other CGNS readers show) when each block is a single run; otherwise
  // one "hexes" section holds them all and each block is a ZoneSubRegion_t listing its
  // element numbers (CellCenter), which read_cgns prefers to the sections.
  const std::vector<int64_t> block = hex_block_index(mesh, sets);
  std::vector<std::pair<int64_t, int64_t>> runs;  // (block index or -1, first hex)
  for (int64_t h = 0; h < nh; ++h)
    if (runs.empty() || runs.back().first != block[static_cast<size_t>(h)]) runs.push_back({block[static_cast<size_t>(h)], h});
  std::vector<int64_t> labels;
  for (const auto& run : runs) labels.push_back(run.first);
  std::sort(labels.begin(), labels.end());
  const bool one_run_per_block = std::adjacent_find(labels.begin(), labels.end()) == labels.end();
  if (!one_run_per_block) runs = {{-2, 0}};
  cgsize_t next = 1;
  for (size_t r = 0; r < runs.size(); ++r) {
    const int64_t first = runs[r].second;
    const int64_t last = r + 1 < runs.size() ? runs[r + 1].second : nh;  // one past
    if (first == last) continue;
    const int64_t b = runs[r].first;
    const std::string name =
        b == -2 ? "hexes"
        : b < 0 ? "unblocked"
                : section_name(sets.element_blocks[static_cast<size_t>(b)].name,
                               "block_" + std::to_string(sets.element_blocks[static_cast<size_t>(b)].id));
    std::vector<cgsize_t> conn;
    for (int64_t h = first; h < last; ++h)
      for (int k = 0; k < 8; ++k) conn.push_back(static_cast<cgsize_t>(mesh.hexes()[static_cast<size_t>(8 * h + k)] + 1));
    const cgsize_t end = next + static_cast<cgsize_t>(last - first) - 1;
    if (cg_section_write(fn, B, Z, name.c_str(), CGNS_ENUMV(HEXA_8), next, end, 0, conn.data(), &S) != CG_OK)
      fail("write section " + name);
    next = end + 1;
  }
  if (!one_run_per_block)
    for (const ElementBlock& b : sets.element_blocks) {
      if (b.hexes.empty()) continue;
      const std::string name = section_name(b.name, "block_" + std::to_string(b.id));
      std::vector<cgsize_t> elements;
      for (const int64_t h : b.hexes) elements.push_back(static_cast<cgsize_t>(h + 1));
      int R = 0;
      if (cg_subreg_ptset_write(fn, B, Z, name.c_str(), 3, CGNS_ENUMV(CellCenter), CGNS_ENUMV(PointList),
                                static_cast<cgsize_t>(elements.size()), elements.data(), &R) != CG_OK)
        fail("write zone subregion " + name);
    }
  for (const SideSet& s : sets.side_sets) {
    if (s.sides.empty()) continue;
    const std::string name = section_name(s.name, "sideset_" + std::to_string(s.id));
    std::vector<cgsize_t> conn;
    for (const HexFace& f : s.sides)
      for (const int64_t v : hex_face_vertices(mesh, f)) conn.push_back(static_cast<cgsize_t>(v + 1));
    const cgsize_t range[2] = {next, next + static_cast<cgsize_t>(s.sides.size()) - 1};
    if (cg_section_write(fn, B, Z, name.c_str(), CGNS_ENUMV(QUAD_4), range[0], range[1], 0, conn.data(), &S) != CG_OK)
      fail("write section " + name);
    if (cg_boco_write(fn, B, Z, name.c_str(), CGNS_ENUMV(BCTypeUserDefined), CGNS_ENUMV(PointRange), 2, range, &BC) !=
            CG_OK ||
        cg_boco_gridlocation_write(fn, B, Z, BC, CGNS_ENUMV(FaceCenter)) != CG_OK)
      fail("write boundary condition " + name);
    next = range[1] + 1;
  }
  for (const NodeSet& s : sets.node_sets) {
    if (s.vertices.empty()) continue;
    const std::string name = section_name(s.name, "nodeset_" + std::to_string(s.id));
    std::vector<cgsize_t> ids;
    for (const int64_t v : s.vertices) ids.push_back(static_cast<cgsize_t>(v + 1));
    if (cg_boco_write(fn, B, Z, name.c_str(), CGNS_ENUMV(BCTypeUserDefined), CGNS_ENUMV(PointList),
                      static_cast<cgsize_t>(ids.size()), ids.data(), &BC) != CG_OK ||
        cg_boco_gridlocation_write(fn, B, Z, BC, CGNS_ENUMV(Vertex)) != CG_OK)
      fail("write boundary condition " + name);
  }
  if (!file.close()) fail("close the file");
  temp.commit_written_file();
}

ReadResult read_cgns(const std::string& file, std::string_view bytes) {
  auto fail = [&](const std::string& problem) -> void {
    throw Error(ErrorCode::Format, file + ": CGNS: " + problem);
  };
  if (bytes.size() < 8) fail("not a CGNS file (too short)");
  // HDF5 may compress; a generous bound still stops absurd sizes before allocation.
  const double budget = static_cast<double>(bytes.size()) * 1000.0 + 4096.0;
  int fn = -1;
  CgnsHdf5Session hdf5;
  if (cg_open(file.c_str(), CG_MODE_READ, &fn) != CG_OK) {
    const std::string why = cgns_error();
    hdf5.close_files_left_open(file);
    fail("cannot open (" + why + ")");
  }
  CgnsFile guard(fn);
  int nbases = 0, nzones = 0;
  if (cg_nbases(fn, &nbases) != CG_OK || nbases < 1) fail("no base");
  const int B = 1;
  if (cg_nzones(fn, B, &nzones) != CG_OK || nzones < 1) fail("no zone");
  int Z = 0;
  for (int z = 1; z <= nzones && Z == 0; ++z) {
    CGNS_ENUMT(ZoneType_t) type;
    if (cg_zone_type(fn, B, z, &type) != CG_OK) fail("cannot read zone " + std::to_string(z) + " (" + cgns_error() + ")");
    if (type == CGNS_ENUMV(Unstructured)) Z = z;
  }
  if (Z == 0)
    throw Error(ErrorCode::Unsupported, file + ": CGNS: only structured zones; hexstruct reads unstructured hex zones");
  char zone_name[33] = {0};
  cgsize_t size[9] = {0};
  if (cg_zone_read(fn, B, Z, zone_name, size) != CG_OK) fail("cannot read the zone (" + cgns_error() + ")");
  const int64_t nv = size[0];
  require_mesh_limit(nv, "vertices", file);
  if (nv < 0 || 24.0 * static_cast<double>(nv) > budget) fail("the zone declares " + std::to_string(nv) + " vertices");
  ReadResult out;
  out.format = MeshFormat::Cgns;
  if (nzones > 1) out.notes.push_back("read zone '" + std::string(zone_name) + "' only, of " + std::to_string(nzones));
  std::vector<double> xyz(static_cast<size_t>(3 * nv));
  const char* names[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
  cgsize_t lo = 1, hi = static_cast<cgsize_t>(nv);
  std::vector<double> c(static_cast<size_t>(nv));
  for (int k = 0; k < 3; ++k) {
    if (nv > 0 && cg_coord_read(fn, B, Z, names[k], CGNS_ENUMV(RealDouble), &lo, &hi, c.data()) != CG_OK)
      fail(std::string("cannot read ") + names[k] + " (" + cgns_error() + ")");
    for (int64_t v = 0; v < nv; ++v) {
      if (!std::isfinite(c[static_cast<size_t>(v)]))
        fail("vertex " + std::to_string(v + 1) + " has a non-finite " + names[k]);
      xyz[static_cast<size_t>(3 * v + k)] = c[static_cast<size_t>(v)];
    }
  }
  int nsections = 0;
  if (cg_nsections(fn, B, Z, &nsections) != CG_OK) fail("cannot count sections (" + cgns_error() + ")");
  std::vector<int64_t> hexes;
  std::map<int64_t, std::array<int64_t, 4>> quads;  // element number → vertices
  struct HexSection {
    int64_t start, count, first_hex;
  };
  std::vector<HexSection> hex_sections;
  for (int s = 1; s <= nsections; ++s) {
    char name[33] = {0};
    CGNS_ENUMT(ElementType_t) type;
    cgsize_t start = 0, end = 0;
    int nbndry = 0, parent = 0;
    if (cg_section_read(fn, B, Z, s, name, &type, &start, &end, &nbndry, &parent) != CG_OK)
      fail("cannot read section " + std::to_string(s) + " (" + cgns_error() + ")");
    const int64_t n = static_cast<int64_t>(end) - static_cast<int64_t>(start) + 1;
    if (start < 1 || n < 0 || 32.0 * static_cast<double>(n) > budget)
      fail("section '" + std::string(name) + "' has element range " + std::to_string(start) + ".." + std::to_string(end));
    if (type != CGNS_ENUMV(HEXA_8) && type != CGNS_ENUMV(QUAD_4)) {
      out.notes.push_back("skipped section '" + std::string(name) + "' (" + std::to_string(n) + " elements of type " +
                          std::to_string(static_cast<int>(type)) + ")");
      continue;
    }
    const int per = type == CGNS_ENUMV(HEXA_8) ? 8 : 4;
    cgsize_t data_size = 0;
    if (cg_ElementDataSize(fn, B, Z, s, &data_size) != CG_OK || data_size != per * n)
      fail("section '" + std::string(name) + "' holds " + std::to_string(data_size) + " ids for " + std::to_string(n) +
           " elements of " + std::to_string(per) + " nodes");
    std::vector<cgsize_t> conn(static_cast<size_t>(per * n));
    if (n > 0 && cg_elements_read(fn, B, Z, s, conn.data(), nullptr) != CG_OK)
      fail("cannot read section '" + std::string(name) + "' (" + cgns_error() + ")");
    for (size_t i = 0; i < conn.size(); ++i)
      if (conn[i] < 1 || conn[i] > nv)
        fail("element " + std::to_string(start + static_cast<cgsize_t>(i) / per) + " of section '" + name +
             "' uses vertex " + std::to_string(conn[i]) + " of " + std::to_string(nv));
    if (per == 8) {
      hex_sections.push_back({start, n, static_cast<int64_t>(hexes.size() / 8)});
      ElementBlock b;
      b.id = static_cast<int64_t>(out.sets.element_blocks.size()) + 1;
      b.name = name;
      for (int64_t e = 0; e < n; ++e) {
        b.hexes.push_back(static_cast<int64_t>(hexes.size() / 8));
        for (int k = 0; k < 8; ++k) hexes.push_back(conn[static_cast<size_t>(8 * e + k)] - 1);
      }
      out.sets.element_blocks.push_back(std::move(b));
    } else {
      for (int64_t e = 0; e < n; ++e)
        quads[start + e] = {conn[static_cast<size_t>(4 * e)] - 1, conn[static_cast<size_t>(4 * e + 1)] - 1,
                            conn[static_cast<size_t>(4 * e + 2)] - 1, conn[static_cast<size_t>(4 * e + 3)] - 1};
    }
  }
  // A single block named like the writer's default carries no information.
  if (out.sets.element_blocks.size() == 1 && out.sets.element_blocks[0].name == "unblocked") out.sets.element_blocks.clear();
  // Cell subregions, when there are any, are the element blocks (write_cgns uses them when
  // blocks are not runs of consecutive hexes; the sections then only hold the hexes).
  int nsubregs = 0;
  if (cg_nsubregs(fn, B, Z, &nsubregs) != CG_OK) nsubregs = 0;
  std::vector<ElementBlock> subregion_blocks;
  for (int r = 1; r <= nsubregs; ++r) {
    char name[33] = {0};
    int dimension = 0, bcname_length = 0, gcname_length = 0;
    CGNS_ENUMT(GridLocation_t) location;
    CGNS_ENUMT(PointSetType_t) ptset;
    cgsize_t npnts = 0;
    if (cg_subreg_info(fn, B, Z, r, name, &dimension, &location, &ptset, &npnts, &bcname_length, &gcname_length) != CG_OK)
      fail("cannot read zone subregion " + std::to_string(r) + " (" + cgns_error() + ")");
    if (location != CGNS_ENUMV(CellCenter) || dimension != 3 ||
        (ptset != CGNS_ENUMV(PointList) && ptset != CGNS_ENUMV(PointRange))) {
      out.notes.push_back("skipped zone subregion '" + std::string(name) + "' (not a list of cells)");
      continue;
    }
    if (npnts < 0 || 8.0 * static_cast<double>(npnts) > budget) fail("zone subregion '" + std::string(name) + "' size");
    std::vector<cgsize_t> pnts(static_cast<size_t>(npnts));
    if (npnts > 0 && cg_subreg_ptset_read(fn, B, Z, r, pnts.data()) != CG_OK)
      fail("cannot read zone subregion '" + std::string(name) + "' (" + cgns_error() + ")");
    std::vector<int64_t> elements(pnts.begin(), pnts.end());
    if (ptset == CGNS_ENUMV(PointRange)) {
      if (npnts != 2 || static_cast<double>(pnts[1]) - static_cast<double>(pnts[0]) > budget)
        fail("zone subregion '" + std::string(name) + "' has a bad range");
      elements.clear();
      for (cgsize_t e = pnts[0]; e <= pnts[1]; ++e) elements.push_back(e);
    }
    ElementBlock b;
    b.id = static_cast<int64_t>(subregion_blocks.size()) + 1;
    b.name = name;
    for (const int64_t e : elements) {
      const auto in = std::find_if(hex_sections.begin(), hex_sections.end(),
                                   [&](const HexSection& h) { return e >= h.start && e < h.start + h.count; });
      if (in == hex_sections.end())
        fail("zone subregion '" + std::string(name) + "' names element " + std::to_string(e) + ", which is not a hex");
      b.hexes.push_back(in->first_hex + e - in->start);
    }
    std::sort(b.hexes.begin(), b.hexes.end());
    b.hexes.erase(std::unique(b.hexes.begin(), b.hexes.end()), b.hexes.end());
    subregion_blocks.push_back(std::move(b));
  }
  if (!subregion_blocks.empty()) {
    std::vector<char> taken(hexes.size() / 8, 0);
    for (const ElementBlock& b : subregion_blocks)
      for (const int64_t h : b.hexes) {
        if (taken[static_cast<size_t>(h)]) fail("hex " + std::to_string(h + 1) + " is in two zone subregions");
        taken[static_cast<size_t>(h)] = 1;
      }
    out.sets.element_blocks = std::move(subregion_blocks);
  }
  if (hexes.empty()) out.notes.push_back("the file has no hexahedra: the mesh is empty");
  out.mesh = HexMesh(std::move(xyz), std::move(hexes));

  int nbocos = 0;
  if (cg_nbocos(fn, B, Z, &nbocos) != CG_OK) fail("cannot count boundary conditions (" + cgns_error() + ")");
  for (int bc = 1; bc <= nbocos; ++bc) {
    char name[33] = {0};
    CGNS_ENUMT(BCType_t) bctype;
    CGNS_ENUMT(PointSetType_t) ptset;
    cgsize_t npnts = 0, normal_size = 0;
    int normal_index[3] = {0, 0, 0}, ndataset = 0;
    CGNS_ENUMT(DataType_t) normal_type;
    if (cg_boco_info(fn, B, Z, bc, name, &bctype, &ptset, &npnts, normal_index, &normal_size, &normal_type, &ndataset) !=
        CG_OK)
      fail("cannot read boundary condition " + std::to_string(bc) + " (" + cgns_error() + ")");
    if (npnts < 0 || 8.0 * static_cast<double>(npnts) > budget) fail("boundary condition '" + std::string(name) + "' size");
    std::vector<cgsize_t> pnts(static_cast<size_t>(npnts));
    std::vector<double> normals(static_cast<size_t>(std::max<cgsize_t>(normal_size, 0)) * 3 + 3);
    if (npnts > 0 && cg_boco_read(fn, B, Z, bc, pnts.data(), normals.data()) != CG_OK)
      fail("cannot read boundary condition '" + std::string(name) + "' (" + cgns_error() + ")");
    std::vector<int64_t> ids;
    if (ptset == CGNS_ENUMV(PointRange) || ptset == CGNS_ENUMV(ElementRange)) {
      if (npnts != 2) fail("boundary condition '" + std::string(name) + "' has a range of " + std::to_string(npnts) + " points");
      if (static_cast<double>(pnts[1]) - static_cast<double>(pnts[0]) > budget) fail("boundary condition range too large");
      for (cgsize_t i = pnts[0]; i <= pnts[1]; ++i) ids.push_back(i);
    } else if (ptset == CGNS_ENUMV(PointList) || ptset == CGNS_ENUMV(ElementList)) {
      ids.assign(pnts.begin(), pnts.end());
    } else {
      out.notes.push_back("skipped boundary condition '" + std::string(name) + "' (point set type " +
                          std::to_string(static_cast<int>(ptset)) + ")");
      continue;
    }
    CGNS_ENUMT(GridLocation_t) location = CGNS_ENUMV(Vertex);
    cg_boco_gridlocation_read(fn, B, Z, bc, &location);
    if (location == CGNS_ENUMV(Vertex)) {
      NodeSet s;
      s.id = static_cast<int64_t>(out.sets.node_sets.size()) + 1;
      s.name = name;
      for (const int64_t v : ids) {
        if (v < 1 || v > nv) fail("boundary condition '" + std::string(name) + "' names vertex " + std::to_string(v));
        s.vertices.push_back(v - 1);
      }
      std::sort(s.vertices.begin(), s.vertices.end());
      s.vertices.erase(std::unique(s.vertices.begin(), s.vertices.end()), s.vertices.end());
      out.sets.node_sets.push_back(std::move(s));
      continue;
    }
    SideSet s;
    s.id = static_cast<int64_t>(out.sets.side_sets.size()) + 1;
    s.name = name;
    for (const int64_t e : ids) {
      const auto q = quads.find(e);
      if (q == quads.end())
        fail("boundary condition '" + std::string(name) + "' names element " + std::to_string(e) +
             ", which is not a QUAD_4 face element");
      const std::optional<HexFace> f = find_hex_face(out.mesh, q->second);
      if (!f) fail("boundary condition '" + std::string(name) + "': face element " + std::to_string(e) + " is not a face of any hex");
      if (std::find(s.sides.begin(), s.sides.end(), *f) == s.sides.end()) s.sides.push_back(*f);
    }
    out.sets.side_sets.push_back(std::move(s));
  }
  return out;
}

}  // namespace hxs

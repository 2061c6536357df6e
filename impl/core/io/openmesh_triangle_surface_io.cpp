// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/openmesh_triangle_surface_io.hpp"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cmath>
#include <mutex>
#include <sstream>

#include "core/error.hpp"
#include "core/io/read_file_bytes.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// Records what OpenMesh's readers parse, with no mesh topology in between (a PolyMesh would
// drop or split faces at non-manifold edges, silently changing the input).
class RecordingImporter : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<double> xyz;
  std::vector<char> has_point;
  std::vector<int64_t> triangles;
  int64_t faces = 0;
  int64_t first_polygon = -1;  // first face that is not a triangle
  size_t first_polygon_size = 0;

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push(p[0], p[1], p[2], true); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push(p[0], p[1], p[2], true); }
  VertexHandle add_vertex() override { return push(0, 0, 0, false); }
  void set_point(VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (!v.is_valid() || static_cast<size_t>(v.idx()) >= has_point.size()) return;
    for (int k = 0; k < 3; ++k) xyz[3 * static_cast<size_t>(v.idx()) + static_cast<size_t>(k)] = p[k];
    has_point[static_cast<size_t>(v.idx())] = 1;
  }
  FaceHandle add_face(const VHandles& corners) override {
    if (corners.size() != 3) {
      if (first_polygon < 0) {
        first_polygon = faces;
        first_polygon_size = corners.size();
      }
    } else {
      for (const VertexHandle& v : corners) triangles.push_back(v.idx());
    }
    return FaceHandle(static_cast<int>(faces++));
  }

  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
  size_t n_vertices() const override { return has_point.size(); }
  size_t n_faces() const override { return static_cast<size_t>(faces); }
  size_t n_edges() const override { return 0; }

 private:
  VertexHandle push(double x, double y, double z, bool set) {
    xyz.push_back(x);
    xyz.push_back(y);
    xyz.push_back(z);
    has_point.push_back(set ? 1 : 0);
    return VertexHandle(static_cast<int>(has_point.size() - 1));
  }
};

// What the file's own header says, to catch what OpenMesh's lenient readers let through
// (truncated files, unparsable lines they skip).
struct Declared {
  int64_t vertices = -1;  // -1: the format does not say
  int64_t faces = -1;
  bool binary = false;
};

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

// OpenMesh's OFF reader accepts a truncated file (it repeats the last face), so the ASCII
// body is checked here, line by line as OFF writers write it: each vertex line starts with 3
// finite numbers, each face line with "3 i j k" and ids in range.
Declared scan_off(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes, '#');
  Declared d;
  if (s.at_end()) s.fail("empty file");
  const std::string_view magic = s.next_token("the OFF header");
  if (magic.size() < 3 || !iequals(magic.substr(magic.size() - 3), "OFF")) s.fail("not an OFF file: " + quote_token(magic));
  if (magic.find('4') != std::string_view::npos || magic.find('n') != std::string_view::npos)
    s.fail("only 3-D OFF files are read, not " + quote_token(magic));
  if (iequals(s.peek_token(), "BINARY")) {
    d.binary = true;
    return d;
  }
  d.vertices = s.next_count("the vertex count");
  d.faces = s.next_count("the face count");
  s.next_line();  // the edge count, unused
  s.check_fits(d.vertices, 6, "vertex");
  s.check_fits(d.faces, 8, "face");
  for (int64_t v = 0; v < d.vertices; ++v) {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(s.next_double("a coordinate")))
        s.fail("vertex " + std::to_string(v) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
    s.next_line();  // colours, normals: OpenMesh reads them, we do not need them
  }
  for (int64_t f = 0; f < d.faces; ++f) {
    const int64_t k = s.next_int("a face's vertex count");
    if (k != 3) s.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " vertices; only triangle surfaces are accepted");
    for (int j = 0; j < 3; ++j) {
      const int64_t id = s.next_int("a vertex id");
      if (id < 0 || id >= d.vertices)
        s.fail("face " + std::to_string(f) + " uses vertex " + std::to_string(id) + " of " + std::to_string(d.vertices));
    }
    s.next_line();
  }
  return d;
}

Declared scan_ply(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes);
  Declared d;
  if (s.at_end()) s.fail("empty file");
  if (s.next_line() != "ply") s.fail("not a PLY file: the first line must be 'ply'");
  for (;;) {
    if (s.remaining() == 0) s.fail("the PLY header has no end_header");
    const size_t at = s.offset();
    std::string_view line = s.next_line();
    TextScanner words(file, line);
    if (words.at_end()) continue;
    const std::string_view key = words.next_token("a PLY header keyword");
    if (key == "end_header") break;
    if (key == "format") {
      const std::string_view kind = words.next_token("the PLY format");
      d.binary = kind != "ascii";
    } else if (key == "element") {
      const std::string_view name = words.next_token("the element name");
      const int64_t n = words.next_int("the element count");
      if (n < 0) s.fail_at(at, "negative element count");
      if (name == "vertex") d.vertices = n;
      if (name == "face") d.faces = n;
    }
  }
  return d;
}

Declared scan_stl(const std::string& file, std::string_view bytes) {
  Declared d;
  if (bytes.empty()) throw Error(ErrorCode::Format, file + ":1: empty file");
  if (bytes.size() >= 84) {
    uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[80 + static_cast<size_t>(i)]);
    if (bytes.size() == 84 + 50 * static_cast<uint64_t>(n)) {
      d.binary = true;
      d.faces = n;
      return d;
    }
  }
  TextScanner s(file, bytes);
  if (s.at_end() || !iequals(s.peek_token(), "solid"))
    throw Error(ErrorCode::Format, file + ": neither binary STL (its size does not match the triangle count at byte "
                                          "80) nor ASCII STL (it does not start with 'solid')");
  int64_t facets = 0;
  bool ended = false;
  while (!s.at_end()) {
    const std::string_view t = s.next_token("a token");
    if (iequals(t, "endfacet")) ++facets;
    if (iequals(t, "endsolid")) ended = true;
  }
  if (!ended) s.fail_at(bytes.size(), "ASCII STL without endsolid (truncated?)");
  d.faces = facets;
  return d;
}

// OpenMesh's OBJ reader skips lines it cannot parse (a "v nan 0 0" vanishes and shifts every
// later index), so vertex and face lines are checked here: 3 finite numbers per "v", 3
// corners per "f".
Declared scan_obj(const std::string& file, std::string_view bytes) {
  Declared d;
  d.vertices = 0;
  d.faces = 0;
  TextScanner s(file, bytes);
  while (s.remaining() > 0) {
    const size_t at = s.offset();
    const std::string_view line = s.next_line();
    TextScanner words(file, line, '#');
    if (words.at_end()) continue;
    const std::string_view key = words.next_token("an OBJ keyword");
    if (key == "v") {
      for (int k = 0; k < 3; ++k) {
        double x = 0;
        try {
          x = words.next_double("a coordinate");
        } catch (const Error&) {
          s.fail_at(at, "vertex " + std::to_string(d.vertices + 1) + " needs 3 numbers");
        }
        if (!std::isfinite(x))
          s.fail_at(at, "vertex " + std::to_string(d.vertices + 1) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
      }
      ++d.vertices;
    } else if (key == "f") {
      int corners = 0;
      while (!words.at_end()) {
        words.next_token("a corner");
        ++corners;
      }
      if (corners != 3)
        s.fail_at(at, "face " + std::to_string(d.faces + 1) + " has " + std::to_string(corners) +
                          " vertices; only triangle surfaces are accepted");
      ++d.faces;
    }
  }
  return d;
}

// OpenMesh writes diagnostics to its process-wide omerr/omlog/omout streams; they are muted
// while one of our reads runs and restored afterwards. The streams are shared by the whole
// process, so reads through this guard are serialised.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : lock_(mutex()) {
    err_ = omerr().is_enabled();
    log_ = omlog().is_enabled();
    out_ = omout().is_enabled();
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;
  ~QuietOpenMesh() {
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  bool err_ = true, log_ = true, out_ = true;
};

}  // namespace

TriangleSurface read_triangle_surface_openmesh(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const std::string ext =
      (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? "" : lower(path.substr(dot + 1));
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw Error(ErrorCode::InvalidArgument, path + ": unknown surface extension '" + ext + "'; use .off, .obj, .stl or .ply");
  const std::string bytes = read_file_bytes(path);
  Declared declared;
  if (ext == "off") declared = scan_off(path, bytes);
  if (ext == "ply") declared = scan_ply(path, bytes);
  if (ext == "stl") declared = scan_stl(path, bytes);
  if (ext == "obj") declared = scan_obj(path, bytes);

  RecordingImporter importer;
  bool ok = false;
  {
    QuietOpenMesh quiet;
    std::istringstream in(bytes);
    OpenMesh::IO::Options options;
    if (ext == "stl" && declared.binary) options += OpenMesh::IO::Options::Binary;
    ok = OpenMesh::IO::IOManager().read(in, ext, importer, options);
  }
  if (!ok) throw Error(ErrorCode::Format, path + ": OpenMesh could not read it as ." + ext);

  const int64_t nv = static_cast<int64_t>(importer.has_point.size());
  if (declared.vertices >= 0 && declared.vertices != nv)
    throw Error(ErrorCode::Format, path + ": the file declares " + std::to_string(declared.vertices) +
                                       " vertices but " + std::to_string(nv) + " could be read (truncated or malformed?)");
  if (declared.faces >= 0 && declared.faces != importer.faces)
    throw Error(ErrorCode::Format, path + ": the file declares " + std::to_string(declared.faces) + " faces but " +
                                       std::to_string(importer.faces) + " could be read (truncated or malformed?)");
  if (importer.first_polygon >= 0)
    throw Error(ErrorCode::Format, path + ": face " + std::to_string(importer.first_polygon) + " has " +
                                       std::to_string(importer.first_polygon_size) +
                                       " vertices; only triangle surfaces are accepted");
  if (importer.triangles.empty()) throw Error(ErrorCode::Format, path + ": no triangles");
  for (int64_t v = 0; v < nv; ++v) {
    if (!importer.has_point[static_cast<size_t>(v)])
      throw Error(ErrorCode::Format, path + ": vertex " + std::to_string(v) + " has no coordinates");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(importer.xyz[static_cast<size_t>(3 * v + k)]))
        throw Error(ErrorCode::Format,
                    path + ": vertex " + std::to_string(v) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
  }
  for (size_t i = 0; i < importer.triangles.size(); i += 3) {
    const int64_t* t = &importer.triangles[i];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw Error(ErrorCode::Format, path + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                                           std::to_string(t[k]) + " of " + std::to_string(nv));
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Error(ErrorCode::Format, path + ": triangle " + std::to_string(i / 3) + " repeats a vertex");
  }
  TriangleSurface out;
  out.coordinates = std::move(importer.xyz);
  out.triangles = std::move(importer.triangles);
  return out;
}

}  // namespace hxs

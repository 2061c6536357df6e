// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer entry point of the file readers. One source, compiled once per target with
// HXS_FUZZ_READER naming the reader (CMakeLists.txt): each reads the input from memory, as
// read_hex_mesh does after reading the file, and must either succeed or throw hxs::Error
// with Format or Unsupported; any other outcome (another exception, a sanitizer report, a
// hang past libFuzzer's -timeout) is a bug. Exodus and CGNS open files by name, so their
// input goes through a temporary file first. A mesh that reads is also run through
// validation and, when small, structure extraction and quality (fuzz_mesh_ops.hpp).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/io/gmsh_io.hpp"
#include "core/io/read_legacy_vtk.hpp"
#include "core/io/read_medit.hpp"
#include "core/io/read_ovm.hpp"
#include "core/io/read_vtu.hpp"
#include "core/io/surface_readers.hpp"
#include "fuzz_mesh_ops.hpp"
#if HXS_HAVE_EXODUS
#include "core/io/exodus_mesh_io.hpp"
#endif
#if HXS_HAVE_CGNS
#include "core/io/cgns_mesh_io.hpp"
#endif

namespace {

#define HXS_STRINGIFY2(x) #x
#define HXS_STRINGIFY(x) HXS_STRINGIFY2(x)
const std::string kReader = HXS_STRINGIFY(HXS_FUZZ_READER);

// A file of the input's bytes, removed afterwards, for the libraries that read by name.
class TempFile {
 public:
  TempFile(std::string_view bytes, const char* suffix) {
    char name[] = "/tmp/hxs_fuzz_XXXXXX";
    const int fd = ::mkstemp(name);
    if (fd < 0) std::abort();
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n <= 0) std::abort();
      done += static_cast<size_t>(n);
    }
    ::close(fd);
    path_ = std::string(name) + suffix;
    if (std::rename(name, path_.c_str()) != 0) std::abort();
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void read_one(std::string_view bytes) {
  const std::string name = "fuzz." + kReader;
  if (kReader == "off") return hxs::check_triangle_surface(name, hxs::read_off(name, bytes));
  if (kReader == "obj") return hxs::check_triangle_surface(name, hxs::read_obj(name, bytes));
  if (kReader == "stl") return hxs::check_triangle_surface(name, hxs::read_stl(name, bytes));
  if (kReader == "ply") return hxs::check_triangle_surface(name, hxs::read_ply(name, bytes));
  hxs::ReadResult r;
  hxs::ReadOptions options;
  options.accept_hex_as_cell_type_10 = !bytes.empty() && (bytes.back() & 1);
  if (kReader == "vtk") r = hxs::read_legacy_vtk(name, bytes, options);
  if (kReader == "vtu") r = hxs::read_vtu(name, bytes, options);
  if (kReader == "medit") r = hxs::read_medit(name, bytes);
  if (kReader == "ovm") r = hxs::read_ovm(name, bytes);
  if (kReader == "gmsh") r = hxs::read_gmsh(name, bytes);
#if HXS_HAVE_EXODUS
  if (kReader == "exodus") {
    const TempFile f(bytes, ".exo");
    r = hxs::read_exodus(f.path(), bytes);
  }
#endif
#if HXS_HAVE_CGNS
  if (kReader == "cgns") {
    const TempFile f(bytes, ".cgns");
    r = hxs::read_cgns(f.path(), bytes);
  }
#endif
  hxs::fuzz::run_mesh_operations(r.mesh);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    read_one(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const hxs::Error& e) {
    hxs::fuzz::expect_input_error(e);
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/atomic_file_writer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::ScratchDir;
using io_test::slurp;
using io_test::spit;

TEST(AtomicFileWriter, CommitReplacesTheTargetAndLeavesNoTemporary) {
  ScratchDir dir;
  const std::string target = dir.file("out.txt");
  spit(target, "old content");
  {
    AtomicFileWriter w(target);
    EXPECT_EQ(w.temporary_path().rfind(dir.path().string() + "/", 0), 0u) << "temporary file not beside the target";
    w.write("new ");
    w.write_int(-42);
    w.write(' ');
    w.write_double(0.1);
    EXPECT_EQ(slurp(target), "old content");  // nothing visible before commit
    w.commit();
  }
  EXPECT_EQ(slurp(target), "new -42 0.10000000000000001");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFileWriter, AbandonedWriteLeavesTheOldContentAndNoTemporary) {
  ScratchDir dir;
  const std::string target = dir.file("keep.vtk");
  spit(target, "precious");
  {
    AtomicFileWriter w(target);
    w.write(std::string(3 << 20, 'x'));  // more than one buffer: bytes reached the temporary file
  }
  EXPECT_EQ(slurp(target), "precious");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.vtk"});
}

TEST(AtomicFileWriter, MissingFolderIsAnIoErrorAndCreatesNothing) {
  ScratchDir dir;
  try {
    AtomicFileWriter w(dir.file("no/such/folder/x.vtk"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("x.vtk"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFileWriter, RenameFailureRemovesTheTemporaryAndKeepsTheTarget) {
  ScratchDir dir;
  // The target becomes a non-empty folder after the writer checked it (a folder given as the
  // target is refused up front): rename() cannot replace it.
  AtomicFileWriter w(dir.file("busy"));
  std::filesystem::create_directories(dir.path() / "busy" / "inside");
  w.write("data");
  try {
    w.commit();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("busy"), std::string::npos);
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"busy"});
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "busy" / "inside"));
}

// A write that fails half-way (here: the file size limit) throws Io and leaves the previous
// file as it was.
TEST(AtomicFileWriter, WriteFailingMidwayKeepsThePreviousFile) {
  ScratchDir dir;
  const std::string target = dir.file("mesh.vtk");
  const HexMesh small = fixtures::unit_cube();
  write_hex_mesh(target, small);
  const std::string before = slurp(target);
  ASSERT_FALSE(before.empty());

  struct rlimit old_limit {};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
  struct rlimit limit = old_limit;
  limit.rlim_cur = 64 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  ErrorCode code = ErrorCode::Internal;
  std::string message;
  try {
    write_hex_mesh(target, fixtures::grid(20, 20, 20, 0.2));  // several MB of text
  } catch (const Error& e) {
    code = e.code();
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(code, ErrorCode::Io) << message;
  EXPECT_NE(message.find("mesh.vtk"), std::string::npos) << message;
  EXPECT_EQ(slurp(target), before);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"mesh.vtk"});
}

TEST(AtomicFileWriter, WriteHexMeshIntoMissingFolderThrowsIoForEveryFormat) {
  ScratchDir dir;
  for (const char* ext : {"vtk", "vtu", "mesh", "ovm"}) {
    try {
      write_hex_mesh(dir.file(std::string("missing/out.") + ext), fixtures::unit_cube());
      ADD_FAILURE() << ext << ": no error";
    } catch (const Error& e) {
#if !HXS_HAVE_VTK
      if (std::string(ext) == "vtu") {
        EXPECT_EQ(e.code(), ErrorCode::Unsupported);
        continue;
      }
#endif
      EXPECT_EQ(e.code(), ErrorCode::Io) << ext << ": " << e.what();
    }
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFileWriter, DoublesAreFormattedAsPrintf17g) {
  ScratchDir dir;
  const double values[] = {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 1e-310, 6.02214076e23, -123456.789e-5, 1e300, 5e-324};
  std::string want;
  {
    AtomicFileWriter w(dir.file("d.txt"));
    for (const double v : values) {
      char text[64];
      std::snprintf(text, sizeof text, "%.17g", v);
      want += text;
      want += '\n';
      w.write_double(v);
      w.write('\n');
    }
    w.commit();
  }
  EXPECT_EQ(slurp(dir.file("d.txt")), want);
}

TEST(AtomicFileWriter, BigEndianBinaryValues) {
  ScratchDir dir;
  {
    AtomicFileWriter w(dir.file("b.bin"));
    w.write_big_endian_int32(0x01020304);
    w.write_big_endian_int32(-2);
    w.write_big_endian_double(1.0);
    w.commit();
  }
  const std::string b = slurp(dir.file("b.bin"));
  const std::string want("\x01\x02\x03\x04\xff\xff\xff\xfe\x3f\xf0\x00\x00\x00\x00\x00\x00", 16);
  EXPECT_EQ(b, want);
}

}  // namespace
}  // namespace hxs

namespace hxs {
namespace {

void write_text(const std::string& path, const std::string& text) {
  AtomicFileWriter w(path);
  w.write(text);
  w.commit();
}

std::string io_error_of(const std::string& path) {
  try {
    write_text(path, "x");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "writing " << path << " did not fail";
  return "";
}

TEST(AtomicFileWriter, SymlinkIsFollowedAndKeptAsCpDoes) {
  ScratchDir scratch;  // the link's target in another folder: the temporary goes there
  std::filesystem::create_directory(scratch.path() / "links");
  std::filesystem::create_directory(scratch.path() / "files");
  const std::string target = scratch.file("files/real.txt"), link = scratch.file("links/link.txt");
  spit(target, "old");
  std::filesystem::create_symlink(target, link);
  write_text(link, "new");
  EXPECT_TRUE(std::filesystem::is_symlink(link)) << "the link was replaced by a regular file";
  EXPECT_EQ(std::filesystem::read_symlink(link).string(), target);
  EXPECT_EQ(slurp(target), "new");
  auto names = [](const std::filesystem::path& folder) {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(folder)) out.push_back(e.path().filename().string());
    return out;
  };
  EXPECT_EQ(names(scratch.path() / "links"), std::vector<std::string>{"link.txt"});
  EXPECT_EQ(names(scratch.path() / "files"), std::vector<std::string>{"real.txt"});
}

TEST(AtomicFileWriter, RelativeChainedAndDanglingLinksResolveFromTheLinksFolder) {
  ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "sub");
  spit(dir.file("sub/real.txt"), "old");
  std::filesystem::create_symlink("real.txt", dir.path() / "sub" / "rel");      // relative to sub/
  std::filesystem::create_symlink("sub/rel", dir.path() / "chain");             // a link to a link
  std::filesystem::create_symlink("sub/not_yet.txt", dir.path() / "dangling");  // creates its target
  write_text(dir.file("chain"), "via chain");
  EXPECT_EQ(slurp(dir.file("sub/real.txt")), "via chain");
  EXPECT_TRUE(std::filesystem::is_symlink(dir.path() / "chain"));
  write_text(dir.file("dangling"), "created");
  EXPECT_EQ(slurp(dir.file("sub/not_yet.txt")), "created");
  EXPECT_TRUE(std::filesystem::is_symlink(dir.path() / "dangling"));
}

TEST(AtomicFileWriter, LinkLoopIsAnIoError) {
  ScratchDir dir;
  std::filesystem::create_symlink("b", dir.path() / "a");
  std::filesystem::create_symlink("a", dir.path() / "b");
  EXPECT_NE(io_error_of(dir.file("a")).find("too many levels of symbolic links"), std::string::npos);
}

TEST(AtomicFileWriter, NonRegularTargetsAreRefusedAndLeftAlone) {
  ScratchDir dir;
  // /dev/null directly and through a link; a directory; a FIFO.
  EXPECT_NE(io_error_of("/dev/null").find("character device"), std::string::npos);
  std::filesystem::create_symlink("/dev/null", dir.path() / "null_link");
  const std::string via = io_error_of(dir.file("null_link"));
  EXPECT_NE(via.find("character device"), std::string::npos) << via;
  EXPECT_NE(via.find("/dev/null"), std::string::npos) << via;
  EXPECT_TRUE(std::filesystem::is_symlink(dir.path() / "null_link"));
  std::filesystem::create_directory(dir.path() / "folder");
  EXPECT_NE(io_error_of(dir.file("folder")).find("directory"), std::string::npos);
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
  EXPECT_NE(io_error_of(dir.file("fifo")).find("FIFO"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_fifo(dir.path() / "fifo"));
  std::vector<std::string> left = dir.entries();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"fifo", "folder", "null_link"}));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

TEST(AtomicFileWriter, ReplacedFileKeepsItsPermissionBits) {
  ScratchDir dir;
  const std::string target = dir.file("mode.txt");
  spit(target, "old");
  std::filesystem::permissions(target, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                           std::filesystem::perms::group_read);
  write_text(target, "new");
  EXPECT_EQ(std::filesystem::status(target).permissions(),
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write | std::filesystem::perms::group_read);
}

TEST(AtomicFileWriter, EveryMeshFormatFollowsLinksAndRefusesDevices) {
  ScratchDir dir;
  for (const char* ext : {"vtk", "mesh", "ovm", "msh"}) {
    const std::string real = dir.file(std::string("real.") + ext), link = dir.file(std::string("link.") + ext);
    spit(real, "old");
    std::filesystem::create_symlink(real, link);
    write_hex_mesh(link, fixtures::unit_cube());
    EXPECT_TRUE(std::filesystem::is_symlink(link)) << ext;
    EXPECT_EQ(read_hex_mesh(real).mesh.num_hexes(), 1) << ext;
    std::filesystem::create_symlink("/dev/null", dir.file(std::string("null.") + ext));
    EXPECT_THROW(write_hex_mesh(dir.file(std::string("null.") + ext), fixtures::unit_cube()), Error) << ext;
  }
}

}  // namespace
}  // namespace hxs

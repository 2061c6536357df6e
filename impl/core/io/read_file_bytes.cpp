// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/read_file_bytes.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace hxs {
namespace {

[[noreturn]] void fail_io(const std::string& path, const char* action, int err) {
  throw Error(ErrorCode::Io, path + ": cannot " + action + ": " + std::strerror(err));
}

// Closes the descriptor on every path out of read_file_bytes.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() { ::close(fd_); }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string read_file_bytes(const std::string& path) {
  const int raw = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (raw < 0) fail_io(path, "open", errno);
  FileDescriptor fd(raw);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) fail_io(path, "stat", errno);
  if (S_ISDIR(st.st_mode)) fail_io(path, "read", EISDIR);
  std::string bytes;
  // Regular files are read in one allocation (one spare byte lets the final read see end of
  // file without growing the buffer); pipes and the like grow as they come.
  if (S_ISREG(st.st_mode) && st.st_size > 0) bytes.reserve(static_cast<size_t>(st.st_size) + 1);
  constexpr size_t kChunk = size_t(1) << 20;
  for (;;) {
    const size_t old = bytes.size();
    const size_t want = (bytes.capacity() > old) ? bytes.capacity() - old : kChunk;
    bytes.resize(old + want);
    const ssize_t got = ::read(fd.get(), &bytes[old], want);
    if (got < 0) {
      if (errno == EINTR) {
        bytes.resize(old);
        continue;
      }
      fail_io(path, "read", errno);
    }
    bytes.resize(old + static_cast<size_t>(got));
    if (got == 0) break;
  }
  return bytes;
}

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/atomic_file_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <random>

#include "core/error.hpp"

namespace hxs {
namespace {

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string target) : target_(std::move(target)) {
  if (target_.empty() || target_.back() == '/')
    throw Error(ErrorCode::Io, "'" + target_ + "': cannot write: not a file name");
  const std::string folder = folder_of(target_);
  std::random_device entropy;
  // A random suffix with O_EXCL gives a name no concurrent writer (thread or process) shares;
  // collisions are retried.
  for (int attempt = 0; attempt < 64; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x%08x", entropy(), entropy());
    std::string candidate = folder + "/." + name_of(target_) + suffix;
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      fd_ = fd;
      temp_ = std::move(candidate);
      buffer_.reserve(kFlushAt + 64);
      return;
    }
    if (errno != EEXIST)
      throw Error(ErrorCode::Io, target_ + ": cannot create a temporary file in " + folder + ": " + std::strerror(errno));
  }
  throw Error(ErrorCode::Io, target_ + ": cannot create a temporary file in " + folder + ": too many name collisions");
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFileWriter::fail(const char* action, int err) {
  const std::string text = std::strerror(err);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temp_.c_str());
  temp_.clear();
  throw Error(ErrorCode::Io, target_ + ": cannot " + action + ": " + text);
}

void AtomicFileWriter::flush_buffer() {
  if (fd_ < 0) throw Error(ErrorCode::Io, target_ + ": write after a failed or finished write");
  const char* p = buffer_.data();
  size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", errno);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  buffer_.clear();
}

void AtomicFileWriter::write(std::string_view bytes) {
  if (buffer_.size() + bytes.size() > kFlushAt) flush_buffer();
  if (bytes.size() > kFlushAt) {
    buffer_.assign(bytes.data(), bytes.size());
    flush_buffer();
    return;
  }
  buffer_.append(bytes.data(), bytes.size());
}

void AtomicFileWriter::write_double(double value) {
  char text[40];
  // to_chars with general format and precision 17 is specified as printf's %.17g.
  const auto r = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 17);
  write(std::string_view(text, static_cast<size_t>(r.ptr - text)));
}

void AtomicFileWriter::write_int(int64_t value) {
  char text[24];
  const auto r = std::to_chars(text, text + sizeof text, value);
  write(std::string_view(text, static_cast<size_t>(r.ptr - text)));
}

void AtomicFileWriter::write_big_endian_double(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((bits >> (56 - 8 * i)) & 0xffu);
  write(std::string_view(bytes, 8));
}

void AtomicFileWriter::write_big_endian_int32(int32_t value) {
  const uint32_t bits = static_cast<uint32_t>(value);
  const char bytes[4] = {static_cast<char>(bits >> 24), static_cast<char>((bits >> 16) & 0xffu),
                         static_cast<char>((bits >> 8) & 0xffu), static_cast<char>(bits & 0xffu)};
  write(std::string_view(bytes, 4));
}

void AtomicFileWriter::write_big_endian_int64(int64_t value) {
  const uint64_t bits = static_cast<uint64_t>(value);
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((bits >> (56 - 8 * i)) & 0xffu);
  write(std::string_view(bytes, 8));
}

void AtomicFileWriter::commit() {
  flush_buffer();
  if (::fsync(fd_) != 0 && errno != EINVAL) fail("sync", errno);  // EINVAL: fs without fsync
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    throw Error(ErrorCode::Io, target_ + ": cannot close: " + std::strerror(err));
  }
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    temp_.clear();
    throw Error(ErrorCode::Io, target_ + ": cannot replace: " + std::strerror(err));
  }
  committed_ = true;
}

void AtomicFileWriter::commit_written_file() {
  if (fd_ < 0) throw Error(ErrorCode::Io, target_ + ": write after a failed or finished write");
  ::close(fd_);  // our descriptor may name the file the library replaced; reopen by name
  fd_ = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) fail("reopen the written file", errno);
  buffer_.clear();
  commit();
}

void AtomicFileWriter::write_point_lines(const std::vector<double>& xyz, std::string_view line_end) {
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
    write_double(xyz[i]);
    write(' ');
    write_double(xyz[i + 1]);
    write(' ');
    write_double(xyz[i + 2]);
    write(line_end);
  }
}

}  // namespace hxs

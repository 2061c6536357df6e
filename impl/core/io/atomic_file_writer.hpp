// SPDX-License-Identifier: BSD-3-Clause
// Writes a file atomically: the bytes go to a uniquely named temporary file in the target's
// folder, which commit() flushes, syncs, closes (each step checked) and renames over the
// target. Until commit() succeeds the target is untouched; on any failure, or when the writer
// is destroyed without commit(), the temporary file is removed. Output is buffered, and
// numbers are formatted with std::to_chars (doubles as printf's %.17g, so they read back
// exactly).
//
// Targets: symbolic links are followed as cp follows them (the link stays, its final target
// gets the new content, a dangling link creates its target); the temporary file goes to that
// final target's folder, so the rename stays within one file system. A target that exists and
// is not a regular file (a directory, a device node such as /dev/null, a FIFO, a socket) is
// refused with Error(Io) before anything is written: an atomic replacement has no meaning
// there, and writing into a device in place could not be undone. A replaced regular file
// keeps its permission bits; a hard-linked one is replaced by a new file (its other names
// keep the old content).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hxs {

class AtomicFileWriter {
 public:
  /// Creates the temporary file. Throws Error(Io, "target: cannot create ...: <errno text>")
  /// if the folder does not exist or is not writable, and Error(Io) naming the kind of file
  /// for a target that is not a regular file (or a link loop).
  explicit AtomicFileWriter(std::string target);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  /// Removes the temporary file unless commit() succeeded. Never throws.
  ~AtomicFileWriter();

  void write(std::string_view bytes);
  void write(char c) {
    if (buffer_.size() >= kFlushAt) flush_buffer();
    buffer_.push_back(c);
  }
  /// Formatted as printf's "%.17g": round-trip exact; nan and inf as "nan"/"inf".
  void write_double(double value);
  void write_int(int64_t value);
  /// One line per point: "x y z" then line_end (e.g. " 0\n" for MEDIT's reference).
  void write_point_lines(const std::vector<double>& xyz, std::string_view line_end);
  /// Raw bytes of a big-endian value (legacy VTK binary bodies).
  void write_big_endian_double(double value);
  void write_big_endian_int32(int32_t value);
  void write_big_endian_int64(int64_t value);

  /// Flush, fsync, close and rename over the target. Throws Error(Io) naming the target and
  /// the failing step; the temporary file is removed and the target left as it was.
  void commit();

  /// For files a library writes itself (Exodus, CGNS): the library has created or replaced
  /// temporary_path() and closed it; nothing was written through this object. Syncs that
  /// file and renames it over the target, with commit()'s guarantees.
  void commit_written_file();

  /// The file name given; resolved_target() is the file that is replaced (links followed).
  const std::string& target() const { return target_; }
  const std::string& resolved_target() const { return resolved_; }
  const std::string& temporary_path() const { return temp_; }

 private:
  static constexpr size_t kFlushAt = size_t(1) << 20;
  void flush_buffer();
  [[noreturn]] void fail(const char* action, int err);
  std::string target_;
  std::string resolved_;
  std::string temp_;
  int fd_ = -1;
  std::string buffer_;
  bool committed_ = false;
};

}  // namespace hxs

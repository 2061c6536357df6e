// SPDX-License-Identifier: BSD-3-Clause
// Incremental base64 decoding of VTK XML binary data. VTK encodes a block's header and its
// data either as one base64 stream or as two, each padded on its own (compressed data), so
// the text is read as a sequence of 4-character groups whose bytes are concatenated; a
// padded group ("xx==", "xxx=") simply contributes fewer bytes. Whitespace between groups is
// skipped. Reads never go past the end of the text and allocate only what they return.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace hxs {

class Base64Reader {
 public:
  enum class Status { Ok, End, BadCharacter };

  /// Decodes `text` from character `start` on; `text` must outlive the reader.
  Base64Reader(std::string_view text, size_t start);

  /// Appends the next `n` decoded bytes to `out`. End if the text ends first, BadCharacter
  /// at a character that is not base64 (position() then points at it).
  Status read(size_t n, std::string& out);
  /// An upper bound on the bytes still decodable (3 per 4 remaining characters plus what is
  /// buffered), so callers can refuse a declared size before allocating for it.
  size_t max_remaining() const;
  /// Offset in the text of the next character not yet consumed.
  size_t position() const { return pos_; }
  /// Ok, or why the last read failed.
  Status status() const { return status_; }

 private:
  bool next_group();  // decodes one group into buffer_; false at end or on a bad character
  std::string_view text_;
  size_t pos_;
  unsigned char buffer_[3] = {0, 0, 0};
  int buffered_ = 0;
  int taken_ = 0;
  Status status_ = Status::Ok;
};

}  // namespace hxs

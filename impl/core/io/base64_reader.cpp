// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/base64_reader.hpp"

namespace hxs {
namespace {

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

Base64Reader::Base64Reader(std::string_view text, size_t start)
    : text_(text), pos_(start < text.size() ? start : text.size()) {}

bool Base64Reader::next_group() {
  int values[4];
  int pad = 0;
  for (int k = 0; k < 4; ++k) {
    while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) {
      status_ = Status::End;
      return false;
    }
    const char c = text_[pos_];
    // '=' only pads the last one or two characters of a group.
    if (c == '=' && k >= 2) {
      ++pad;
      values[k] = 0;
    } else {
      const int v = sextet(c);
      if (v < 0 || pad > 0) {
        status_ = Status::BadCharacter;
        return false;
      }
      values[k] = v;
    }
    ++pos_;
  }
  const unsigned bits = (static_cast<unsigned>(values[0]) << 18) | (static_cast<unsigned>(values[1]) << 12) |
                        (static_cast<unsigned>(values[2]) << 6) | static_cast<unsigned>(values[3]);
  buffer_[0] = static_cast<unsigned char>(bits >> 16);
  buffer_[1] = static_cast<unsigned char>(bits >> 8);
  buffer_[2] = static_cast<unsigned char>(bits);
  buffered_ = 3 - pad;
  taken_ = 0;
  return true;
}

Base64Reader::Status Base64Reader::read(size_t n, std::string& out) {
  if (status_ != Status::Ok) return status_;
  if (n > max_remaining()) {
    status_ = Status::End;
    return status_;
  }
  out.reserve(out.size() + n);
  // Bounded: every pass either takes a byte or consumes a group (at least 4 characters).
  while (n > 0) {
    if (taken_ < buffered_) {
      out.push_back(static_cast<char>(buffer_[taken_++]));
      --n;
    } else if (!next_group()) {
      return status_;
    }
  }
  return Status::Ok;
}

size_t Base64Reader::max_remaining() const {
  return static_cast<size_t>(buffered_ - taken_) + (text_.size() - pos_ + 3) / 4 * 3;
}

}  // namespace hxs

// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/text_scanner.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.hpp"

namespace hxs {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

TextScanner::TextScanner(std::string file, std::string_view text, char comment)
    : file_(std::move(file)), text_(text), comment_(comment) {}

void TextScanner::skip_blanks() {
  const size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (is_blank(c)) {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_blanks();
  token_start_ = pos_;
  return pos_ >= text_.size();
}

std::string_view TextScanner::next_token(const char* what) {
  skip_blanks();
  token_start_ = pos_;
  if (pos_ >= text_.size()) fail(std::string("expected ") + what + ", found the end of the file (truncated?)");
  const size_t start = pos_;
  const size_t n = text_.size();
  while (pos_ < n && !is_blank(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::peek_token() {
  // Must not move pos_: in legacy VTK binary files the bytes after a header line are data,
  // and skipping "blanks" there would eat them.
  const size_t saved = pos_;
  skip_blanks();
  const size_t start = pos_;
  size_t end = pos_;
  while (end < text_.size() && !is_blank(text_[end])) ++end;
  pos_ = saved;
  return text_.substr(start, end - start);
}

int64_t TextScanner::next_int(const char* what) {
  std::string_view t = next_token(what);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  int64_t value = 0;
  const auto r = std::from_chars(first, last, value);
  if (r.ec == std::errc::result_out_of_range)
    fail(std::string("integer ") + quote_token(t) + " for " + what + " is out of range");
  if (r.ec != std::errc() || r.ptr != last)
    fail(std::string("expected an integer for ") + what + ", found " + quote_token(t));
  return value;
}

int64_t TextScanner::next_count(const char* what) {
  const int64_t value = next_int(what);
  if (value < 0) fail(std::string(what) + " is negative (" + std::to_string(value) + ")");
  return value;
}

double TextScanner::next_double(const char* what) {
  std::string_view t = next_token(what);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+') ++first;
  double value = 0;
  const auto r = std::from_chars(first, last, value, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    // from_chars reports overflow and underflow alike; an underflow is a legitimate tiny
    // number (strtod rounds it to 0 or a denormal), an overflow is not representable.
    const double v = std::strtod(std::string(first, last).c_str(), nullptr);
    if (std::isinf(v)) fail(std::string("number ") + quote_token(t) + " for " + what + " overflows a double");
    return v;
  }
  if (r.ec != std::errc() || r.ptr != last)
    fail(std::string("expected a number for ") + what + ", found " + quote_token(t));
  return value;
}

size_t TextScanner::token_offset(size_t start, int64_t index) {
  seek(start);
  for (int64_t i = 0; i < index && !at_end(); ++i) next_token("a token");
  at_end();
  return pos_;
}

std::string_view TextScanner::next_line() {
  token_start_ = pos_;
  const size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  size_t end = pos_;
  if (pos_ < text_.size()) ++pos_;
  if (end > start && text_[end - 1] == '\r') --end;
  return text_.substr(start, end - start);
}

void TextScanner::expect_end_of_line(const char* after_what) {
  const size_t n = text_.size();
  while (pos_ < n && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  if (pos_ < n && comment_ != '\0' && text_[pos_] == comment_)
    while (pos_ < n && text_[pos_] != '\n') ++pos_;
  if (pos_ < n && text_[pos_] != '\n') {
    token_start_ = pos_;
    fail(std::string("unexpected ") + quote_token(peek_token()) + " after " + after_what);
  }
  if (pos_ < n) ++pos_;
}

void TextScanner::skip_to_next_line(const char* after_what) {
  const size_t n = text_.size();
  while (pos_ < n && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  if (pos_ < n && text_[pos_] != '\n') {
    token_start_ = pos_;
    fail(std::string("unexpected ") + quote_token(peek_token()) + " after " + after_what);
  }
  if (pos_ < n) ++pos_;
}

std::string_view TextScanner::next_bytes(size_t n, const char* what) {
  token_start_ = pos_;
  if (n > remaining())
    fail(std::string(what) + " needs " + std::to_string(n) + " bytes but only " + std::to_string(remaining()) +
         " remain (truncated?)");
  const std::string_view out = text_.substr(pos_, n);
  pos_ += n;
  return out;
}

int64_t TextScanner::line_at(size_t offset) const {
  offset = std::min(offset, text_.size());
  // The end of a file that ends with a newline belongs to its last line, as an editor shows it.
  if (offset == text_.size() && offset > 0 && text_[offset - 1] == '\n') --offset;
  if (offset < counted_to_) {
    counted_to_ = 0;
    counted_lines_ = 1;
  }
  counted_lines_ += std::count(text_.begin() + static_cast<std::ptrdiff_t>(counted_to_),
                               text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  counted_to_ = offset;
  return counted_lines_;
}

std::string TextScanner::message(const std::string& problem) const { return message_at(token_start_, problem); }

std::string TextScanner::message_at(size_t offset, const std::string& problem) const {
  return file_ + ":" + std::to_string(line_at(offset)) + ": " + problem;
}

void TextScanner::fail(const std::string& problem) const { throw Error(ErrorCode::Format, message(problem)); }

void TextScanner::fail_at(size_t offset, const std::string& problem) const {
  throw Error(ErrorCode::Format, message_at(offset, problem));
}

void TextScanner::check_fits(int64_t count, int64_t min_bytes_each, const char* what) const {
  const int64_t left = static_cast<int64_t>(remaining());
  // Division instead of multiplication: count * min_bytes_each may overflow.
  if (count < 0 || (min_bytes_each > 0 && count > (left + min_bytes_each) / min_bytes_each))
    fail(std::string("declared ") + what + " count " + std::to_string(count) + " cannot fit in the " +
         std::to_string(left) + " bytes left in the file");
}

std::string quote_token(std::string_view token) {
  std::string out = "'";
  const size_t n = std::min<size_t>(token.size(), 40);
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > n) out += "...";
  out += "'";
  return out;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

}  // namespace hxs

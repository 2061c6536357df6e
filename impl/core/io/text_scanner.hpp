// SPDX-License-Identifier: BSD-3-Clause
// A bounded tokenizer over a whole file held in memory, shared by the hand-written readers
// (legacy VTK, MEDIT, OVM). Tokens are runs of non-whitespace; an optional comment character
// starts a comment that runs to the end of the line. Line numbers are not tracked while
// scanning (that would cost on every byte): they are counted from the buffer only when a
// message needs one, so the hot path is a pointer walk plus std::from_chars.
// Every failure throws Error(Format, "file:line: problem").
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hxs {

class TextScanner {
 public:
  /// `file` names the input in messages; `text` must outlive the scanner. `comment` is the
  /// comment character ('\0' for none); comments are recognised only where a token starts.
  TextScanner(std::string file, std::string_view text, char comment = '\0');

  const std::string& file() const { return file_; }
  std::string_view text() const { return text_; }
  size_t offset() const { return pos_; }
  size_t remaining() const { return text_.size() - pos_; }
  /// Continue scanning at `offset` (readers re-scan a section to find the line of an entry
  /// that failed a check made after the whole file was read).
  void seek(size_t offset) { pos_ = token_start_ = offset < text_.size() ? offset : text_.size(); }
  /// Offset of the `index`-th token (0-based) at or after `start`, or the end of the text.
  size_t token_offset(size_t start, int64_t index);

  /// Skips whitespace and comments; true if nothing but that is left.
  bool at_end();
  /// The next token (whitespace and comments skipped), or a Format error naming `what` at
  /// end of file.
  std::string_view next_token(const char* what);
  /// The next token without consuming anything; empty at end of file.
  std::string_view peek_token();
  /// A whole-token integer (optional sign); Format error otherwise.
  int64_t next_int(const char* what);
  /// A whole-token integer that must be >= 0.
  int64_t next_count(const char* what);
  /// A whole-token real number (optional sign, decimal or scientific, also nan/inf: callers
  /// decide whether those are allowed); Format error otherwise.
  double next_double(const char* what);
  /// Consumes the rest of the current line including its newline and returns it without
  /// the line break. Used for header lines whose content is free text.
  std::string_view next_line();
  /// Requires that only blanks (and a comment) remain on the current line, then consumes
  /// the newline. For line-structured formats (OVM), so that an entry with more values than
  /// it declares is refused instead of shifting every later entry.
  void expect_end_of_line(const char* after_what);
  /// Consumes the rest of the current line, which must be blank, including the newline;
  /// binary blocks of legacy VTK start right after it.
  void skip_to_next_line(const char* after_what);
  /// `n` raw bytes at the current position; Format error naming `what` if fewer remain.
  std::string_view next_bytes(size_t n, const char* what);

  /// Line (1-based) of a byte offset; counted on demand.
  int64_t line_at(size_t offset) const;
  /// Line of the most recent token (or of the current position before any token).
  int64_t line() const { return line_at(token_start_); }
  size_t token_start() const { return token_start_; }

  /// "file:line: problem" for the most recent token.
  std::string message(const std::string& problem) const;
  std::string message_at(size_t offset, const std::string& problem) const;
  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_at(size_t offset, const std::string& problem) const;

  /// Throws Format unless `count` entries of at least `min_bytes_each` bytes can still fit in
  /// the unread part of the file. Readers call it before allocating for a declared count, so
  /// an absurd header cannot exhaust memory.
  void check_fits(int64_t count, int64_t min_bytes_each, const char* what) const;

 private:
  void skip_blanks();
  std::string file_;
  std::string_view text_;
  size_t pos_ = 0;
  size_t token_start_ = 0;
  char comment_;
  // Line counting resumes from the last answer when offsets grow (messages and notes often
  // ask in file order).
  mutable size_t counted_to_ = 0;
  mutable int64_t counted_lines_ = 1;
};

/// Token shown in a message: printable ASCII, at most 40 characters.
std::string quote_token(std::string_view token);
/// Case-insensitive ASCII comparison.
bool iequals(std::string_view a, std::string_view b);

}  // namespace hxs

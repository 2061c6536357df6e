// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/text_scanner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/error.hpp"

namespace hxs {
namespace {

std::string failure(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Format);
    return e.what();
  }
  return "(no error)";
}

TEST(TextScanner, TokensSkipBlanksAndComments) {
  TextScanner s("f", "  alpha\tbeta # a comment\n\n# whole line\r\ngamma#not a comment start\n", '#');
  EXPECT_EQ(s.next_token("a"), "alpha");
  EXPECT_EQ(s.peek_token(), "beta");
  EXPECT_EQ(s.next_token("b"), "beta");
  EXPECT_EQ(s.next_token("c"), "gamma#not");  // comments start only where a token starts
  EXPECT_EQ(s.line(), 4);
  EXPECT_EQ(s.next_token("d"), "a");
  EXPECT_FALSE(s.at_end());
  EXPECT_EQ(s.next_token("e"), "comment");
  EXPECT_EQ(s.next_token("f"), "start");
  EXPECT_TRUE(s.at_end());
  EXPECT_EQ(failure([&] { s.next_token("more"); }), "f:4: expected more, found the end of the file (truncated?)");
}

TEST(TextScanner, PeekDoesNotMove) {
  TextScanner s("f", " \n 12 x");
  const size_t before = s.offset();
  EXPECT_EQ(s.peek_token(), "12");
  EXPECT_EQ(s.offset(), before);
  EXPECT_EQ(s.next_int("n"), 12);
}

TEST(TextScanner, Integers) {
  TextScanner s("f", "0 -7 +8 9223372036854775807 9223372036854775808 1.0 12x");
  EXPECT_EQ(s.next_int("a"), 0);
  EXPECT_EQ(s.next_int("a"), -7);
  EXPECT_EQ(s.next_int("a"), 8);
  EXPECT_EQ(s.next_int("a"), std::numeric_limits<int64_t>::max());
  EXPECT_NE(failure([&] { s.next_int("an id"); }).find("out of range"), std::string::npos);
  EXPECT_EQ(failure([&] { s.next_int("an id"); }), "f:1: expected an integer for an id, found '1.0'");
  EXPECT_EQ(failure([&] { s.next_int("an id"); }), "f:1: expected an integer for an id, found '12x'");
  TextScanner n("f", "-3");
  EXPECT_EQ(failure([&] { n.next_count("the count"); }), "f:1: the count is negative (-3)");
}

TEST(TextScanner, Doubles) {
  TextScanner s("f", "1 -2.5 +3e2 1E-3 4.9e-324 1e-400 nan -inf 1e400 0x1p3 1.0D+00 .5");
  EXPECT_EQ(s.next_double("x"), 1.0);
  EXPECT_EQ(s.next_double("x"), -2.5);
  EXPECT_EQ(s.next_double("x"), 300.0);
  EXPECT_EQ(s.next_double("x"), 1e-3);
  EXPECT_EQ(s.next_double("x"), 4.9e-324);  // denormal
  EXPECT_EQ(s.next_double("x"), 0.0);       // underflow rounds to 0, as strtod does
  EXPECT_TRUE(std::isnan(s.next_double("x")));
  EXPECT_EQ(s.next_double("x"), -std::numeric_limits<double>::infinity());
  EXPECT_NE(failure([&] { s.next_double("x"); }).find("overflows"), std::string::npos);
  EXPECT_NE(failure([&] { s.next_double("x"); }).find("'0x1p3'"), std::string::npos);
  EXPECT_NE(failure([&] { s.next_double("x"); }).find("'1.0D+00'"), std::string::npos);
  EXPECT_EQ(s.next_double("x"), 0.5);
}

TEST(TextScanner, DoublesReadBackWhatPercent17gWrote) {
  const double values[] = {0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-300, 123456789.123456789, -9.87654321e+200};
  for (const double v : values) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    TextScanner s("f", text);
    EXPECT_EQ(s.next_double("x"), v) << text;
  }
}

TEST(TextScanner, LinesAreCountedOnDemandInAnyOrder) {
  TextScanner s("f", "a\nb\n\nc\nd\n");
  EXPECT_EQ(s.line_at(0), 1);
  EXPECT_EQ(s.line_at(6), 4);
  EXPECT_EQ(s.line_at(2), 2);  // backwards
  EXPECT_EQ(s.line_at(10), 5);  // end of a file ending in a newline: its last line
  EXPECT_EQ(s.message_at(7, "boom"), "f:5: boom");
  TextScanner t("f", "a\nb");
  EXPECT_EQ(t.line_at(3), 2);
}

TEST(TextScanner, EndOfLineChecks) {
  TextScanner s("f", "1 2 # ok\n3 4 5\n6\n", '#');
  s.next_int("a");
  s.next_int("b");
  s.expect_end_of_line("b");
  s.next_int("c");
  s.next_int("d");
  EXPECT_EQ(failure([&] { s.expect_end_of_line("two values"); }), "f:2: unexpected '5' after two values");
}

TEST(TextScanner, NextLineAndBytes) {
  TextScanner s("f", "title line\r\nBIN\n\x01\x02\x03rest");
  EXPECT_EQ(s.next_line(), "title line");
  EXPECT_EQ(s.next_token("k"), "BIN");
  s.skip_to_next_line("BIN");
  EXPECT_EQ(s.next_bytes(3, "block"), std::string_view("\x01\x02\x03", 3));
  EXPECT_NE(failure([&] { s.next_bytes(5, "the block"); }).find("the block needs 5 bytes but only 4 remain"),
            std::string::npos);
}

TEST(TextScanner, DeclaredCountsMustFit) {
  TextScanner s("f", "0123456789");
  s.check_fits(5, 2, "entry");
  s.check_fits(0, 1000, "entry");
  EXPECT_NE(failure([&] { s.check_fits(7, 2, "entry"); }).find("declared entry count 7 cannot fit"), std::string::npos);
  EXPECT_NE(failure([&] { s.check_fits(std::numeric_limits<int64_t>::max(), 8, "entry"); }).find("cannot fit"),
            std::string::npos);
  EXPECT_NE(failure([&] { s.check_fits(-1, 1, "entry"); }).find("cannot fit"), std::string::npos);
}

TEST(TextScanner, TokenOffsetFindsTheNthToken) {
  TextScanner s("f", "a b\nc\n  d e");
  EXPECT_EQ(s.line_at(s.token_offset(0, 3)), 3);
  EXPECT_EQ(s.line_at(s.token_offset(2, 1)), 2);
  EXPECT_EQ(s.token_offset(0, 99), s.text().size());
}

TEST(TextScanner, QuoteAndCompare) {
  EXPECT_EQ(quote_token("abc"), "'abc'");
  EXPECT_EQ(quote_token(std::string_view("a\0b", 3)), "'a?b'");
  EXPECT_EQ(quote_token(std::string(50, 'x')), "'" + std::string(40, 'x') + "...'");
  EXPECT_TRUE(iequals("Hexahedra", "HEXAHEDRA"));
  EXPECT_FALSE(iequals("Hexahedra", "Hexahedr"));
  EXPECT_FALSE(iequals("a", "b"));
}

}  // namespace
}  // namespace hxs

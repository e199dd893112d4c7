// The UTF-8 check in front of the TOML reader (tools/harness/io/utf8_text.hpp) against the
// well-formedness table of the Unicode Standard (15.0, §3.9, Table 3-7), byte by byte.
#include <gtest/gtest.h>

#include <string>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/utf8_text.hpp"

namespace utf8_text_test {

using ttdyn::harness::first_invalid_utf8;
constexpr auto kOk = std::string_view::npos;

TEST(Utf8Text, AcceptsEveryWellFormedRangeOfTable3_7) {
  // One sequence from each row of Table 3-7, at both ends of its ranges.
  for (const char* s : {"a", "\x7f", "\xc2\x80", "\xdf\xbf", "\xe0\xa0\x80", "\xe0\xbf\xbf",
                        "\xe1\x80\x80", "\xec\xbf\xbf", "\xed\x80\x80", "\xed\x9f\xbf",
                        "\xee\x80\x80", "\xef\xbf\xbf", "\xf0\x90\x80\x80", "\xf0\xbf\xbf\xbf",
                        "\xf1\x80\x80\x80", "\xf3\xbf\xbf\xbf", "\xf4\x80\x80\x80", "\xf4\x8f\xbf\xbf"})
    EXPECT_EQ(first_invalid_utf8(s), kOk) << std::string(s).size() << " bytes";
  EXPECT_EQ(first_invalid_utf8("Φ_k = √(2/(ρI₀·l_r)), Δt ≤ 1.4e-5 s"), kOk);
}

TEST(Utf8Text, RefusesOverlongSurrogatesBeyondU10FFFFAndTruncations) {
  struct Case { std::string text; std::size_t at; };
  const Case cases[] = {
      {"ab\x80", 2},              // a lone continuation byte
      {"\xc0\xaf", 0},            // overlong '/' (C0, C1 never appear)
      {"x\xc1\xbf", 1},
      {"\xe0\x9f\xbf", 0},        // overlong three-byte form
      {"\xed\xa0\x80", 0},        // U+D800, a surrogate
      {"\xf0\x8f\xbf\xbf", 0},    // overlong four-byte form
      {"\xf4\x90\x80\x80", 0},    // U+110000
      {"\xf5\x80\x80\x80", 0},    // lead bytes F5–FF never appear
      {"ok \xe2\x82", 3},         // truncated at the end of the text
      {"\xe2\x28\xa1", 0},        // a non-continuation in the middle
      {"'qu# D\xeblibe'", 6},     // the fuzzer's input: a Latin-1 byte in a literal string
  };
  for (const auto& c : cases) EXPECT_EQ(first_invalid_utf8(c.text), c.at) << c.text.size();
}

TEST(Utf8Text, MessageNamesFileLineAndColumn) {
  try {
    ttdyn::harness::require_utf8("[case]\nid = 'a\xe9'\n", "case.toml");
    FAIL() << "expected a refusal";
  } catch (const ttdyn::harness::InputError& e) {
    EXPECT_STREQ(e.what(), "case.toml:2: not UTF-8 (byte 0xE9 at column 8): TOML files must be UTF-8 text");
  }
}

}  // namespace utf8_text_test

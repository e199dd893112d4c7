#include "tools/harness/io/utf8_text.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {

std::size_t first_invalid_utf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    // Lead byte → sequence length and the allowed range of the second byte (Table 3-7).
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;  // no surrogates
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;  // ≤ U+10FFFF
    else return i;
    if (i + len > n) return i;
    if (s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string_view::npos;
}

void require_utf8(std::string_view text, const std::string& name) {
  const std::size_t bad = first_invalid_utf8(text);
  if (bad == std::string_view::npos) return;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(bad), '\n');
  // The byte after the last newline before `bad` starts its line (npos: the first line).
  const std::size_t nl = bad == 0 ? std::string_view::npos : text.rfind('\n', bad - 1);
  const std::size_t column = bad - (nl == std::string_view::npos ? 0 : nl + 1) + 1;
  throw InputError(fmt::format("{}:{}: not UTF-8 (byte 0x{:02X} at column {}): TOML files must be "
                               "UTF-8 text",
                               name, line, static_cast<unsigned char>(text[bad]), column));
}

}  // namespace ttdyn::harness

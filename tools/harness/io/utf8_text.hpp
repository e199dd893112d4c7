#pragma once
// TOML files must be UTF-8 (TOML 1.0, "Spec"). The TOML reader (Debian's toml11 3.7) reads past
// the end of its buffer when it reports an invalid UTF-8 sequence inside a literal string — found
// by the case-file fuzz target (suites/fuzz/corpus/case_file/utf8-in-literal-string.toml) — so
// every TOML text is checked here first and refused with the line and byte that break it.
#include <cstddef>
#include <string>
#include <string_view>

namespace ttdyn::harness {

// Offset of the first byte that does not start or continue a well-formed UTF-8 sequence
// (Unicode 15, Table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF), or
// std::string_view::npos when the whole text is well formed.
std::size_t first_invalid_utf8(std::string_view text);

// Throws InputError "<name>:<line>: not UTF-8 (byte 0xNN at column C) …" (input_error.hpp).
void require_utf8(std::string_view text, const std::string& name);

}  // namespace ttdyn::harness

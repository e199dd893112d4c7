#pragma once
// Identifiers that come from files a pull request may change — case ids, variant names, channel
// names — become folder and file names and reach gnuplot scripts and HTML pages. They are held to
// a small alphabet so that no such string can climb out of a folder ("..", "/"), hide a command
// (backquotes, "$", quotes) or break a line. Each target still quotes what it writes
// (text_quoting.hpp): the alphabet is the first wall, the quoting the second.
#include <string>
#include <string_view>

namespace ttdyn::harness {

// Longest identifier accepted (a file name component must stay well under NAME_MAX = 255).
inline constexpr std::size_t max_identifier_length = 128;

// Case ids and variant names: [A-Za-z0-9][A-Za-z0-9_.+-]*, at most max_identifier_length
// characters, and no "..".
bool is_safe_identifier(std::string_view s);

// Channel names: the same, plus '@' (rail.L.z@ws1).
bool is_safe_channel_name(std::string_view s);

// Throws InputError "<where>: <what> '<s>' …" naming the rule when `s` is not a safe identifier
// (resp. channel name). `where` is the file:line: key of the value (input_error.hpp).
void require_safe_identifier(std::string_view s, const std::string& what, const std::string& where);
void require_safe_channel_name(std::string_view s, const std::string& where);

// `s` for a message: control characters (newline, NUL, …) and bytes ≥ 0x7f as \xNN, and cut to
// 80 characters with "…", so that an error about a hostile string is itself harmless.
std::string printable(std::string_view s);

}  // namespace ttdyn::harness

#include "tools/harness/io/identifier.hpp"

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

bool alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

bool safe(std::string_view s, std::string_view extra) {
  if (s.empty() || s.size() > max_identifier_length || !alnum(s.front())) return false;
  for (char c : s)
    if (!alnum(c) && extra.find(c) == std::string_view::npos) return false;
  return s.find("..") == std::string_view::npos;
}

constexpr std::string_view identifier_extra = "_.+-";
constexpr std::string_view channel_extra = "_.+-@";

}  // namespace

bool is_safe_identifier(std::string_view s) { return safe(s, identifier_extra); }
bool is_safe_channel_name(std::string_view s) { return safe(s, channel_extra); }

std::string printable(std::string_view s) {
  constexpr std::size_t shown = 80;
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < shown; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c >= 0x7f) out += fmt::format("\\x{:02x}", c);
    else out += static_cast<char>(c);
  }
  if (s.size() > shown) out += fmt::format("… ({} characters)", s.size());
  return out;
}

void require_safe_identifier(std::string_view s, const std::string& what, const std::string& where) {
  if (is_safe_identifier(s)) return;
  throw InputError(fmt::format(
      "{}: {} '{}' is not allowed: use letters, digits and _ . + - (starting with a letter or "
      "digit, no '..', at most {} characters); it names folders and files",
      where, what, printable(s), max_identifier_length));
}

void require_safe_channel_name(std::string_view s, const std::string& where) {
  if (is_safe_channel_name(s)) return;
  throw InputError(fmt::format(
      "{}: channel name '{}' is not allowed: use letters, digits and _ . + - @ (starting with a "
      "letter or digit, no '..', at most {} characters)",
      where, printable(s), max_identifier_length));
}

}  // namespace ttdyn::harness

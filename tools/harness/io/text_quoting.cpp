#include "tools/harness/io/text_quoting.hpp"

#include <stdexcept>

#include "tools/harness/io/utf8_text.hpp"

namespace ttdyn::harness {
namespace {

bool control(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f;
}

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// One ASCII character of well-formed UTF-8 text, escaped for XML.
void append_xml_ascii(char c, std::string& out) {
  switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    case '\'': out += "&apos;"; break;
    case '\t': out += "&#9;"; break;
    case '\n': out += "&#10;"; break;
    case '\r': out += "&#13;"; break;
    default:
      if (control(c)) out += kReplacement;
      else out += c;
  }
}

// Well-formed UTF-8 text, escaped for XML: multi-byte characters are kept but for the
// non-characters U+FFFE and U+FFFF (EF BF BE, EF BF BF), which XML 1.0 does not allow.
void append_xml_utf8(std::string_view s, std::string& out) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u < 0x80) {
      append_xml_ascii(s[i], out);
    } else if (u == 0xEF && i + 2 < s.size() && s[i + 1] == '\xBF' &&
               (s[i + 2] == '\xBE' || s[i + 2] == '\xBF')) {
      out += kReplacement;
      i += 2;
    } else {
      out += s[i];
    }
  }
}

}  // namespace

std::string xml_escaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  while (!s.empty()) {
    const std::size_t bad = first_invalid_utf8(s);
    append_xml_utf8(s.substr(0, bad), out);
    if (bad == std::string_view::npos) break;
    out += kReplacement;  // one per byte that starts no well-formed sequence
    s.remove_prefix(bad + 1);
  }
  return out;
}

std::string single_line(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (control(c)) c = ' ';
  return out;
}

std::string gnuplot_quoted(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else out += control(c) ? ' ' : c;
  }
  return out + "'";
}

std::string shell_quoted(std::string_view s) {
  if (s.find('\0') != std::string_view::npos)
    throw std::invalid_argument("shell_quoted: a NUL character cannot be passed to a shell");
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string html_escaped(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\t': case '\n': out += c; break;
      default:
        if (control(c)) out += kReplacement;
        else out += c;
    }
  }
  return out;
}

}  // namespace ttdyn::harness

#include "tools/harness/io/text_quoting.hpp"

#include <stdexcept>

namespace ttdyn::harness {
namespace {

bool control(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f;
}

}  // namespace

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
      default: out += control(c) ? std::string("\xEF\xBF\xBD") : std::string(1, c);
    }
  }
  return out;
}

}  // namespace ttdyn::harness

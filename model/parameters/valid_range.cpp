#include "model/parameters/valid_range.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

namespace ttdyn::parameters {
namespace {

std::string to_text(double v, std::chars_format format) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, format);
  return r.ec == std::errc() ? std::string(buffer, r.ptr) : std::string("?");
}

std::string bound_text(const char* op, double bound) {
  return std::string(op) + " " + shortest_text(bound);
}

}  // namespace

std::string shortest_text(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) return std::signbit(v) ? "-0" : "0";
  // The decimal exponent of the shortest round-trip digits decides the notation, as fmt's "{}"
  // does (exponent notation below 1e-4 and from 1e16 on), so that the model's messages print a
  // number exactly as the harness's do.
  const std::string scientific = to_text(v, std::chars_format::scientific);
  const int exponent = std::atoi(scientific.c_str() + scientific.find('e') + 1);
  if (exponent < -4 || exponent >= 16) return scientific;
  return to_text(v, std::chars_format::fixed);
}

std::optional<std::string> ValidRange::violation(double v) const {
  if (!std::isfinite(v)) return std::string("value must be finite");
  const std::string reason = why != nullptr ? std::string(" (") + why + ")" : std::string();
  if (min && (min_exclusive ? !(v > *min) : !(v >= *min)))
    return "value " + shortest_text(v) + " out of range: expected " +
           bound_text(min_exclusive ? ">" : ">=", *min) + reason;
  if (max && (max_exclusive ? !(v < *max) : !(v <= *max)))
    return "value " + shortest_text(v) + " out of range: expected " +
           bound_text(max_exclusive ? "<" : "<=", *max) + reason;
  return std::nullopt;
}

std::string ValidRange::text() const {
  std::string s;
  if (min) s = bound_text(min_exclusive ? ">" : ">=", *min);
  if (max) s += (s.empty() ? "" : " and ") + bound_text(max_exclusive ? "<" : "<=", *max);
  return s.empty() ? std::string("any finite value") : s;
}

}  // namespace ttdyn::parameters

#pragma once
// Channel-name patterns of case files (output.channels, the [metrics] requests): '*' matches any
// run of characters, dots included; every other character matches itself.
#include <string>

namespace ttdyn::harness {

// Iterative with one backtrack point (the last '*'), so a pattern from a case file costs
// O(|p|·|s|) at worst, never the exponential time of the recursive form.
inline bool glob_match(const char* p, const char* s) {
  const char* star = nullptr;    // position after the last '*' seen in p
  const char* resume = nullptr;  // where in s that '*' would next extend to
  while (*s) {
    if (*p == '*') {
      star = ++p;
      resume = s;
    } else if (*p == *s) {
      ++p;
      ++s;
    } else if (star) {
      p = star;
      s = ++resume;
    } else {
      return false;
    }
  }
  while (*p == '*') ++p;
  return *p == '\0';
}

inline bool glob_match(const std::string& pattern, const std::string& s) {
  return glob_match(pattern.c_str(), s.c_str());
}

}  // namespace ttdyn::harness

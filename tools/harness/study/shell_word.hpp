#pragma once
// A word of a command shown to the user to copy into a shell: as it is when it holds only
// characters no shell treats specially, else single-quoted (shell_quoted), so that the printed
// commands stay readable and still run as printed.
#include <string>
#include <string_view>

#include "tools/harness/io/text_quoting.hpp"

namespace ttdyn::harness::study {

inline std::string shell_word(std::string_view s) {
  const bool plain = !s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                       "0123456789_./:=@%+,-") == std::string_view::npos;
  return plain ? std::string(s) : shell_quoted(s);
}

}  // namespace ttdyn::harness::study

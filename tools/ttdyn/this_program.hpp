#pragma once
// The path of the running ttdyn executable, for the commands that run cases as processes of their
// own (`sweep run`, `paper`): argv[0] need not be a path.
#include <unistd.h>

#include <climits>
#include <string>

#include "tools/harness/input_error.hpp"

namespace ttdyn::cli {

inline std::string this_program() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw harness::InputError("cannot find this program (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace ttdyn::cli

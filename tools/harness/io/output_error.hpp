#pragma once
// An output that cannot be written (full disk, file-size limit, unwritable or missing folder, a
// path under a regular file): the message names the path and the system's reason. The ttdyn
// command maps it to exit code 2, like bad input: the user must fix the place, not the model.
#include <stdexcept>
#include <string>

namespace ttdyn::harness {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "cannot <what> <path>: <strerror(err)>", e.g. "cannot write out/series.csv: File too large".
std::string output_failure(const std::string& what, const std::string& path, int err);

// Creates `dir` and its parents (nothing when it exists); OutputError naming it on failure.
void create_output_folder(const std::string& dir);

// Removes the file `path` if it exists; OutputError naming it on failure.
void remove_output_file(const std::string& path);

}  // namespace ttdyn::harness

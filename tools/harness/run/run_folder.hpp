#pragma once
// A run folder as `ttdyn run` writes it (write_run_folder: run.toml, series.csv, metrics.csv) read
// back: whether it holds a current run of a case, and its provenance and tables.
//
// Current (the rule `sweep run` and `paper` reuse a folder by, and `golden update --from-runs`
// takes one by): all three files are there, run.toml says complete = true, and its case hash,
// resolved-parameter hash and git revision are those of the case as loaded now and of this
// program's source tree.
#include <string>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {

// "" when `folder` holds a current run of `c`; else why not, in words: missing (the folder or one
// of its files), incomplete (with run.toml's `stopped`), stale (which hash or the revision differs,
// both values named) or unreadable (run.toml's parse error).
std::string why_run_folder_is_not_current(const LoadedCase& c, const std::string& folder);

// run.toml's provenance and metrics.csv, and series.csv when `with_series` (otherwise the series
// is left empty and series.csv is not opened). Throws InputError naming the file when one cannot be
// read. Whether the folder is current is the caller's question (above).
RunOutput read_run_folder(const std::string& folder, bool with_series);

}  // namespace ttdyn::harness

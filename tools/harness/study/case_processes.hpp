#pragma once
// Runs cases as processes of their own: `ttdyn run SPEC --out FOLDER`, up to `jobs` at once, each
// printing into its log. A case whose folder is already complete, and was made by this revision
// from the same case file and resolved parameters, is reused instead (point_is_current). Used by
// `sweep run` (a sweep's points) and `paper` (every case behind the paper's figures).
//
// SIGINT/SIGTERM while processes run: the signal is passed to them, they stop and keep what they
// recorded (run.toml says complete = false), and Interrupted is thrown once all have ended; run
// again, only what did not finish runs.
#include <ostream>
#include <string>
#include <vector>

#include "tools/harness/case/case_file.hpp"

namespace ttdyn::harness::study {

struct CaseProcess {
  std::string spec;    // FILE or FILE@VARIANT
  std::string name;    // for the progress lines
  std::string folder;  // the run folder
  std::string log;     // what the run printed
  bool reused = false;
  int exit_code = 0;   // of its process (0 when reused)
  double wall_s = 0.0;
};

struct CaseProcessOptions {
  std::string program;              // the ttdyn executable
  std::vector<Override> overrides;  // passed to every run
  int jobs = 1;
  std::ostream* progress = nullptr;
  std::string label = "runs";       // the progress lines' prefix
};

// Loads and validates every case first (bad input stops before any runs), marks the current ones
// reused, and runs the others.
void run_case_processes(std::vector<CaseProcess>& runs, const CaseProcessOptions& options);

// Whether the run folder holds a complete run of `c` made by this revision
// (run/run_folder.hpp: why_run_folder_is_not_current says why not).
bool point_is_current(const LoadedCase& c, const std::string& folder);

}  // namespace ttdyn::harness::study

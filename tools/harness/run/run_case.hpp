#pragma once
// Runs a loaded case with the runner of its case.kind and writes/reads run folders.
#include <string>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness {

struct RunOptions {
  bool progress = false;  // progress line on stderr (only when it is a terminal)
  // > 0: a cost probe (the gate audit orders cases by it): the time loop stops after this many
  // steps and the run returns at once, without metrics or post-processing; info.steps is the
  // steps run, info.planned_steps those the case asks for. Never a result to judge or write.
  long probe_steps = 0;
};

// Builds the model of the case, runs it, and post-processes it. Throws InputError on bad input
// (including any key of the resolved tree that the runner did not read), RunAwayError or
// RunInterrupted (SIGINT/SIGTERM, io/interruption.hpp) with what was recorded up to then.
RunOutput run_case(const LoadedCase& c, const RunOptions& opt = {});

// Schema and parameter check only: reads every key, builds the model, checks Δt; no time loop.
void validate_case(const LoadedCase& c);

// Writes series.csv, metrics.csv and run.toml into dir (created), each atomically, run.toml last
// (and removed first). OutputError naming the file when one cannot be written (exit 2).
void write_run_folder(const RunOutput& run, const std::string& dir);

// The source tree's commit (12 hex digits), with "-dirty" appended when tracked files have
// uncommitted changes; "unknown" outside a git checkout. Read once per process.
std::string git_revision();

}  // namespace ttdyn::harness

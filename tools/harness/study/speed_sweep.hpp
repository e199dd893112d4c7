#pragma once
// Runs the points of a case's [sweep] (tools/harness/case/sweep_points.hpp) and merges their
// metrics into one table (docs/model.md §12).
//
// Layout under the sweep's folder <out>/<case-id>/:
//   <point>/          an ordinary run folder of CASE@<point> (run.toml, series.csv, metrics.csv)
//   <point>.log       what that run printed
//   sweep.csv         the merged table: one row per point and metric
//
// Each point runs as its own process (`ttdyn run CASE@<point> --out <point>/`), up to `jobs` at
// once. A point whose folder is complete (run.toml says complete = true) and was made by this
// revision from the same case file and resolved parameters is reused, not rerun: an interrupted
// sweep, run again, redoes only what it did not finish. The table is written from the point
// folders in point order, so it is byte-identical whatever `jobs` and whatever order the points
// finished in.
#include <ostream>
#include <string>
#include <vector>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/study/case_processes.hpp"

namespace ttdyn::harness::study {

struct SweepOptions {
  std::string case_path;            // the case file (without @)
  std::vector<Override> overrides;  // --set/--scale, passed to every point
  std::string out_root = "reports/out/sweeps";  // the sweep's folder is <out_root>/<case-id>/
  int jobs = 1;
  std::string program;              // the ttdyn executable that runs a point
  std::ostream* progress = nullptr;  // one line per point, and a summary
};

struct SweepPointRun {
  SweepPoint point;
  std::string folder, log;
  bool reused = false;
  int exit_code = 0;  // of its process (0 when reused)
  double wall_s = 0.0;
};

struct SweepRun {
  std::string case_id, folder, table;  // table: the path of sweep.csv ("" when not written)
  std::vector<SweepPointRun> points;
  bool complete() const;               // every point finished with exit code 0
};

// Throws InputError when the case has no [sweep] or a point does not validate; Interrupted when a
// signal arrives (the running points get it too and keep what they recorded, complete = false).
SweepRun run_sweep(const SweepOptions& options);

// The case with its overrides; InputError when it declares no [sweep].
LoadedCase load_sweep_case(const SweepOptions& options);

// Where the points of a sweep run (the layout above): shared by `sweep run`, `sweep point` (one
// point, e.g. a task of a job array) and `sweep list`, so that each finds what the others wrote.
struct SweepLayout {
  std::string folder;              // <out_root>/<case-id>/ (not created here)
  std::vector<CaseProcess> runs;   // one per point, in point order
};
SweepLayout sweep_layout(const SweepOptions& options, const LoadedCase& base);

// sweep.csv from the point folders (all must be complete): columns speed[km/h], cars, model (VTM
// for one car, TTM for a train), car (the car a metric belongs to: "carK." names; "-" for the
// others), metric (the name without the car), unit, value (%.10e). Returns its text.
std::string sweep_table(const LoadedCase& base, const std::string& folder);

}  // namespace ttdyn::harness::study

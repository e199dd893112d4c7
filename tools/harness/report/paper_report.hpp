#pragma once
// `ttdyn paper` (docs/model.md §12): every case behind the paper's figures and claims, run from
// scratch into <out>/paper/runs/<case-id>/ (a run already complete by this revision and
// parameters is reused: tools/harness/study/case_processes.hpp), and one page,
// <out>/paper/index.html, with each figure (PNG and SVG beside its .gp script and data), the
// claims tables, the cases and revision behind them, and the wall time of each part. The quick
// tier uses the quick variants; the full tier the full cases. A figure whose case does not exist
// yet is listed as such, never drawn from something else.
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ttdyn::harness::report {

struct PaperOptions {
  bool quick = false;
  int jobs = 1;
  std::string out_dir = "reports/out";  // the page is <out_dir>/paper/index.html
  std::string program;                  // the ttdyn executable that runs the cases
  std::ostream* progress = nullptr;
};

struct PaperResult {
  std::string index_html;
  std::vector<std::pair<std::string, double>> part_wall_s;  // part → wall time [s]
  std::size_t runs = 0, failed_runs = 0;
  bool complete() const { return failed_runs == 0; }
};

PaperResult build_paper(const PaperOptions& options);

}  // namespace ttdyn::harness::report

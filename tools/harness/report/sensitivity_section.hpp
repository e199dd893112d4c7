#pragma once
// The report's inter-car sensitivity table and figure (issue 16): shown when <out_dir>/sensitivity/
// holds the output of `ttdyn sensitivity` (tools/harness/study/ride_sensitivity.hpp). The study is
// not rerun by the report (16 train runs); its CSV names the case, the revision and the overrides
// it was made with, and the report quotes them.
#include <string>

#include "tools/harness/report/html_report.hpp"

namespace ttdyn::harness::report {

// A table (lateral and vertical band power 0.5–4 Hz with the ratio to the baseline, lateral and
// vertical Sperling, per run and car) and the figure; nothing when the folder holds no study.
Report sensitivity_section(const std::string& out_dir);

}  // namespace ttdyn::harness::report

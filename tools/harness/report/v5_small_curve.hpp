#pragma once
// The report's V5 section (paper Fig. 15, docs/model.md §9): the R 600 m curve at 80–120 km/h, VTM
// and the TTM's leading, middle and trailing cars (1, 4, 8): the vertical Sperling index per car
// (the largest over both bogie ends and all 5 s windows after the run-in) and the largest
// wheel-load reduction ΔP/P̄ over each car's wheelsets (20 Hz zero-phase), read from the folders of
// the sweep's points, and the paper's claims about them. Not rerun by the report.
#include <string>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// The V5 case the section reads: V5-full when all its points have folders, else V5-quick. Absent
// folders become notes naming the command that makes them.
Report v5_small_curve_section(const std::string& out_dir, const SeriesSource& source);

}  // namespace ttdyn::harness::report

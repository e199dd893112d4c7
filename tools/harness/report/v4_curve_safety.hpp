#pragma once
// The report's V4 section (paper Fig. 14, docs/model.md §9): running safety on the R 9000 m curve
// against speed, VTM and the TTM's leading, middle and trailing cars (1, 4, 8): the largest
// derailment coefficient Q/P and wheel-load reduction ΔP/P̄ over each car's wheelsets after the
// run-in (20 Hz zero-phase, docs/model.md §17), read from the folders of the sweep's points, and the
// paper's claims about them, each with our numbers and whether it holds. Not rerun by the report.
#include <string>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// The V4 case the section reads: V4-full when all its points have folders, else V4-quick. Absent
// folders become notes naming the command that makes them.
Report v4_curve_safety_section(const std::string& out_dir, const SeriesSource& source);

}  // namespace ttdyn::harness::report

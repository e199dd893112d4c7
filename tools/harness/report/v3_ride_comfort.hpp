#pragma once
// The report's V3 section (paper Fig. 13, docs/model.md §9): lateral and vertical Sperling index
// against speed, VTM and the TTM's leading, middle and trailing cars (1, 4, 8), from the golden
// folders of the sweep's points (golden/<case-id>@v<speed>-c<cars>/), and the paper's claims about
// them, each with our numbers and whether it holds. Not rerun by the report.
#include <string>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// The V3 case the section reads: V3-full when all its points have golden folders, else V3-quick.
// Absent folders become notes naming the command that makes them.
Report v3_ride_comfort_section(const std::string& out_dir, const SeriesSource& source);

}  // namespace ttdyn::harness::report

#pragma once
// The report's V2 section (paper Figs. 11–12, docs/model.md §9): car-body floor acceleration PSDs
// above bogie 1 (vertical, lateral) and the first left wheel's vertical and lateral force PSDs, log-log,
// VTM and the TTM's leading, middle and trailing cars (1, 4, 8), from the folders <case-id> (TTM)
// and <case-id>@vtm, and the paper's claims about them, each with our numbers and whether it holds.
// The figures' spectra are the Welch PSDs of the series with the settings of the case's
// [[metrics.psd]] requests; the claims compare the band levels those requests put in metrics.csv.
#include <string>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// The V2 case the section reads: V2-full when both its folders exist (and the source's full tier
// is asked for), else V2-quick. Absent folders become notes naming the command that makes them.
Report v2_spectra_section(const std::string& out_dir, const SeriesSource& source);

}  // namespace ttdyn::harness::report

#pragma once
// Convergence audit of V1 (issue 8; docs/model.md §8, §13): the peak wheelset displacements and wheel–rail
// forces of V1v-full and V1l-full (the paper's Δt = 1.4e−5 s, 420 m window, 1000 modes) against
// their `@dt-half` (Δt = 0.7e−5 s) and `@modes-2000` variants, from the golden series, as a
// table with a verdict: a peak that moves by more than 2 % is shown as not converged.
#include <string>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// Relative change of a peak that still counts as converged.
inline constexpr double kConvergedPeakChange = 0.02;

// The table (empty rows and a note naming the command when the golden folders are absent).
Report v1_convergence_section(const SeriesSource& source);

}  // namespace ttdyn::harness::report

#pragma once
// A report section over a VTM/TTM speed sweep (the paper's Figs. 13–15): one figure per metric
// against speed (VTM and the TTM's cars 1, 4, 8) and the paper's claims judged on the sweep's
// table (sweep_metrics.hpp). The V3, V4 and V5 sections differ only in what this spec holds.
#include <functional>
#include <string>
#include <vector>

#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"
#include "tools/harness/report/sweep_metrics.hpp"

namespace ttdyn::harness::report {

struct SweepPanel {
  std::string metric;        // metrics.csv name without "carK." ("sperling_lateral")
  std::string figure_name;   // file stem ("v3_sperling_lateral")
  std::string title;         // figure title, the case id is appended ("Lateral Sperling index …")
  std::string ylabel;
  std::string caption;       // "Fig. 13a: lateral Sperling index against speed"
};

struct SweepSectionSpec {
  std::string section;                // "V3": notes and the output folder's name (lower case)
  std::vector<std::string> case_ids;  // in order of preference: {"V3-full", "V3-quick"}
  std::string what;                   // what the metrics are, for every caption and claim note
  std::vector<SweepPanel> panels;
  std::string claims_title, claims_source;
  // The claims on the table; `provenance` names the case and its folders for each row's note.
  std::function<std::vector<ClaimRow>(const SweepMetrics&, const std::string& provenance)> claims;
};

// The section from the first of spec.case_ids whose points all have folders in `source`; else only
// notes naming the absent folders and the command that makes them.
Report sweep_section(const std::string& out_dir, const SeriesSource& source,
                     const SweepSectionSpec& spec);

// The claims' shared wording: "<speed> km/h: VTM …; TTM … / … / …" for every speed above
// `min_speed_kmh`, and whether `holds` is true at every speed.
std::string numbers_at_every_speed(const SweepMetrics& t, const std::string& metric,
                                   double min_speed_kmh = 0.0);
bool at_every_speed(const SweepMetrics& t,
                    const std::function<bool(double speed_kmh, const SweepModels&)>& holds);

}  // namespace ttdyn::harness::report

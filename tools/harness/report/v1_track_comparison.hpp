#pragma once
// The paper's verification case V1 in the report (paper §3, Figs. 9–10; docs/model.md §9): the car over
// the 20 m / 10 mm sine defect at 300 km/h on the flexible three-layer track against the equivalent
// single-layer track, drawn from the reviewed golden series of V1v-<tier>, V1l-<tier> and their
// `@equivalent` variants (the quick check asserts that a new run reproduces those series within
// their tolerances, so the figures are the model's current output), and the paper's two
// observations checked as claims:
//   Figs. 9a/10a: the flexible track's wheelset displacements are slightly larger;
//   Figs. 9b/10b: its wheel–rail forces are larger by about 10 %.
// Forces are compared raw and 30 Hz low-passed (zero-phase): the raw peaks of the single-period
// sine come from its slope jumps at both ends (docs/model.md §8) and are Δt-sensitive.
#include <string>
#include <vector>

#include "model/system/channel_table.hpp"
#include "tools/harness/report/html_report.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// What a claim compares, and what it takes to hold.
enum class ClaimKind {
  slightly_larger,        // 0 < flexible/equivalent − 1 ≤ 20 %  ("slightly larger")
  about_ten_percent_more  // 5 % ≤ flexible/equivalent − 1 ≤ 15 % ("about 10 %")
};

struct PeakQuantity {
  std::string label;                  // "wheelset 1 vertical displacement"
  std::vector<std::string> channels;  // the peak is taken over all of them
  std::string unit;                   // of the channels
  double low_pass_hz = 0.0;           // 0: raw
  ClaimKind kind = ClaimKind::slightly_larger;
};

// max over the channels and samples of |x|; after the zero-phase low-pass when asked, taken between
// the samples (model/metrics/sampled_peak.hpp). Throws
// std::out_of_range naming a missing channel.
double peak_magnitude(const system::ChannelTable& table, const PeakQuantity& q);

// true when the relative difference satisfies the claim kind.
bool claim_holds(ClaimKind kind, double relative_difference);

// One row: the peaks on both tracks, their relative difference and the verdict.
ClaimRow compare_peaks(const system::ChannelTable& flexible, const system::ChannelTable& equivalent,
                       const PeakQuantity& q, const std::string& case_label);

// The report fragment: Figs. 9a, 9b, 10a, 10b (written under <out_dir>/v1/) from the full tier's
// golden folders when they exist, else the quick tier's, and the claims table for every tier and
// defect variant found. Absent golden folders become notes naming the command that makes them.
Report v1_track_comparison_section(const std::string& out_dir, const SeriesSource& source);

}  // namespace ttdyn::harness::report

#pragma once
// A golden folder golden/<case-id>/ = manifest.toml + series.csv + metrics.csv (docs/model.md §11),
// or manifest.toml + metrics.csv for a metrics-only folder (GoldenSeries below):
// reading it, comparing a new run against it, and writing it (`ttdyn golden update`).
//
// Default tolerances: what a channel of series.csv or a metric of metrics.csv is gated by when the
// manifest does not list it, computed by the reader from the golden values as stored (decided here,
// justified; tools/harness/golden/README.md says the same for reviewers):
//   * the abscissa (first column, t[s]): max-abs 1e-6 × the sample interval + 1e-10 × max|t| —
//     the time grid is n·Δt·decimation and must not move at all; the second term covers the
//     %.10e rounding of the golden CSV (5e-11 relative) with a factor 2 of margin.
//   * a channel that is identically zero in the golden run: max-abs 1e-12 (channel units) — a
//     relative norm is undefined there, and any physical departure from zero exceeds 1e-12 m, N,
//     m/s².
//   * a channel whose golden peak stays below its unit's round-off floor (round_off_floor: 1e-9 m
//     or rad, 1e-7 m/s or rad/s, 1e-5 m/s² or rad/s², 1e-3 N or N·m): max-abs at that floor. Such a
//     channel is zero by symmetry (lateral motion under a vertical defect) and carries only
//     round-off (≈1e-12 m), whose relative change under any refactoring is O(1); the floor is
//     orders below every physical response the cases produce (µm, m/s² × 1e-3, N).
//   * every other channel: rms-rel 1e-6. Why this value: the golden CSV is %.10e, so reading it back
//     costs at most 5e-11 relative per sample; a rebuild with the same compiler is bit-identical
//     (the house determinism rule), and a change of optimisation flags (FMA contraction, -O2/-O3)
//     perturbs each operation by ~1e-16 which a stable, damped model carries to ≲1e-10 over 1e5
//     steps. 1e-6 is four orders above both. A 1 % change of a stiffness or mass moves a natural
//     frequency by ≈0.5 % and the response amplitude and phase by 1e-3…1e-2 relative, three to four
//     orders above 1e-6, so the gate catches it. Cases with chaotic or strongly nonlinear response
//     (flange contact, long random-track runs) may need a looser tolerance or a correlation /
//     band-db norm: an override in the manifest, with its reason, which the update keeps.
//   * scalar metrics: abs 1e-12 + rel 1e-6 × |golden|, for the same reasons, the abs term raised
//     to the unit's round-off floor above, and for a dimensionless index (unit "-": Q/P, ΔP/P̄, a
//     Sperling W) to 1e-9 — an index that is zero by symmetry (ΔP/P̄ on the symmetric V1v, 5e-11)
//     holds only round-off, which a change of the contact's last digits moves by O(1) of itself;
//     1e-9 is 1e-9 of the 0.8 limit of Q/P and ΔP/P̄, far below any physical change — except a solver's
//     leftover residual (a metric named "…residual"): abs max(1e-6, 10 × |golden|), rel 0. It is a
//     convergence diagnostic whose bound the analytic tests assert (≤ 1e-6 of a weight), not a
//     result, and it moves with round-off by O(1) of itself. A level in dB (a PSD band level or
//     peak): abs 10·log10(1 + 1e-6) = 4.3e-6 dB, rel 0 — the 1e-6 relative tolerance applied to the
//     power the level stands for; a relative tolerance on the dB number itself would tighten
//     without bound as a level nears the arbitrary 0 dB reference (a band at 0.11 dB was held to
//     1.1e-7 dB, the size of a summation-order change of 3e-8 in its power).
#include <string>
#include <vector>

#include "model/system/channel_table.hpp"
#include "tools/harness/golden/manifest.hpp"
#include "tools/harness/golden/norms.hpp"
#include "tools/harness/run/run_output.hpp"

namespace ttdyn::harness::golden {

inline constexpr double default_rms_rel = 1e-6;
inline constexpr double default_zero_channel_abs = 1e-12;
inline constexpr double default_abscissa_fraction = 1e-6;  // of the sample interval
inline constexpr double default_metric_abs = 1e-12;
inline constexpr double default_metric_rel = 1e-6;
inline constexpr double default_residual_abs = 1e-6;
inline constexpr double default_index_abs = 1e-9;  // a dimensionless metric's round-off floor

// The default tolerance of a metric in dB (see above).
double default_level_abs_db();
// The round-off floor of a channel unit (0 for units without one): see the defaults above.
double round_off_floor(const std::string& unit);
// Default tolerance of channel `index` of `series` (index 0: the abscissa), from its values.
ChannelTolerance default_channel_tolerance(const system::ChannelTable& series, std::size_t index);
// Default tolerance of a metric without one (see above); `unit` as in its metrics.csv header.
MetricTolerance default_metric_tolerance(const std::string& name, const std::string& unit,
                                         double golden_value);

struct GoldenFolder {
  std::string dir;
  GoldenManifest manifest;
  system::ChannelTable series;   // channels[0] is the abscissa
  system::ChannelTable metrics;  // one row
  // What the gate checks, in series / metrics.csv order: every channel by its overrides in the
  // manifest or else by its default, every metric likewise (set by read_golden).
  std::vector<ChannelTolerance> channel_checks;
  std::vector<MetricTolerance> metric_checks;
};

// Folder of a case inside a golden root: <root>/<case-id>.
std::string golden_dir(const std::string& golden_root, const std::string& case_id);

// Reads a golden folder and works out its checks; throws InputError (file:line: key) when it is
// missing or inconsistent (a manifest channel that series.csv does not have, a manifest metric
// that metrics.csv does not have, a metrics.csv with more than one row).
GoldenFolder read_golden(const std::string& dir);

struct Comparison {
  std::vector<CheckResult> checks;
  std::vector<std::string> notes;  // what was not compared and why (never a failure)
  bool passed() const;
  std::size_t failures() const;
};

// The checks of a folder, one line each, saying which are defaults and why the others are not:
// "channel <name> <norm> <tolerance> default" or "… override: <reason>", then "metric <name> abs
// <a> rel <r> default|override: <reason>"; numbers in their shortest exact form.
std::string checks_text(const GoldenFolder& golden);

// Every check of the folder (channel_checks, metric_checks) against the new run. A channel or
// metric the new run lacks, a unit change, a length mismatch or a NaN is a failed check with its
// message.
Comparison compare_with_golden(const GoldenFolder& golden, const RunOutput& run);

// The manifest `golden update` writes for `run`: provenance from run.info and the current date,
// and the overrides of `previous` (with their reasons) for every channel / metric that still
// exists — but not an override that now equals the default computed from `run`, which is dropped.
// Nothing else: every other channel and metric is gated at its default.
GoldenManifest make_manifest(const RunOutput& run, const GoldenManifest* previous);
// Appends to `into` the overrides of `previous` that a folder of these series and metrics keeps
// (the rule of make_manifest, with the defaults computed from `series` and `metrics`).
void keep_overrides(const GoldenManifest& previous, const system::ChannelTable& series,
                    const system::ChannelTable& metrics, GoldenManifest& into);

// What a golden folder keeps besides metrics.csv and the manifest: series.csv (the default), or
// nothing (a case's [golden] series = false, case_file.hpp: the full sweeps, whose series are MBs
// per point). A metrics-only folder's manifest says `series = false`, and the gate compares its
// metrics alone.
enum class GoldenSeries { kept, left_out };

// Writes <root>/<case-id>/ anew, keeping the overrides of the folder it replaces with the defaults
// judged from the series as written to the CSV (as the reader computes them). The folder is assembled under a temporary name and swapped into
// place as a whole (io/atomic_folder.hpp), so an interrupted or failed update (OutputError: full
// disk, unwritable root) leaves either the old or the new folder, never a mix. Returns its path.
std::string write_golden_folder(const RunOutput& run, const std::string& golden_root,
                                GoldenSeries series = GoldenSeries::kept);

}  // namespace ttdyn::harness::golden

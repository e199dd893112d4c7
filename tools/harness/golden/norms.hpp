#pragma once
// Comparison norms of the golden gate (docs/model.md §11) and the result of one check.
//
// Each channel of a golden folder carries one or more (norm, tolerance) pairs in its manifest.
// With g = golden samples, n = new samples, d = n − g:
//   max-abs      max |d|                                           (channel units)
//   max-rel      max |d| / |g| over the significant range, i.e. the samples where
//                |g| ≥ significant · max|g| (default 0.1: zero crossings, where a relative error
//                is meaningless, are left out)                       (dimensionless)
//   rms          sqrt(mean d²)                                      (channel units)
//   rms-rel      rms(d) / rms(g)                                    (dimensionless)
//   correlation  1 − ρ(g, n), ρ = Pearson correlation               (dimensionless)
//   band-db      max over the stated bands of |10·log10(P_new / P_golden)|, P = Σ value over the
//                samples whose abscissa lies in [lo, hi) — for power spectra (PSD) whose
//                abscissa is frequency                               (dB)
// A check passes when its value is finite and ≤ the tolerance. Scalar metrics pass when
// |n − g| ≤ abs + rel·|g| (the numpy.isclose form, so a zero golden metric is still checkable).
//
// The worst sample reported is the one with the largest |d| (for max-rel: the largest relative
// error inside the significant range; for band-db: the worst band, reported by its centre and
// both band powers), so a failure message says where and by how much, as Drake's
// CompareMatrices does.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ttdyn::harness::golden {

enum class Norm { max_abs, max_rel, rms, rms_rel, correlation, band_db };

std::string_view norm_name(Norm n);
std::optional<Norm> parse_norm(std::string_view text);
// "max-abs, max-rel, rms, rms-rel, correlation, band-db" (for messages).
std::string norm_names();

struct ChannelTolerance {
  std::string channel;  // channel name without unit
  Norm norm = Norm::rms_rel;
  double tolerance = 0.0;
  double significant = 0.1;                     // max-rel only: fraction of the golden peak
  std::vector<std::pair<double, double>> bands;  // band-db only: [lo, hi) in abscissa units
};

struct MetricTolerance {
  std::string name;  // metric name without unit
  double abs = 0.0;  // metric units
  double rel = 0.0;  // fraction of |golden|
};

// One row of the gate's verdict.
struct CheckResult {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::string case_id;
  std::string channel;   // channel or metric name (without unit)
  std::string unit;
  std::string norm;      // a norm name, "abs+rel" for metrics, or what could not be compared
  double value = nan;    // the norm's value (NaN when it could not be computed)
  double tolerance = nan;
  bool pass = false;
  long worst_index = -1;  // sample index of the worst sample (-1 when none)
  std::string abscissa_name;  // "t[s]", "f[Hz]"
  double abscissa = nan, golden_value = nan, new_value = nan;
  std::string message;   // one line, self-contained
  bool is_metric = false;
};

// Compares one channel. x is the table's abscissa (used to report the worst sample and for
// band-db); g and n are the golden and new samples. Never throws on bad data: a length mismatch,
// a NaN or an empty channel gives a failed result with a message that says so.
CheckResult compare_channel(const ChannelTolerance& tol, const std::string& case_id,
                            const std::string& unit, const std::string& abscissa_name,
                            const std::vector<double>& x, const std::vector<double>& g,
                            const std::vector<double>& n);

CheckResult compare_metric(const MetricTolerance& tol, const std::string& case_id,
                           const std::string& unit, double g, double n);

// A failed result for a channel or metric that the new run does not have.
CheckResult missing_result(const std::string& case_id, const std::string& name,
                           const std::string& unit, bool is_metric);

}  // namespace ttdyn::harness::golden

#pragma once
// Figure builders for the evaluation metrics (docs/model.md §9; Figs. 11–15 of the paper): a PSD on log–log
// axes, and a metric (Sperling index, Q/P, ΔP/P̄) against speed with an optional limit line. They
// only build ttdyn::harness::Figure values; write_figure() (figure.hpp) draws them.
#include <optional>
#include <string>
#include <vector>

#include "model/metrics/spectrum.hpp"
#include "tools/harness/report/figure.hpp"

namespace ttdyn::harness {

struct NamedSpectrum {
  std::string title;                 // legend entry, e.g. "TTM leading car"
  const metrics::Spectrum* psd = nullptr;
};

// Log–log PSD figure. Lines at f ≤ 0 or with a density ≤ 0 cannot be drawn on log axes and are left
// out; so are lines outside [f_min, f_max] when those are given (> 0).
// Throws std::invalid_argument for an invalid name ([A-Za-z0-9_.-]+) or a null spectrum.
Figure psd_figure(const std::string& name, const std::string& title, const std::string& xlabel,
                  const std::string& ylabel, const std::vector<NamedSpectrum>& spectra,
                  double f_min = 0.0, double f_max = 0.0);

struct MetricSeries {
  std::string title;                 // e.g. "VTM", "TTM middle car"
  std::vector<double> speed_kmh;
  std::vector<double> value;
};

// Metric against speed (linear axes, points joined), one series per model/car, plus an optional
// horizontal limit line (e.g. 0.8 for Q/P and ΔP/P̄, 2.5 for a Sperling "good" limit) drawn over
// the speed range of the data. Throws std::invalid_argument for an invalid name, mismatched series
// lengths, or no data.
Figure metric_vs_speed_figure(const std::string& name, const std::string& title, const std::string& ylabel,
                              const std::vector<MetricSeries>& series,
                              std::optional<double> limit = std::nullopt,
                              const std::string& limit_title = "limit");

}  // namespace ttdyn::harness

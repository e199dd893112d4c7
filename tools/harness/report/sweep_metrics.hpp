#pragma once
// The per-car metrics of a VTM/TTM speed sweep (the paper's Figs. 13–15, docs/model.md §9), read
// from the folders of its points (golden or paper run, series_source.hpp): for every speed the VTM
// (a 1-car point) and the TTM's leading, middle and trailing cars (1, 4, 8 of an 8-car point).
// Shared by the report's sections of V3, V4 and V5, with the speed figure they all draw.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/report/compared_models.hpp"
#include "tools/harness/report/figure.hpp"
#include "tools/harness/report/series_source.hpp"

namespace ttdyn::harness::report {

// model → metric (without its "carK." prefix) → value, at one speed
using SweepModels = std::map<int, std::map<std::string, double>>;
// speed [km/h] → model → metric → value
using SweepMetrics = std::map<double, SweepModels>;

// Reads `metrics` (e.g. "sperling_lateral": metrics.csv's "car<k>.sperling_lateral") of every point
// of the sweep case `base`. Nothing, with a note naming the folder and the command that makes it,
// when a point's folder is absent or a speed lacks the VTM or the 8-car TTM; a metric absent from a
// folder reads as NaN.
std::optional<SweepMetrics> read_sweep_metrics(const LoadedCase& base, const SeriesSource& source,
                                               const std::vector<std::string>& metrics,
                                               const std::string& section,
                                               std::vector<std::string>& notes);

// The first of `case_ids` (e.g. {"V3-full", "V3-quick"}) whose case file exists in the tiers the
// source looks at and whose points are all there, with its table; notes for those passed over.
struct SweepSource {
  LoadedCase base;
  SweepMetrics table;
};
std::optional<SweepSource> first_complete_sweep(const std::vector<std::string>& case_ids,
                                                const SeriesSource& source,
                                                const std::vector<std::string>& metrics,
                                                const std::string& section,
                                                std::vector<std::string>& notes);

// One line per model (VTM, TTM cars 1, 4, 8) of `metric` against speed.
Figure sweep_speed_figure(const SweepMetrics& t, const std::string& metric, const std::string& name,
                          const std::string& title, const std::string& ylabel);

// "VTM 1.53; TTM 1.55 / 1.72 / 1.73" for one speed's models.
std::string vtm_and_ttm_numbers(const SweepModels& models, const std::string& metric);

}  // namespace ttdyn::harness::report

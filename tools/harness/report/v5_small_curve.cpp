#include "tools/harness/report/v5_small_curve.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "tools/harness/report/sweep_section.hpp"

namespace ttdyn::harness::report {
// Named, not anonymous: the harness is built one unity translation unit per folder.
namespace v5_claims {

const std::string kVertical = "sperling_vertical", kDPP = "dP_over_P_max";
// "Approach 1": at the highest speed the largest ΔP/P̄ of the models at least 0.9, i.e. a wheel
// carries at most 10 % of the wheelset's mean wheel load (the paper: the low-rail wheels lose
// contact).
constexpr double kNearlyUnloaded = 0.9;

double at(const SweepModels& m, int model, const std::string& metric) {
  return m.at(model).at(metric);
}

// The spread of the vertical index over the VTM and the TTM's cars 1, 4, 8 at one speed.
double vertical_spread(const SweepModels& m) {
  const double w[4] = {at(m, kVtm, kVertical), at(m, 1, kVertical), at(m, 4, kVertical),
                       at(m, 8, kVertical)};
  return *std::max_element(w, w + 4) - *std::min_element(w, w + 4);
}

bool unloading_grows(const SweepMetrics& t) {
  const SweepModels &lo = t.begin()->second, &hi = t.rbegin()->second;
  for (int key : {kVtm, kTtmCars[0], kTtmCars[1], kTtmCars[2]})
    if (!(at(hi, key, kDPP) > at(lo, key, kDPP))) return false;
  return t.size() > 1;
}

double largest_unloading(const SweepModels& m) {
  return std::max({at(m, kVtm, kDPP), at(m, 1, kDPP), at(m, 4, kDPP), at(m, 8, kDPP)});
}

std::vector<ClaimRow> claims(const SweepMetrics& t, const std::string& provenance) {
  std::vector<ClaimRow> rows;
  const double lo_v = t.begin()->first, hi_v = t.rbegin()->first;
  const double s_lo = vertical_spread(t.begin()->second), s_hi = vertical_spread(t.rbegin()->second);
  rows.push_back({"On the 600 m curve the differences of the vertical comfort indices grow with speed",
                  "grow",
                  fmt::format("spread {:.3f} at {:g} km/h, {:.3f} at {:g} km/h ({})", s_lo, lo_v,
                              s_hi, hi_v, numbers_at_every_speed(t, kVertical)),
                  t.size() > 1 && s_hi > s_lo,
                  fmt::format("the spread (largest minus smallest) of the VTM's and the TTM cars "
                              "1 / 4 / 8's vertical Sperling indices; {}", provenance)});
  const double top = largest_unloading(t.rbegin()->second);
  rows.push_back({"The wheel-load reductions approach 1 with increasing speed",
                  "→ 1", numbers_at_every_speed(t, kDPP),
                  unloading_grows(t) && top >= kNearlyUnloaded,
                  fmt::format("every model's ΔP/P̄ larger at {:g} than at {:g} km/h, and the largest "
                              "at {:g} km/h at least {} (it is {:.3f}); {}",
                              hi_v, lo_v, hi_v, kNearlyUnloaded, top, provenance)});
  return rows;
}

}  // namespace v5_claims

Report v5_small_curve_section(const std::string& out_dir, const SeriesSource& source) {
  using namespace v5_claims;
  SweepSectionSpec spec;
  spec.section = "V5";
  spec.case_ids = {"V5-full", "V5-quick"};
  spec.what =
      "the vertical Sperling index per car (the largest over both bogie ends and all 5 s windows "
      "after the run-in) and the largest ΔP/P̄ over each car's wheelsets (20 Hz zero-phase), from "
      "the anti-aliased series";
  spec.panels = {{kVertical, "v5_sperling_vertical", "Vertical Sperling index against speed, R 600 m",
                  "W_vert", "Fig. 15a: vertical Sperling index against speed on the 600 m curve"},
                 {kDPP, "v5_dP_over_P_max", "Wheel-load reduction ΔP/P̄ against speed, R 600 m",
                  "ΔP/P̄", "Fig. 15b: wheel-load reduction against speed on the 600 m curve"}};
  spec.claims_title = "V5 (Fig. 15): the 600 m curve, VTM and TTM";
  spec.claims_source = "the paper §4 (Fig. 15) and its conclusions";
  spec.claims = claims;
  return sweep_section(out_dir, source, spec);
}

}  // namespace ttdyn::harness::report

#include "tools/harness/report/v4_curve_safety.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "tools/harness/report/sweep_section.hpp"

namespace ttdyn::harness::report {
// Named, not anonymous: the harness is built one unity translation unit per folder.
namespace v4_claims {

const std::string kQP = "Q_over_P_max", kDPP = "dP_over_P_max";
// "Far above": the VTM's Q/P at least 20 % above every TTM car's (the paper's Fig. 14 shows the
// VTM's curve well clear of the three cars'; a smaller margin is within what our estimated
// inter-car parameters move, §5).
constexpr double kFarAbove = 0.20;
// "Close" between the models: every TTM car within 10 % of the VTM's ΔP/P̄.
constexpr double kCloseTolerance = 0.10;
// The paper: ΔP/P̄ exceeds its 0.8 limit beyond 350 km/h.
constexpr double kUnloadingLimit = 0.8;
constexpr double kBeyondSpeedKmh = 350.0;

double at(const SweepModels& m, int model, const std::string& metric) {
  return m.at(model).at(metric);
}

bool vtm_far_above(double, const SweepModels& m) {
  for (int k : kTtmCars)
    if (!(at(m, kVtm, kQP) >= (1.0 + kFarAbove) * at(m, k, kQP))) return false;
  return true;
}

bool middle_car_lowest(double, const SweepModels& m) {
  return at(m, 4, kQP) < at(m, 1, kQP) && at(m, 4, kQP) < at(m, 8, kQP);
}

bool unloading_close(double, const SweepModels& m) {
  for (int k : kTtmCars)
    if (!(std::abs(at(m, k, kDPP) - at(m, kVtm, kDPP)) <= kCloseTolerance * at(m, kVtm, kDPP)))
      return false;
  return true;
}

// The paper's "maximum wheel loading reduction": the largest over the models at that speed.
bool unloading_beyond_limit(double v, const SweepModels& m) {
  if (v <= kBeyondSpeedKmh) return true;
  double largest = 0.0;
  for (int key : {kVtm, kTtmCars[0], kTtmCars[1], kTtmCars[2]})
    largest = std::max(largest, at(m, key, kDPP));
  return largest > kUnloadingLimit;
}

// Both indices of every model larger at the highest speed than at the lowest.
bool both_grow_with_speed(const SweepMetrics& t) {
  const SweepModels &lo = t.begin()->second, &hi = t.rbegin()->second;
  for (int key : {kVtm, kTtmCars[0], kTtmCars[1], kTtmCars[2]})
    for (const std::string* metric : {&kQP, &kDPP})
      if (!(at(hi, key, *metric) > at(lo, key, *metric))) return false;
  return t.size() > 1;
}

// The VTM's Q/P above the TTM's largest car.
double qp_gap(const SweepModels& m) {
  return at(m, kVtm, kQP) - std::max({at(m, 1, kQP), at(m, 4, kQP), at(m, 8, kQP)});
}

std::vector<ClaimRow> claims(const SweepMetrics& t, const std::string& provenance) {
  const std::string cars = "TTM cars 1 / 4 / 8 (leading / middle / trailing)";
  std::vector<ClaimRow> rows;
  rows.push_back({"On the 9000 m curve the derailment coefficient of the VTM is far above the TTM's",
                  "VTM ≫ TTM", numbers_at_every_speed(t, kQP), at_every_speed(t, vtm_far_above),
                  fmt::format("holds when the VTM's Q/P is at least {:.0f} % above each of {} at "
                              "every speed; {}", 100 * kFarAbove, cars, provenance)});
  rows.push_back({"The derailment coefficient and the wheel-load reduction increase with speed",
                  "increase", numbers_at_every_speed(t, kQP) + " (Q/P); " +
                                  numbers_at_every_speed(t, kDPP) + " (ΔP/P̄)",
                  both_grow_with_speed(t),
                  fmt::format("every model's Q/P and ΔP/P̄ larger at {:g} than at {:g} km/h; {}",
                              t.rbegin()->first, t.begin()->first, provenance)});
  const double gap_lo = qp_gap(t.begin()->second), gap_hi = qp_gap(t.rbegin()->second);
  rows.push_back({"The difference of the derailment coefficients between the models grows with speed",
                  "grows",
                  fmt::format("{:+.3f} at {:g} km/h, {:+.3f} at {:g} km/h", gap_lo, t.begin()->first,
                              gap_hi, t.rbegin()->first),
                  t.size() > 1 && gap_hi > gap_lo && gap_hi > 0.0,
                  fmt::format("the VTM's Q/P minus the largest of {}; {}", cars, provenance)});
  rows.push_back({"The middle car has the lowest derailment coefficient of the train",
                  "car 4 lowest", numbers_at_every_speed(t, kQP),
                  at_every_speed(t, middle_car_lowest),
                  fmt::format("at every speed, among {}; {}", cars, provenance)});
  rows.push_back({"The wheel-load reduction is close between VTM and TTM", "close",
                  numbers_at_every_speed(t, kDPP), at_every_speed(t, unloading_close),
                  fmt::format("holds when every TTM car is within {:.0f} % of the VTM at every "
                              "speed; {}", 100 * kCloseTolerance, provenance)});
  if (t.rbegin()->first > kBeyondSpeedKmh)
    rows.push_back(
        {"Beyond 350 km/h the largest wheel-load reduction exceeds 0.8", "> 0.8",
         numbers_at_every_speed(t, kDPP, kBeyondSpeedKmh), at_every_speed(t, unloading_beyond_limit),
         fmt::format("the largest of the models above {} at every speed above {:g} km/h. The cant "
                     "deficiency at "
                     "400 km/h is only 85 mm, so the paper's values must come from its measured "
                     "track's dynamics; ours is synthesized from the spectrum; {}",
                     kUnloadingLimit, kBeyondSpeedKmh, provenance)});
  return rows;
}

}  // namespace v4_claims

Report v4_curve_safety_section(const std::string& out_dir, const SeriesSource& source) {
  using namespace v4_claims;
  SweepSectionSpec spec;
  spec.section = "V4";
  spec.case_ids = {"V4-full", "V4-quick"};
  spec.what =
      "the largest over each car's wheelsets after the run-in, 20 Hz zero-phase from the "
      "anti-aliased series (the unfiltered maxima of every solver step are beside them in "
      "metrics.csv)";
  spec.panels = {{kQP, "v4_Q_over_P_max", "Derailment coefficient Q/P against speed, R 9000 m",
                  "Q/P", "Fig. 14a: derailment coefficient against speed on the 9000 m curve"},
                 {kDPP, "v4_dP_over_P_max", "Wheel-load reduction ΔP/P̄ against speed, R 9000 m",
                  "ΔP/P̄", "Fig. 14b: wheel-load reduction against speed on the 9000 m curve"}};
  spec.claims_title = "V4 (Fig. 14): running safety on the 9000 m curve, VTM and TTM";
  spec.claims_source = "the paper §4 (Fig. 14) and its conclusions";
  spec.claims = claims;
  return sweep_section(out_dir, source, spec);
}

}  // namespace ttdyn::harness::report

#include "tools/harness/report/v3_ride_comfort.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "tools/harness/case/case_file.hpp"
#include "tools/harness/report/sweep_section.hpp"

namespace ttdyn::harness::report {
// Named, not anonymous: the harness is built one unity translation unit per folder.
namespace v3_claims {

// The paper's Fig. 13 at 400 km/h (lateral): VTM 2.53; TTM leading, middle, trailing 2.42, 2.28, 2.32.
constexpr double kPaperVtm400 = 2.53;
constexpr double kPaperTtm400[3] = {2.42, 2.28, 2.32};
// A value "matches" the paper's within 10 %: our track is synthesized from the spectrum (the
// paper's is a measured or its own synthesis), our inter-car parameters are estimates (§5).
constexpr double kValueTolerance = 0.10;
// "Close" between the models: within 5 % of the VTM's index (a ride class spans ≈ 0.5 of W).
constexpr double kCloseTolerance = 0.05;
const std::string kLateral = "sperling_lateral", kVertical = "sperling_vertical";

std::string numbers(const SweepModels& m, bool lateral) {
  return vtm_and_ttm_numbers(m, lateral ? kLateral : kVertical);
}

std::vector<ClaimRow> claims(const SweepMetrics& t, const std::string& provenance) {
  std::vector<ClaimRow> rows;
  bool above = true, middle_lowest = true, leading_highest = true, vertical_close = true;
  for (const auto& [v, m] : t) {
    auto lat = [&](int key) { return m.at(key).at(kLateral); };
    auto vert = [&](int key) { return m.at(key).at(kVertical); };
    const double l1 = lat(1), l4 = lat(4), l8 = lat(8);
    above = above && lat(kVtm) > std::max({l1, l4, l8});
    middle_lowest = middle_lowest && l4 < l1 && l4 < l8;
    leading_highest = leading_highest && l1 > l4 && l1 > l8;
    for (int k : kTtmCars)
      vertical_close =
          vertical_close && std::abs(vert(k) - vert(kVtm)) <= kCloseTolerance * vert(kVtm);
  }
  const std::string all_lat = numbers_at_every_speed(t, kLateral);
  const std::string all_vert = numbers_at_every_speed(t, kVertical);
  const std::string cars = "TTM cars 1 / 4 / 8 (leading / middle / trailing)";
  rows.push_back({"Lateral Sperling index of the VTM above the TTM's at every speed", "VTM > TTM",
                  all_lat, above, fmt::format("VTM against the largest of {}; {}", cars, provenance)});
  auto gap = [&](const SweepModels& m) {
    auto lat = [&](int key) { return m.at(key).at(kLateral); };
    return lat(kVtm) - (lat(1) + lat(4) + lat(8)) / 3.0;
  };
  const double g_lo = gap(t.begin()->second), g_hi = gap(t.rbegin()->second);
  rows.push_back({"The lateral gap between VTM and TTM grows with speed", "grows",
                  fmt::format("{:+.3f} at {:g} km/h, {:+.3f} at {:g} km/h", g_lo, t.begin()->first,
                              g_hi, t.rbegin()->first),
                  g_hi > g_lo && g_hi > 0.0 && t.size() > 1,  // a gap of the VTM above
                  fmt::format("VTM minus the mean of {}; {}", cars, provenance)});
  rows.push_back({"The middle car has the lowest lateral index of the train", "car 4 lowest", all_lat,
                  middle_lowest, fmt::format("at every speed, among {}; {}", cars, provenance)});
  rows.push_back({"The leading car has the highest lateral index of the train", "car 1 highest",
                  all_lat, leading_highest,
                  fmt::format("at every speed, among {}; {}", cars, provenance)});
  if (const auto it = t.find(400.0); it != t.end()) {
    const auto& m = it->second;
    auto lat = [&](int key) { return m.at(key).at(kLateral); };
    const double ours[4] = {lat(kVtm), lat(1), lat(4), lat(8)};
    const double paper[4] = {kPaperVtm400, kPaperTtm400[0], kPaperTtm400[1], kPaperTtm400[2]};
    bool within = true;
    for (int i = 0; i < 4; ++i) within = within && std::abs(ours[i] / paper[i] - 1.0) <= kValueTolerance;
    rows.push_back({"At 400 km/h the lateral indices are VTM 2.53, TTM 2.42 / 2.28 / 2.32",
                    "2.53; 2.42 / 2.28 / 2.32", numbers(m, true), within,
                    fmt::format("holds when each is within {:.0f} % of the paper's; {}",
                                100 * kValueTolerance, provenance)});
  }
  rows.push_back({"On tangent track the vertical indices of VTM and TTM are close", "close", all_vert,
                  vertical_close,
                  fmt::format("holds when every TTM car is within {:.0f} % of the VTM at every "
                              "speed; {}", 100 * kCloseTolerance, provenance)});
  return rows;
}

}  // namespace v3_claims

Report v3_ride_comfort_section(const std::string& out_dir, const SeriesSource& source) {
  using namespace v3_claims;
  SweepSectionSpec spec;
  spec.section = "V3";
  spec.case_ids = {"V3-full", "V3-quick"};
  spec.what =
      "the Sperling indices, the largest over both bogie ends and all 5 s windows after the "
      "run-in, from the anti-aliased series";
  spec.panels = {{kLateral, "v3_sperling_lateral", "Lateral Sperling index against speed", "W_lat",
                  "Fig. 13a: lateral Sperling index against speed"},
                 {kVertical, "v3_sperling_vertical", "Vertical Sperling index against speed",
                  "W_vert", "Fig. 13b: vertical Sperling index against speed"}};
  spec.claims_title = "V3 (Fig. 13): ride comfort against speed, VTM and TTM";
  spec.claims_source = "the paper §4 (Fig. 13) and its conclusions";
  spec.claims = claims;
  return sweep_section(out_dir, source, spec);
}

}  // namespace ttdyn::harness::report

// Accuracy gate of the modal-exact scheme (docs/model.md §8, run.scheme = "modal-exact"): the
// scheme at its chosen Δt against Zhai's explicit method at the paper's Δt = 1.4e-5 s, per case
// family, with the issue's tolerances:
//   wheelset displacement peaks within 0.5 %; 30 Hz low-passed wheel–rail force peaks within 1 %;
//   force and car-body acceleration PSD band levels (one-third octaves, 1–500 Hz) within 0.5 dB;
//   Sperling within 0.02; Q/P and ΔP/P̄ maxima within 0.01.
// Both runs record at 2 kHz, so the 500 Hz band lies inside the recorder's anti-aliased passband.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "model/metrics/spectrum.hpp"
#include "model/metrics/sperling.hpp"
#include "model/metrics/wheel_rail_safety.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/run/run_case.hpp"
#include "suites/support/rel_near.hpp"

namespace modal_exact_gate {

using namespace ttdyn;
using harness::Override;

// The issue's tolerances.
constexpr double kDisplacementPeak = 5e-3;  // relative
constexpr double kForcePeak = 1e-2;         // relative, 30 Hz low-passed
constexpr double kBandLevelDb = 0.5;
constexpr double kSperling = 0.02;
constexpr double kSafety = 0.01;  // Q/P and ΔP/P̄, absolute
constexpr double kPaperDt = 1.4e-5;
constexpr double kRateHz = 2000.0;
// The record's first part holds the start from the static state; the spectra and Sperling use
// what follows (the V1 defect is reached at 1.26 s, the record ends at 2.04 s).
constexpr double kSpectrumFrom = 0.5;
constexpr double kSperlingFrom = 1.0;  // one 1 s window, as suites/integration/recording
// A channel the case does not excite holds round-off only (the lateral response to a vertical
// defect under both rails: wheelset y ≈ 1e-12 m, floor a_y ≈ 1e-10 m/s²): it is not compared. The
// floors lie far below anything the gate judges and far above that round-off.
constexpr double kDisplacementFloor = 1e-9;  // m, peak
constexpr double kAccelerationFloor = 1e-6;  // m/s², peak
// Bands whose reference power is below this fraction of the channel's strongest band are numerical
// floor (e.g. the car body above 100 Hz, 60–80 dB down) and are not held to 0.5 dB.
constexpr double kBandFloor = 1e-6;

// The case file with run.scheme added (a --set overrides only keys the file has), in the build tree.
std::string case_with_scheme(const std::string& case_id, const std::string& scheme) {
  std::ifstream in(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/" + case_id + ".toml");
  std::ostringstream text;
  for (std::string line; std::getline(in, line);) {
    text << line << "\n";
    if (line == "[run]") text << "scheme = \"" << scheme << "\"\n";
  }
  const std::string path = std::string(TTDYN_BINARY_DIR) + "/modal_exact_gate_" + case_id + "_" + scheme + ".toml";
  std::ofstream(path) << text.str();
  return path;
}

harness::RunOutput run(const std::string& case_id, const std::string& scheme, double dt) {
  char dts[32];
  std::snprintf(dts, sizeof dts, "%.17g", dt);
  const auto c = harness::load_case(case_with_scheme(case_id, scheme),
                                    {{Override::Kind::set, "run.dt", dts},
                                     {Override::Kind::set, "output.rate_hz", std::to_string(kRateHz)}});
  return harness::run_case(c);
}

std::vector<double> tail_of(const system::ChannelTable& s, const std::string& ch, double from,
                            double* spacing) {
  const auto& t = s.channels.at(0).values;
  const auto& x = s[ch].values;
  std::vector<double> out;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= from) out.push_back(x[k]);
  *spacing = t[1] - t[0];
  return out;
}

// One-third-octave band powers (centres 10^(n/10) Hz, 1 … 500 Hz) of the PSD over the tail.
std::vector<double> band_powers(const system::ChannelTable& s, const std::string& ch) {
  double h = 0.0;
  const auto x = tail_of(s, ch, kSpectrumFrom, &h);
  const auto psd = metrics::welch_psd(x, h, {x.size(), 0.0});
  std::vector<double> p;
  for (int n = 0; n <= 27; ++n) {
    const double fc = std::pow(10.0, n / 10.0);
    p.push_back(metrics::band_power(psd, fc * std::pow(2.0, -1.0 / 6.0), fc * std::pow(2.0, 1.0 / 6.0)));
  }
  return p;
}

struct Errors {
  double displacement = 0.0, force = 0.0, band_db = 0.0, sperling = 0.0, safety = 0.0;
};

void compare(const harness::RunOutput& ref, const harness::RunOutput& now, Errors& e) {
  for (const char* dir : {"z", "y"}) {
    double top = 0.0;
    std::vector<double> a, b;
    for (int ws = 1; ws <= 4; ++ws) {
      const std::string ch = "car1.ws" + std::to_string(ws) + "." + dir;
      const harness::report::PeakQuantity q{ch, {ch}, "m", 0.0};
      a.push_back(harness::report::peak_magnitude(ref.series, q));
      b.push_back(harness::report::peak_magnitude(now.series, q));
      top = std::max(top, a.back());
    }
    if (top < kDisplacementFloor) continue;
    // Relative to the direction's largest peak.
    for (int k = 0; k < 4; ++k) {
      const double err = std::abs(b[k] - a[k]) / top;
      e.displacement = std::max(e.displacement, err);
      EXPECT_LE(err, kDisplacementPeak) << "car1.ws" << k + 1 << "." << dir << ": " << a[k] << " vs " << b[k];
    }
  }
  for (const char* force : {"P", "Q"}) {
    double top = 0.0;
    std::vector<double> a, b;
    std::vector<std::string> names;
    for (int ws = 1; ws <= 4; ++ws)
      for (const char* side : {"L", "R"}) {
        const std::string ch = "car1.ws" + std::to_string(ws) + "." + side + "." + force;
        const harness::report::PeakQuantity q{ch, {ch}, "N", 30.0};
        a.push_back(harness::report::peak_magnitude(ref.series, q));
        b.push_back(harness::report::peak_magnitude(now.series, q));
        names.push_back(ch);
        top = std::max(top, a.back());
      }
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double err = std::abs(b[k] - a[k]) / top;
      e.force = std::max(e.force, err);
      EXPECT_LE(err, kForcePeak) << names[k] << ": " << a[k] << " N vs " << b[k] << " N";
    }
  }
  for (const char* ch : {"car1.ws1.L.P", "car1.ws1.L.Q", "car1.ws4.R.P", "car1.body.floor1.az",
                         "car1.body.floor1.ay", "car1.body.floor2.az"}) {
    const harness::report::PeakQuantity peak{ch, {ch}, "", 0.0};
    if (std::string(ch).find(".body.") != std::string::npos &&
        harness::report::peak_magnitude(ref.series, peak) < kAccelerationFloor)
      continue;
    const auto a = band_powers(ref.series, ch), b = band_powers(now.series, ch);
    const double top = *std::max_element(a.begin(), a.end());
    for (std::size_t n = 0; n < a.size(); ++n) {
      if (!(a[n] > kBandFloor * top)) continue;
      const double db = std::abs(10.0 * std::log10(b[n] / a[n]));
      e.band_db = std::max(e.band_db, db);
      EXPECT_LE(db, kBandLevelDb) << ch << " band " << std::pow(10.0, n / 10.0) << " Hz";
    }
  }
  for (const char* ch : {"car1.body.floor1.az", "car1.body.floor2.az", "car1.body.floor1.ay",
                         "car1.body.floor2.ay"}) {
    const auto dir = ch[std::char_traits<char>::length(ch) - 1] == 'z' ? metrics::RideDirection::vertical
                                                                     : metrics::RideDirection::lateral;
    const harness::report::PeakQuantity peak{ch, {ch}, "m/s2", 0.0};
    if (harness::report::peak_magnitude(ref.series, peak) < kAccelerationFloor) continue;
    double w[2];
    int i = 0;
    for (const harness::RunOutput* r : {&ref, &now}) {
      double h = 0.0;
      const auto x = tail_of(r->series, ch, kSperlingFrom, &h);
      w[i++] = metrics::sperling_index(x, h, dir, {1.0, metrics::SperlingMethod::spectral}).W_max;
    }
    e.sperling = std::max(e.sperling, std::abs(w[1] - w[0]));
    EXPECT_NEAR(w[1], w[0], kSperling) << ch;
  }
  metrics::SafetyOptions o;
  o.evaluation_start = kSperlingFrom;
  o.cutoff_hz = 20.0;
  metrics::SafetyResult s[2];
  int i = 0;
  for (const harness::RunOutput* r : {&ref, &now}) {
    std::vector<metrics::WheelsetForceHistory> ws(4);
    for (int k = 0; k < 4; ++k) {
      const std::string p = "car1.ws" + std::to_string(k + 1) + ".";
      ws[k].left = {r->series[p + "L.Q"].values, r->series[p + "L.P"].values};
      ws[k].right = {r->series[p + "R.Q"].values, r->series[p + "R.P"].values};
    }
    s[i++] = metrics::evaluate_wheel_rail_safety(r->series.channels.at(0).values, ws, o);
  }
  for (auto pick : {+[](const metrics::SafetyResult& r) { return r.filtered.q_over_p.value; },
                    +[](const metrics::SafetyResult& r) { return r.filtered.dp_over_p.value; }}) {
    e.safety = std::max(e.safety, std::abs(pick(s[1]) - pick(s[0])));
    EXPECT_NEAR(pick(s[1]), pick(s[0]), kSafety);
  }
}

void gate(const std::string& case_id, double dt) {
  const harness::RunOutput ref = run(case_id, "zhai", kPaperDt);
  const harness::RunOutput now = run(case_id, "modal-exact", dt);
  Errors e;
  compare(ref, now, e);
  std::printf("%s: modal-exact at dt = %.3g s vs zhai at %.3g s: displacement peaks %.3g %%, "
              "30 Hz force peaks %.3g %%, band levels %.3g dB, Sperling %.3g, Q/P and dP/P %.3g\n",
              case_id.c_str(), dt, kPaperDt, 100.0 * e.displacement, 100.0 * e.force, e.band_db,
              e.sperling, e.safety);
}

// The chosen Δt of both V1 quick cases: the time-step guard's limit for them, 0.9 × π/ω of the
// highest lateral shear branch (13.19 kHz, docs/model.md §8), 2.4 × the paper's step. The gate's
// errors there are far inside the tolerances (the test prints them); what bounds Δt is the
// stability of the wheels' loads on that branch: at 3.9e-5 s (ω·Δt = 3.23) the creep chatters.
constexpr double kV1QuickDt = 3.4e-5;

TEST(ModalExactGate, V1vQuick) { gate("V1v-quick", kV1QuickDt); }
TEST(ModalExactGate, V1lQuick) { gate("V1l-quick", kV1QuickDt); }

}  // namespace modal_exact_gate

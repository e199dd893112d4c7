#include "suites/integration/modal_exact/gate_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "model/metrics/spectrum.hpp"
#include "model/metrics/sperling.hpp"
#include "model/metrics/wheel_rail_safety.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/report/v1_track_comparison.hpp"
#include "tools/harness/run/run_case.hpp"

namespace modal_exact_gate {

using namespace ttdyn;
using harness::Override;
using harness::RunOutput;

namespace {

constexpr double kRateHz = 2000.0;
// The record's first part holds the start from the static state; the spectra and Sperling use
// what follows. Every gate case runs at least 2 s (the V1 defect is reached at 1.26 s, the record
// ends at 2.04 s; the gate cases run 2.06 s and 2.1 s).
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
constexpr int kWheelsets = 4;

// Sets run.scheme or run.dt_guard in a resolved case: an override (--set) reaches only keys the file
// has, and the V1 cases have neither, so an absent key is added as a case file would add it.
void put(harness::ParamTree& tree, const std::string& key, const std::string& value) {
  if (tree.has(key)) {
    tree.set(key, "\"" + value + "\"", "accuracy gate");
    return;
  }
  harness::ParamEntry e;
  e.value = toml::value(value);
  e.file = "accuracy gate";
  tree.insert(key, e);
}

double peak(const system::ChannelTable& s, const std::string& ch, double low_pass_hz) {
  return harness::report::peak_magnitude(s, {ch, {ch}, "", low_pass_hz});
}

// The record's sample spacing (uniform: the recorder's fixed rate).
double spacing(const system::ChannelTable& s) {
  const auto& t = s.channels.at(0).values;
  return t[1] - t[0];
}

// The power of the PSD in [f_lo, f_hi], each line weighted by the fraction of its cell
// [f − Δf/2, f + Δf/2] inside the band, so that the band power is continuous in the line grid. The two
// runs' records differ in length by a few rows (rows fall every M·Δt, M = round(1/(rate·Δt))), which
// moves their grids (Δf ≈ 0.64 Hz) by ~0.1 %; counting whole lines (metrics::band_power), a strong
// line at a band edge then falls inside one run's band and outside the other's: on the random track
// the 14.13 Hz line of the floor's lateral acceleration at the 12.6 Hz band's upper edge (14.125 Hz)
// gave 2.15 dB between spectra that agree line by line to 0.1 dB.
double band_power_by_cells(const metrics::Spectrum& psd, double f_lo, double f_hi) {
  if (psd.f.size() < 2) return 0.0;
  const double df = psd.f[1] - psd.f[0];
  double sum = 0.0;
  for (std::size_t k = 0; k < psd.f.size(); ++k) {
    const double inside = std::min(psd.f[k] + 0.5 * df, f_hi) - std::max(psd.f[k] - 0.5 * df, f_lo);
    if (inside > 0.0) sum += psd.value[k] * inside;
  }
  return sum;
}

// One-third-octave band powers (centres 10^(n/10) Hz, 1 … 500 Hz) of the PSD over the tail.
std::vector<double> band_powers(const system::ChannelTable& s, const std::string& ch) {
  const auto x = s.values_from(ch, kSpectrumFrom);
  const auto psd = metrics::welch_psd(x, spacing(s), {x.size(), 0.0});
  std::vector<double> p;
  for (int n = 0; n <= 27; ++n) {
    const double fc = std::pow(10.0, n / 10.0);
    p.push_back(band_power_by_cells(psd, fc * std::pow(2.0, -1.0 / 6.0), fc * std::pow(2.0, 1.0 / 6.0)));
  }
  return p;
}

// Peaks of the given channels, each error relative to the largest reference peak among them.
void compare_peaks(const RunOutput& ref, const RunOutput& now, const std::vector<std::string>& channels,
                   double low_pass_hz, double floor, Worst& w) {
  std::vector<double> a, b;
  for (const auto& ch : channels) {
    a.push_back(peak(ref.series, ch, low_pass_hz));
    b.push_back(peak(now.series, ch, low_pass_hz));
  }
  const double top = *std::max_element(a.begin(), a.end());
  if (top < floor) return;
  for (std::size_t k = 0; k < a.size(); ++k) w.take(std::abs(b[k] - a[k]) / top, channels[k]);
}

void compare_band_levels(const RunOutput& ref, const RunOutput& now, Worst& w) {
  for (const char* ch : {"car1.ws1.L.P", "car1.ws1.L.Q", "car1.ws4.R.P", "car1.body.floor1.az",
                         "car1.body.floor1.ay", "car1.body.floor2.az"}) {
    if (std::string(ch).find(".body.") != std::string::npos && peak(ref.series, ch, 0.0) < kAccelerationFloor)
      continue;
    const auto a = band_powers(ref.series, ch), b = band_powers(now.series, ch);
    const double top = *std::max_element(a.begin(), a.end());
    for (std::size_t n = 0; n < a.size(); ++n) {
      if (!(a[n] > kBandFloor * top)) continue;
      char where[96];
      std::snprintf(where, sizeof where, "%s band %.3g Hz", ch, std::pow(10.0, n / 10.0));
      w.take(std::abs(10.0 * std::log10(b[n] / a[n])), where);
    }
  }
}

void compare_sperling(const RunOutput& ref, const RunOutput& now, Worst& w) {
  for (const char* ch : {"car1.body.floor1.az", "car1.body.floor2.az", "car1.body.floor1.ay",
                         "car1.body.floor2.ay"}) {
    const auto dir = ch[std::char_traits<char>::length(ch) - 1] == 'z' ? metrics::RideDirection::vertical
                                                                     : metrics::RideDirection::lateral;
    if (peak(ref.series, ch, 0.0) < kAccelerationFloor) continue;
    double index[2];
    int i = 0;
    for (const RunOutput* r : {&ref, &now}) {
      const auto x = r->series.values_from(ch, kSperlingFrom);
      index[i++] =
          metrics::sperling_index(x, spacing(r->series), dir, {1.0, metrics::SperlingMethod::spectral})
              .W_max;
    }
    w.take(std::abs(index[1] - index[0]), ch);
  }
}

metrics::SafetyResult safety_of(const RunOutput& r) {
  metrics::SafetyOptions o;
  o.evaluation_start = kSperlingFrom;
  o.cutoff_hz = 20.0;
  std::vector<metrics::WheelsetForceHistory> ws(kWheelsets);
  for (int k = 0; k < kWheelsets; ++k) {
    const std::string p = "car1.ws" + std::to_string(k + 1) + ".";
    ws[k].left = {r.series[p + "L.Q"].values, r.series[p + "L.P"].values};
    ws[k].right = {r.series[p + "R.Q"].values, r.series[p + "R.P"].values};
  }
  return metrics::evaluate_wheel_rail_safety(r.series.channels.at(0).values, ws, o);
}

std::vector<std::string> wheelset_channels(const std::string& suffix) {
  std::vector<std::string> out;
  for (int ws = 1; ws <= kWheelsets; ++ws) out.push_back("car1.ws" + std::to_string(ws) + suffix);
  return out;
}

}  // namespace

void Worst::take(double error, const std::string& channel) {
  if (std::isnan(value)) return;
  if (std::isnan(error) || error > value) {
    value = error;
    where = channel;
  }
}

bool GateErrors::holds() const {
  return displacement.value <= kDisplacementPeak && force.value <= kForcePeak &&
         band_db.value <= kBandLevelDb && sperling.value <= kSperling && safety.value <= kSafety;
}

std::string GateErrors::summary() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "displacement peaks %.3g %% (%s), 30 Hz force peaks %.3g %% (%s), band levels %.3g dB "
                "(%s), Sperling %.3g (%s), Q/P and dP/P %.3g (%s)",
                100.0 * displacement.value, displacement.where.c_str(), 100.0 * force.value,
                force.where.c_str(), band_db.value, band_db.where.c_str(), sperling.value,
                sperling.where.c_str(), safety.value, safety.where.c_str());
  return line;
}

std::string gate_case_path(const std::string& case_id) {
  const std::string root = std::string(TTDYN_SOURCE_DIR);
  if (case_id.rfind("gate-", 0) == 0) return root + "/suites/integration/modal_exact/cases/" + case_id + ".toml";
  return root + "/suites/cases/" + case_id + ".toml";
}

namespace {

harness::LoadedCase load_with_scheme(const std::string& case_id, const std::string& scheme, double dt,
                                     const std::string& dt_guard) {
  char dts[32];
  std::snprintf(dts, sizeof dts, "%.17g", dt);
  harness::LoadedCase c = harness::load_case(
      gate_case_path(case_id), {{Override::Kind::set, "run.dt", dts},
                                {Override::Kind::set, "output.rate_hz", std::to_string(kRateHz)}});
  put(c.tree, "run.scheme", scheme);
  put(c.tree, "run.dt_guard", dt_guard);
  return c;
}

}  // namespace

RunOutput run_scheme(const std::string& case_id, const std::string& scheme, double dt,
                     const std::string& dt_guard) {
  return harness::run_case(load_with_scheme(case_id, scheme, dt, dt_guard));
}

std::string guard_refusal(const std::string& case_id, const std::string& scheme, double dt) {
  try {
    harness::validate_case(load_with_scheme(case_id, scheme, dt, "refuse"));
  } catch (const harness::InputError& e) {
    return e.what();
  }
  return "";
}

GateErrors compare_runs(const RunOutput& ref, const RunOutput& now) {
  GateErrors e;
  for (const char* dir : {".z", ".y"})
    compare_peaks(ref, now, wheelset_channels(dir), 0.0, kDisplacementFloor, e.displacement);
  for (const char* force : {"P", "Q"}) {
    std::vector<std::string> channels;
    for (const char* side : {".L.", ".R."})
      for (const auto& ch : wheelset_channels(std::string(side) + force)) channels.push_back(ch);
    compare_peaks(ref, now, channels, 30.0, 0.0, e.force);
  }
  compare_band_levels(ref, now, e.band_db);
  compare_sperling(ref, now, e.sperling);
  const auto a = safety_of(ref), b = safety_of(now);
  e.safety.take(std::abs(b.filtered.q_over_p.value - a.filtered.q_over_p.value), "Q/P");
  e.safety.take(std::abs(b.filtered.dp_over_p.value - a.filtered.dp_over_p.value), "dP/P");
  return e;
}

}  // namespace modal_exact_gate

// The anti-aliasing filter of the recorder (model/metrics/decimation_filter.hpp) and the recorder
// that applies it (model/system/channel_recorder.hpp), against closed forms: the gain at a tone is
// the amplitude of the recorded tone; a tone in the passband records as itself, without delay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "model/metrics/decimation_filter.hpp"
#include "model/system/channel_recorder.hpp"

namespace decimation_filter_test {

using ttdyn::metrics::decimation_filter_gain;
using ttdyn::metrics::design_decimation_filter;
using ttdyn::system::ChannelRecorder;
using ttdyn::system::Sampling;
constexpr double kPi = std::numbers::pi;

// Kaiser's design formulas give the stopband attenuation to within about 1 dB (O&S §7.6.1), and
// the passband ripple equals the stopband's: 80 dB ⇒ δ = 1e-4.
constexpr double kStopbandGain = 1.2e-4;   // −78.4 dB: 80 dB less Kaiser's 1.6 dB at worst
constexpr double kPassbandRipple = 1.2e-4;

TEST(DecimationFilter, MeetsItsBandEdgesForTheSolverRatesInUse) {
  // 71: 1.4e-5 s to 1 kHz; 7: to 10 kHz; 100: 1e-5 s to 1 kHz; 14: 1.4e-5 s to 5 kHz.
  for (long factor : {7L, 14L, 71L, 100L}) {
    const auto f = design_decimation_filter(factor);
    ASSERT_EQ(f.taps.size(), static_cast<std::size_t>(2 * f.half_length + 1));
    double sum = 0.0;
    for (std::size_t k = 0; k < f.taps.size(); ++k) {
      sum += f.taps[k];
      EXPECT_EQ(f.taps[k], f.taps[f.taps.size() - 1 - k]) << "linear phase needs symmetric taps";
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    const double out = 1.0 / static_cast<double>(factor);  // output rate / input rate
    double worst_pass = 0.0, worst_stop = 0.0;
    for (int i = 0; i <= 400; ++i) {
      const double nu_pass = 0.4 * out * i / 400.0;
      worst_pass = std::max(worst_pass, std::abs(decimation_filter_gain(f, nu_pass) - 1.0));
      const double nu_stop = 0.6 * out + (0.5 - 0.6 * out) * i / 400.0;
      worst_stop = std::max(worst_stop, decimation_filter_gain(f, nu_stop));
    }
    EXPECT_LT(worst_pass, kPassbandRipple) << "factor " << factor;
    EXPECT_LT(worst_stop, kStopbandGain) << "factor " << factor;
  }
}

TEST(DecimationFilter, FactorOneIsTheIdentity) {
  const auto f = design_decimation_filter(1);
  ASSERT_EQ(f.taps.size(), 1u);
  EXPECT_EQ(f.taps[0], 1.0);
}

TEST(DecimationFilter, RefusesBadArguments) {
  EXPECT_THROW(design_decimation_filter(0), std::invalid_argument);
  EXPECT_THROW(design_decimation_filter(10, 0.6, 0.4), std::invalid_argument);
  EXPECT_THROW(design_decimation_filter(10, 0.4, 0.6, 10.0), std::invalid_argument);
}

// Records sin(2π f t) (filtered and point-sampled) at solver step dt, one row every `every` steps.
struct RecordedTone {
  std::vector<double> t, filtered, point;
};
RecordedTone record_tone(double f_hz, double dt, long every, long steps) {
  ChannelRecorder rec(every);
  rec.add("t", "s", Sampling::point);
  rec.add("tone", "1");
  rec.add("tone_point", "1", Sampling::point);
  auto row = [&](long n) {
    const double t = static_cast<double>(n) * dt;
    const double x = std::sin(2.0 * kPi * f_hz * t);
    return std::vector<double>{t, x, x};
  };
  rec.start(row(0).data(), steps);
  for (long n = 1; n <= steps; ++n) rec.push(row(n).data());
  const auto& c = rec.table().channels;
  return {c[0].values, c[1].values, c[2].values};
}

double rms_between(const RecordedTone& r, const std::vector<double>& x, double t0, double t1) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (r.t[i] >= t0 && r.t[i] <= t1) {
      s += x[i] * x[i];
      ++n;
    }
  return std::sqrt(s / n);
}

TEST(ChannelRecorder, SuppressesA972HzToneRecordedAt1kHzByAtLeast40dB) {
  // Sleeper passing at 300 km/h is 139 Hz; its 7th harmonic, 972 Hz, folds to 28 Hz at 1 kHz.
  const double dt = 1e-5;
  const long every = 100;  // 1 kHz
  const long steps = 100000;  // 1 s
  const auto r = record_tone(972.0, dt, every, steps);
  // Steps 0, 100, … as long as the filter's window (half_length each side) lies in the run.
  const long half = design_decimation_filter(every).half_length;
  ASSERT_EQ(r.t.size(), static_cast<std::size_t>((steps - half) / every + 1));
  EXPECT_DOUBLE_EQ(r.t[500], 0.5);
  const double input_rms = 1.0 / std::sqrt(2.0);
  // From 50 ms (past the held rows before step 0; the half-length is < 10 ms) to the last row.
  const double point = rms_between(r, r.point, 0.05, 1.0);
  const double filtered = rms_between(r, r.filtered, 0.05, 1.0);
  EXPECT_GT(point, 0.9 * input_rms) << "point sampling keeps the whole tone, folded to 28 Hz";
  const double suppression_db = 20.0 * std::log10(input_rms / filtered);
  EXPECT_GE(suppression_db, 40.0);
  EXPECT_GE(suppression_db, 75.0) << "the design's 80 dB, less Kaiser's approximation";
}

TEST(ChannelRecorder, RecordsAPassbandToneUnchangedAndWithoutDelay) {
  const double dt = 1.4e-5;
  const long every = 71;  // the paper's step to ≈ 1006 Hz
  for (double f : {5.0, 100.0, 350.0}) {
    const auto r = record_tone(f, dt, every, 100000);
    const auto half = design_decimation_filter(every).half_length;
    double worst = 0.0;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      const double t = r.t[i];
      if (t < half * dt) continue;  // the held rows before step 0
      worst = std::max(worst, std::abs(r.filtered[i] - std::sin(2.0 * kPi * f * t)));
    }
    EXPECT_LT(worst, kPassbandRipple) << f << " Hz";
  }
}

TEST(ChannelRecorder, KeepsAConstantExactly) {
  ChannelRecorder rec(50);
  rec.add("t", "s", Sampling::point);
  rec.add("P", "N");
  std::vector<double> row{0.0, 6.4747e4};
  const long steps = 2000;
  rec.start(row.data(), steps);
  for (long n = 1; n <= steps; ++n) {
    row[0] = n * 1e-5;
    rec.push(row.data());
  }
  const auto& P = rec.table().channels[1].values;
  const long half = rec.filter().half_length;
  ASSERT_LT(half, steps);
  ASSERT_EQ(P.size(), static_cast<std::size_t>((steps - half) / 50 + 1));
  for (double v : P) EXPECT_NEAR(v, 6.4747e4, 1e-10 * 6.4747e4);
}

TEST(ChannelRecorder, RecordsAStraightLineExactlyToItsLastRow) {
  // The symmetric filter passes a line unchanged wherever its window lies on the line.
  ChannelRecorder rec(71);
  rec.add("x", "m");
  const long steps = 20000, start = 5000;  // the ramp starts well after the held start
  auto x = [&](long n) { return n < start ? 0.0 : 1e-3 * static_cast<double>(n - start); };
  double v = x(0);
  rec.start(&v, steps);
  for (long n = 1; n <= steps; ++n) {
    v = x(n);
    rec.push(&v);
  }
  const auto& r = rec.table().channels[0].values;
  const long half = rec.filter().half_length;
  ASSERT_EQ(r.size(), static_cast<std::size_t>((steps - half) / 71 + 1));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const long n = static_cast<long>(i) * 71;
    if (n < start + half) continue;  // the ramp's own corner is not a line
    EXPECT_NEAR(r[i], x(n), 1e-12 * x(steps)) << "row " << i << ", step " << n;
  }
}

TEST(ChannelRecorder, AnImpactAtTheLastStepReachesTheRecordOnlyThroughTheFilter) {
  // A 300 kN spike on the last step (an impact at the end of a run): a record that continued the
  // signal past its end (held or reflected) would keep it whole in its last row; here it enters
  // each row only with that row's tap weight, and the last row is the filtered sum of its window.
  const long every = 20, steps = 4000;
  ChannelRecorder rec(every);
  rec.add("P", "N");
  const double base = 6.47e4, spike = 3.0e5;
  double v = base;
  rec.start(&v, steps);
  for (long n = 1; n <= steps; ++n) {
    v = n == steps ? base + spike : base;
    rec.push(&v);
  }
  const auto& P = rec.table().channels[0].values;
  const auto& f = rec.filter();
  const long last_kept = static_cast<long>(P.size() - 1) * every;
  ASSERT_LE(last_kept + f.half_length, steps);  // every kept row's window lies in the run
  const long lag = steps - last_kept;           // the spike's offset from the last row's centre
  const double expected =
      base + (lag <= f.half_length ? spike * f.taps[static_cast<std::size_t>(f.half_length + lag)]
                                   : 0.0);
  EXPECT_NEAR(P.back(), expected, 1e-9 * base);
  double largest_tap = 0.0;
  for (double w : f.taps) largest_tap = std::max(largest_tap, std::abs(w));
  for (double p : P) EXPECT_LE(std::abs(p - base), largest_tap * spike + 1e-9 * base);
}

TEST(ChannelRecorder, AnInterruptedRecordKeepsOnlyItsWholeWindows) {
  ChannelRecorder rec(10);
  rec.add("t", "s", Sampling::point);
  rec.add("x", "m");
  std::vector<double> row{0.0, 0.0};
  rec.start(row.data(), 1000);
  const long half = rec.filter().half_length;
  const long stop = half + 35;  // stopped here, of 1000 planned steps
  for (long n = 1; n <= stop; ++n) {
    row = {n * 1e-4, static_cast<double>(n)};
    rec.push(row.data());
  }
  const auto& t = rec.table().channels[0].values;
  ASSERT_EQ(t.size(), 4u);  // steps 0, 10, 20, 30: their windows end by step 30 + half ≤ stop
  EXPECT_DOUBLE_EQ(t.back(), 30 * 1e-4);
  // Before step 0 the record holds 0; from there x = n: every row lies within [0, stop].
  for (double x : rec.table().channels[1].values) {
    EXPECT_GE(x, -1e-9);
    EXPECT_LE(x, static_cast<double>(stop) + 1e-9);
  }
}

}  // namespace decimation_filter_test

// The anti-aliasing filter of the recorder (model/metrics/decimation_filter.hpp) and the recorder
// that applies it (model/system/channel_recorder.hpp), against closed forms: the gain at a tone is
// the amplitude of the recorded tone; a tone in the passband records as itself, without delay.
#include <gtest/gtest.h>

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
  rec.finish();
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
  const auto r = record_tone(972.0, dt, every, 100000);  // 1 s
  ASSERT_EQ(r.t.size(), 1001u);  // the rows of point sampling: steps 0, 100, …, 100000
  EXPECT_DOUBLE_EQ(r.t[500], 0.5);
  const double input_rms = 1.0 / std::sqrt(2.0);
  // Away from the ends (the filter's half-length is < 10 ms), where the held rows stand.
  const double point = rms_between(r, r.point, 0.05, 0.95);
  const double filtered = rms_between(r, r.filtered, 0.05, 0.95);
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
      if (t < half * dt || t > (100000 - half) * dt) continue;  // ends: held rows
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
  rec.start(row.data(), 1000);
  for (long n = 1; n <= 1000; ++n) {
    row[0] = n * 1e-5;
    rec.push(row.data());
  }
  rec.finish();
  const auto& P = rec.table().channels[1].values;
  ASSERT_EQ(P.size(), 21u);
  for (double v : P) EXPECT_NEAR(v, 6.4747e4, 1e-10 * 6.4747e4);
}

TEST(ChannelRecorder, ContinuesAStraightLineThroughTheEndOfTheRecord) {
  // After the last step the signal is its odd reflection: a line stays a line up to the last row,
  // which is the last step's value (a held end would bend the last half-length of rows).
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
  rec.finish();
  const auto& r = rec.table().channels[0].values;
  const long half = rec.filter().half_length;
  ASSERT_EQ(r.size(), static_cast<std::size_t>(steps / 71 + 1));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const long n = static_cast<long>(i) * 71;
    if (n < start + half) continue;  // the ramp's own corner is not a line
    EXPECT_NEAR(r[i], x(n), 1e-12 * x(steps)) << "row " << i << ", step " << n;
  }
}

TEST(ChannelRecorder, AnInterruptedRecordEndsAtItsLastStep) {
  ChannelRecorder rec(10);
  rec.add("t", "s", Sampling::point);
  rec.add("x", "m");
  std::vector<double> row{0.0, 0.0};
  rec.start(row.data(), 1000);
  for (long n = 1; n <= 35; ++n) {  // stopped at step 35 of 1000, within the filter's half-length
    row = {n * 1e-4, static_cast<double>(n)};
    rec.push(row.data());
  }
  rec.finish();
  const auto& t = rec.table().channels[0].values;
  ASSERT_EQ(t.size(), 4u);  // steps 0, 10, 20, 30
  EXPECT_DOUBLE_EQ(t.back(), 30 * 1e-4);
  ASSERT_GT(rec.filter().half_length, 35);
  // Before step 0 the record holds 0, after step 35 it continues as 2·35 − x(35 − k), which is 35 + k
  // for k ≤ 35 and 70 beyond: every row is finite and within [0, 70].
  for (double x : rec.table().channels[1].values) {
    EXPECT_GE(x, -1e-9);
    EXPECT_LE(x, 70.0 + 1e-9);
  }
}

}  // namespace decimation_filter_test

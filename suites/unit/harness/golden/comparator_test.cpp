// Golden comparator on synthetic signals (docs/model.md §11, issue 2): every norm passes an identical
// signal and fails the defect it exists to catch, with a message that names the case, channel,
// norm and the worst sample.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tools/harness/golden/norms.hpp"

namespace comparator_test {

using namespace ttdyn::harness::golden;
using ::testing::HasSubstr;

struct Signal {
  std::vector<double> t, y;
};

// A damped 5 Hz response sampled at 1 kHz over 1 s: a typical time history with zero crossings.
Signal response(double gain = 1.0, double delay = 0.0) {
  Signal s;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-3 * i;
    const double u = t - delay;
    s.t.push_back(t);
    s.y.push_back(gain * 1e-3 * std::exp(-2.0 * u) * std::sin(2.0 * M_PI * 5.0 * u));
  }
  return s;
}

// A single Gaussian pulse (a wheel passing a defect) centred at t0.
Signal pulse(double t0) {
  Signal s;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1e-3 * i;
    s.t.push_back(t);
    s.y.push_back(8.0e4 * std::exp(-0.5 * std::pow((t - t0) / 0.01, 2)));
  }
  return s;
}

ChannelTolerance tol(Norm n, double value) {
  ChannelTolerance c;
  c.channel = "car1.ws1.z";
  c.norm = n;
  c.tolerance = value;
  return c;
}

CheckResult run(const ChannelTolerance& c, const Signal& g, const Signal& n) {
  return compare_channel(c, "S0-synthetic", "m", "t[s]", g.t, g.y, n.y);
}

TEST(Comparator, IdenticalSignalsPassEveryNormWithZeroError) {
  const Signal g = response();
  for (Norm n : {Norm::max_abs, Norm::max_rel, Norm::rms, Norm::rms_rel, Norm::correlation}) {
    const auto r = run(tol(n, 0.0), g, g);  // tolerance 0: identical must be exactly 0
    EXPECT_TRUE(r.pass) << r.message;
    EXPECT_EQ(r.value, 0.0) << norm_name(n);
  }
}

TEST(Comparator, OnePercentGainChangeFailsRmsRel) {
  const Signal g = response(), n = response(1.01);
  // rms-rel of a pure gain change is exactly the gain error, 1e-2, against the default 1e-6.
  const auto r = run(tol(Norm::rms_rel, 1e-6), g, n);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.value, 1e-2, 1e-12);
  EXPECT_THAT(r.message, HasSubstr("FAIL S0-synthetic: channel car1.ws1.z[m]: rms-rel = 0.01 > "
                                   "tolerance 1e-06"));
  // The worst sample of a gain change is where |golden| peaks.
  long peak = 0;
  for (std::size_t i = 0; i < g.y.size(); ++i)
    if (std::abs(g.y[i]) > std::abs(g.y[static_cast<std::size_t>(peak)])) peak = long(i);
  EXPECT_EQ(r.worst_index, peak);
  EXPECT_DOUBLE_EQ(r.golden_value, g.y[std::size_t(peak)]);
  EXPECT_DOUBLE_EQ(r.new_value, n.y[std::size_t(peak)]);
  EXPECT_THAT(r.message, HasSubstr("worst sample " + std::to_string(peak) + " at t[s] = "));
  // A gain change does not move the shape: correlation is blind to it (1 − ρ at rounding level).
  EXPECT_TRUE(run(tol(Norm::correlation, 1e-12), g, n).pass);
  // max-rel over the significant range sees the same 1 %.
  const auto mr = run(tol(Norm::max_rel, 1e-3), g, n);
  EXPECT_FALSE(mr.pass);
  EXPECT_NEAR(mr.value, 1e-2, 1e-9);
}

TEST(Comparator, ShiftedPeakFailsWithWorstSampleAtThePeak) {
  const Signal g = pulse(0.500), n = pulse(0.505);  // 5 ms later: 5 samples
  const auto r = run(tol(Norm::max_abs, 1.0), g, n);  // 1 N against a 80 kN peak
  EXPECT_FALSE(r.pass) << r.message;
  // For a Gaussian of σ = 10 ms shifted by 5 ms the largest |difference| sits σ-ish around the
  // peak: within ±15 ms of the midpoint 502.5 ms.
  EXPECT_NEAR(r.abscissa, 0.5025, 0.015);
  EXPECT_THAT(r.message, HasSubstr("max-abs"));
  EXPECT_THAT(r.message, HasSubstr("golden = "));
  EXPECT_THAT(r.message, HasSubstr("new = "));
  // A shift changes the shape: correlation and rms-rel both fail at tight tolerances.
  EXPECT_FALSE(run(tol(Norm::correlation, 1e-4), g, n).pass);
  EXPECT_FALSE(run(tol(Norm::rms_rel, 1e-3), g, n).pass);
  // Pearson ρ of two Gaussians (σ = 10 ms) shifted by δ = 5 ms on a window T = 1.001 s, from the
  // integrals ∫g² = A²σ√π, ∫g·n = A²σ√π·exp(−δ²/4σ²), (∫g)²/T = 2πA²σ²/T (mean removal):
  // ρ = (σ√π·e^{−1/16} − 2πσ²/T) / (σ√π − 2πσ²/T). Sums over 10 samples per σ match the integrals
  // to far better than the 1e-5 allowed.
  const double sig = 0.01, T = 1.001, a = sig * std::sqrt(M_PI), m = 2 * M_PI * sig * sig / T;
  const double rho = (a * std::exp(-1.0 / 16.0) - m) / (a - m);
  EXPECT_NEAR(run(tol(Norm::correlation, 1.0), g, n).value, 1.0 - rho, 1e-5);
}

TEST(Comparator, NaNFailsAndNamesTheSample) {
  const Signal g = response();
  Signal n = g;
  n.y[417] = std::numeric_limits<double>::quiet_NaN();
  for (Norm k : {Norm::max_abs, Norm::max_rel, Norm::rms, Norm::rms_rel, Norm::correlation}) {
    // A huge tolerance must not let a NaN through.
    const auto r = run(tol(k, 1e30), g, n);
    EXPECT_FALSE(r.pass) << norm_name(k);
    EXPECT_EQ(r.worst_index, 417);
    EXPECT_THAT(r.message, HasSubstr("new value is not finite at sample 417"));
    EXPECT_THAT(r.message, HasSubstr("at t[s] = 0.417"));
  }
}

TEST(Comparator, LengthMismatchFails) {
  const Signal g = response();
  Signal n = g;
  n.y.resize(990);
  const auto r = run(tol(Norm::rms_rel, 1e30), g, n);
  EXPECT_FALSE(r.pass);
  EXPECT_THAT(r.message, HasSubstr("length mismatch: golden has 1001 samples, new has 990"));
  EXPECT_THAT(r.message, HasSubstr("channel car1.ws1.z[m]"));
}

TEST(Comparator, MissingChannelFails) {
  const auto r = missing_result("S0-synthetic", "car1.ws1.L.Q", "N", false);
  EXPECT_FALSE(r.pass);
  EXPECT_THAT(r.message, HasSubstr("car1.ws1.L.Q[N]: present: missing from the new run"));
}

TEST(Comparator, ZeroGoldenChannelOnlyPassesZero) {
  Signal g = response(0.0), n = g;
  EXPECT_TRUE(run(tol(Norm::rms_rel, 1e-6), g, n).pass);
  n.y[3] = 1e-15;
  EXPECT_FALSE(run(tol(Norm::rms_rel, 1e-6), g, n).pass);
  EXPECT_FALSE(run(tol(Norm::max_rel, 1e-6), g, n).pass);
  EXPECT_TRUE(run(tol(Norm::max_abs, 1e-12), g, n).pass);
}

TEST(Comparator, MaxRelIgnoresSamplesBelowTheSignificantFraction) {
  const Signal g = response();
  Signal n = g;
  // Perturb a sample near a zero crossing (|g| < 10 % of peak) by 100 % of its value: outside the
  // significant range, so max-rel must not see it, while rms-rel does.
  std::size_t k = 0;
  double peak = 0.0;
  for (double v : g.y) peak = std::max(peak, std::abs(v));
  for (std::size_t i = 1; i < g.y.size(); ++i)
    if (std::abs(g.y[i]) < 0.05 * peak && g.y[i] != 0.0) { k = i; break; }
  ASSERT_GT(k, 0u);
  n.y[k] *= 2.0;
  EXPECT_TRUE(run(tol(Norm::max_rel, 1e-9), g, n).pass);
  EXPECT_FALSE(run(tol(Norm::rms_rel, 1e-9), g, n).pass);
}

TEST(Comparator, RmsIsAbsoluteInChannelUnits) {
  const Signal g = response();
  Signal n = g;
  for (auto& v : n.y) v += 2e-6;  // constant 2 µm offset → RMS error 2e-6 m exactly
  const auto r = run(tol(Norm::rms, 1e-6), g, n);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.value, 2e-6, 1e-15);
  EXPECT_TRUE(run(tol(Norm::rms, 3e-6), g, n).pass);
}

TEST(Comparator, BandDbOnSyntheticSpectrum) {
  // A PSD with a 1/f² roll-off from 0.5 to 50 Hz at 0.1 Hz resolution; the "new" spectrum has
  // +3 dB (×10^0.3 ≈ ×1.995) in 8–16 Hz only.
  std::vector<double> f, g, n;
  for (int i = 5; i <= 500; ++i) {
    const double fi = 0.1 * i;
    f.push_back(fi);
    g.push_back(1e-3 / (fi * fi));
    n.push_back(g.back() * ((fi >= 8.0 && fi < 16.0) ? std::pow(10.0, 0.3) : 1.0));
  }
  ChannelTolerance c;
  c.channel = "car1.body.az.psd";
  c.norm = Norm::band_db;
  c.tolerance = 1.0;  // dB
  c.bands = {{1.0, 2.0}, {2.0, 4.0}, {4.0, 8.0}, {8.0, 16.0}, {16.0, 32.0}};
  const auto same = compare_channel(c, "S0", "(m/s2)2/Hz", "f[Hz]", f, g, g);
  EXPECT_TRUE(same.pass) << same.message;
  EXPECT_EQ(same.value, 0.0);
  const auto r = compare_channel(c, "S0", "(m/s2)2/Hz", "f[Hz]", f, g, n);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.value, 3.0, 1e-9);  // the whole band is scaled, so the band error is exactly 3 dB
  EXPECT_NEAR(r.abscissa, std::sqrt(8.0 * 16.0), 1e-12);  // worst band reported by its centre
  EXPECT_THAT(r.message, HasSubstr("band [8, 16)"));
  // A band outside the spectrum is an error, not a silent pass.
  c.bands = {{100.0, 200.0}};
  const auto empty = compare_channel(c, "S0", "(m/s2)2/Hz", "f[Hz]", f, g, g);
  EXPECT_FALSE(empty.pass);
  EXPECT_THAT(empty.message, HasSubstr("holds no samples"));
}

TEST(Comparator, MetricAbsPlusRel) {
  MetricTolerance m{"car1.sperling.lateral", 0.0, 1e-6};
  EXPECT_TRUE(compare_metric(m, "S0", "1", 2.53, 2.53 * (1 + 0.9e-6)).pass);
  const auto r = compare_metric(m, "S0", "1", 2.53, 2.53 * 1.01);
  EXPECT_FALSE(r.pass);
  EXPECT_THAT(r.message, HasSubstr("FAIL S0: metric car1.sperling.lateral[1]"));
  EXPECT_THAT(r.message, HasSubstr("golden = 2.53, new = 2.5553"));
  const auto nan = compare_metric(m, "S0", "1", 2.53, std::nan(""));
  EXPECT_FALSE(nan.pass);
  EXPECT_THAT(nan.message, HasSubstr("new value is not finite"));
}

TEST(Comparator, NormNamesRoundTrip) {
  for (Norm n : {Norm::max_abs, Norm::max_rel, Norm::rms, Norm::rms_rel, Norm::correlation,
                 Norm::band_db})
    EXPECT_EQ(parse_norm(norm_name(n)), n);
  EXPECT_FALSE(parse_norm("l2").has_value());
}

}  // namespace comparator_test

// docs/model.md §10.9: the Welch estimator against closed forms — Parseval on white noise, and the exact
// spectrum and variance of a first-order autoregressive (AR(1)) process, sampled against time and
// against distance (units).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "model/metrics/spectrum.hpp"
#include "reference/analytic/spectral_moments.hpp"
#include "suites/support/rel_near.hpp"

namespace psd_closed_form_test {

using namespace ttdyn::metrics;
namespace ref = ttdyn::reference::spectral;

// The 2 % for Parseval on white noise (the scatter of the Welch integral: suites/unit/metrics).
constexpr double kWhiteNoiseParseval = 0.02;
// A 64-line band mean of the AR(1) estimate scatters ≈ 1 % (K = 255 segments): 4 % is ≈ 4σ.
constexpr double kAr1BandMean = 0.04;
// AR(1) sample variance scatters ≈ 0.9 %, removing each segment's mean takes ≈ 0.5 % more: 2 %.
constexpr double kAr1Variance = 0.02;

// x_n = φ x_{n−1} + e_n, e ~ N(0, σe²). Closed forms: variance σe²/(1 − φ²); one-sided density at
// spacing h: S(f) = 2 h σe² / (1 − 2φ cos(2π f h) + φ²).
std::vector<double> ar1(double phi, double sigma_e, std::size_t n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> d(0.0, sigma_e);
  std::vector<double> x(n);
  double prev = 0.0;
  for (std::size_t i = 0; i < 1000; ++i) prev = phi * prev + d(gen);  // forget the start
  for (auto& v : x) v = prev = phi * prev + d(gen);
  return x;
}

double ar1_density(double phi, double sigma_e, double h, double f) {
  return 2.0 * h * sigma_e * sigma_e / (1.0 - 2.0 * phi * std::cos(2.0 * std::numbers::pi * f * h) + phi * phi);
}

// White noise, the check: Σ S Δf = variance within 2 % (see unit test for the statistics).
TEST(PsdClosedForm, ParsevalWhiteNoise) {
  std::mt19937_64 gen(99);
  std::normal_distribution<double> d(0.0, 0.3);
  std::vector<double> x(1 << 16);
  for (auto& v : x) v = d(gen);
  const auto S = welch_psd(x, 1.0 / 500.0, {2000, 0.5});  // 4 s segments at 500 Hz
  const double integral = band_power(S, 0.0, 1e9);
  std::printf("[white noise] Welch integral / variance = %.5f\n", integral / ref::variance(x));
  EXPECT_REL_NEAR(integral, ref::variance(x), kWhiteNoiseParseval);
}

// AR(1), φ = 0.9 (a red spectrum spanning 19× in level), 2^18 samples, 2048-sample segments (K = 255
// half-overlapping): the Welch estimate averaged over bands of 64 lines follows the closed-form density
// within 4 % (per-line scatter ≈ 1/sqrt(K) ≈ 6 %; Hann lines are correlated over ≈ 1.5 lines, so a band
// holds ≈ 43 independent values and scatters ≈ 1 %: 4 % is ≈ 4σ for each of the 16 bands; leakage
// bias is far smaller for this smooth spectrum). Its integral equals the closed-form variance within
// 2 % (sample-variance scatter ≈ 0.9 % at this length; removing each segment's mean takes ≈ S(0)/L·h
// ≈ 0.5 % more). Same samples read with h = 1/500 s and h = 0.25 m: identical ratios, densities in
// unit²/Hz resp. unit²·m.
TEST(PsdClosedForm, Ar1SpectrumAndVarianceTimeAndDistance) {
  const double phi = 0.9, se = 0.05;
  const auto x = ar1(phi, se, 1 << 18, 5);
  for (double h : {1.0 / 500.0, 0.25}) {
    const auto S = welch_psd(x, h, {2048, 0.5});
    double worst = 0.0;
    for (std::size_t k0 = 2; k0 + 64 < S.f.size(); k0 += 64) {
      double est = 0.0, exact = 0.0;
      for (std::size_t k = k0; k < k0 + 64; ++k) {
        est += S.value[k];
        exact += ar1_density(phi, se, h, S.f[k]);
      }
      worst = std::max(worst, std::abs(est / exact - 1.0));
      EXPECT_REL_NEAR(est, exact, kAr1BandMean) << "h=" << h << " f=" << S.f[k0];
    }
    const double var_exact = se * se / (1.0 - phi * phi);
    const double integral = band_power(S, 0.0, 1e9);
    std::printf("[AR(1) phi=0.9] h=%g: worst 64-line band error %.2f %%, integral/variance = %.4f\n", h,
                100.0 * worst, integral / var_exact);
    EXPECT_REL_NEAR(integral, var_exact, kAr1Variance);
  }
}

}  // namespace psd_closed_form_test

// Amplitude spectrum convention and Welch PSD (docs/model.md §9, §10.9): what the numbers mean.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/metrics/spectrum.hpp"
#include "reference/analytic/spectral_moments.hpp"
#include "suites/support/rel_near.hpp"

namespace spectrum_test {

using namespace ttdyn::metrics;
namespace ref = ttdyn::reference::spectral;

// Parseval for Welch on white noise: the integral scatters ≈ 1/sqrt(K·L/2) ≈ 0.3 %; the 2 %.
constexpr double kParseval = 0.02;
// The mean over 400 lines of 255 segments scatters ≪ 1 %; 3 % allows for the Hann-window edge lines.
constexpr double kWhiteNoiseLevel = 0.03;
// Half-way between lines the Hann-windowed power spreads beyond ±4 lines by < 1 %.
constexpr double kHalfBinPower = 0.01;

std::vector<double> sinusoid(double a, double f, double dt, std::size_t n, double phase = 0.3,
                             double offset = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = offset + a * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) * dt + phase);
  return x;
}

std::vector<double> white_noise(double sigma, std::size_t n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> d(0.0, sigma);
  std::vector<double> x(n);
  for (auto& v : x) v = d(gen);
  return x;
}

// The Sperling index needs PEAK amplitudes: a sinusoid with a whole number of periods is one line of
// value a. Tolerance 1e-12: only FFT round-off separates the line from a.
TEST(AmplitudeSpectrum, SinusoidOnALineGivesItsPeakAmplitude) {
  const double dt = 0.002, a = 0.7, c = 0.25;
  const std::size_t n = 2500;  // 5 s → Δf = 0.2 Hz; 8 Hz is line 40
  const auto A = amplitude_spectrum(sinusoid(a, 8.0, dt, n, 0.3, c), dt);
  ASSERT_EQ(A.f.size(), n / 2 + 1);
  EXPECT_NEAR(A.f[40], 8.0, 1e-12);
  EXPECT_NEAR(A.value[40], a, 1e-12);
  EXPECT_NEAR(A.value[0], c, 1e-12);  // DC is not doubled
  for (std::size_t k = 1; k < A.f.size(); ++k)
    if (k != 40) {
      EXPECT_LT(A.value[k], 1e-12) << "line " << k;
    }
}

// Nyquist line of an even-length record is not doubled: (−1)^n of amplitude a reads a.
TEST(AmplitudeSpectrum, NyquistLineNotDoubled) {
  std::vector<double> x(64);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = (i % 2 ? -1.0 : 1.0) * 0.4;
  const auto A = amplitude_spectrum(x, 0.01);
  EXPECT_NEAR(A.value.back(), 0.4, 1e-12);
  EXPECT_NEAR(A.f.back(), 50.0, 1e-12);
}

// Odd record lengths (a window of round(5 s/dt) samples need not be even) take Eigen's generic FFT
// path: a sinusoid on line 40 of N = 2499 still reads its peak amplitude (no Nyquist line exists).
TEST(AmplitudeSpectrum, OddLength) {
  const std::size_t n = 2499;
  const double dt = 0.002, f = 40.0 / (n * dt);
  const auto A = amplitude_spectrum(sinusoid(0.3, f, dt, n), dt);
  ASSERT_EQ(A.f.size(), n / 2 + 1);
  EXPECT_NEAR(A.value[40], 0.3, 1e-12);
  EXPECT_LT(A.value.back(), 1e-12);
}

TEST(AmplitudeSpectrum, RejectsBadInput) {
  EXPECT_THROW(amplitude_spectrum({1.0}, 0.01), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum({1.0, 2.0}, 0.0), std::invalid_argument);
}

// Parseval for the Welch estimate of white noise: Σ S Δf = variance. The Welch average of 255
// half-overlapping 1024-sample segments has a relative error of the integral ≈ 1/sqrt(K·L/2) ≈ 0.3 %;
// 2 % (the tolerance) is many standard deviations.
TEST(WelchPsd, ParsevalWhiteNoise) {
  const double dt = 1e-3;
  const auto x = white_noise(2.0, 1 << 17, 7);
  const auto S = welch_psd(x, dt, {1024, 0.5});
  const double integral = band_power(S, 0.0, 1e9);
  EXPECT_REL_NEAR(integral, ref::variance(x), kParseval);
  EXPECT_NEAR(S.f[1] - S.f[0], 1.0 / (1024 * dt), 1e-12);
  EXPECT_NEAR(S.f.back(), 0.5 / dt, 1e-9);
}

// Units: the same samples read as a time signal (h = 1 ms) and as a distance signal (h = 0.25 m).
// Density levels must be 2σ²h (unit²/Hz resp. unit²·m) and frequencies k/(L h) (Hz resp. cycles/m);
// both integrate to the same variance. The mean level over 400 lines of an average of 255 segments
// scatters by ≪ 1 %; 3 % allows for the Hann-window edge lines.
TEST(WelchPsd, UnitsForTimeAndDistanceSampling) {
  const double sigma = 0.5;
  const auto x = white_noise(sigma, 1 << 17, 11);
  for (double h : {1e-3, 0.25}) {
    const auto S = welch_psd(x, h, {1024, 0.5});
    double level = 0.0;
    int count = 0;
    for (std::size_t k = 50; k < 450; ++k, ++count) level += S.value[k];
    level /= count;
    EXPECT_REL_NEAR(level, ref::white_noise_one_sided_density(sigma * sigma, h), kWhiteNoiseLevel)
        << "h=" << h;
    EXPECT_NEAR(S.f[10], 10.0 / (1024 * h), 1e-12 / h);
    EXPECT_REL_NEAR(band_power(S, 0.0, 1e9), ref::variance(x), kParseval) << "h=" << h;
  }
}

// A sinusoid's power a²/2 sits at its frequency: on a line, the Hann-windowed density puts it in the
// line and its two neighbours exactly (1 : 1/4 : 1/4 in amplitude), the peak height is (a²/2)/(1.5 Δf);
// half-way between lines the power spreads further but still sums to a²/2 within 1 % over ±4 lines.
TEST(WelchPsd, SinusoidPowerAtItsFrequency) {
  const double dt = 0.005, a = 1.3;
  const std::size_t L = 800;  // Δf = 0.25 Hz
  const auto on = welch_psd(sinusoid(a, 10.0, dt, 20 * L), dt, {L, 0.5});
  const double df = on.f[1];
  EXPECT_NEAR(band_power(on, 10.0 - 1.01 * df, 10.0 + 1.01 * df), ref::sinusoid_power(a), 1e-9);
  EXPECT_NEAR(on.value[40], ref::sinusoid_power(a) / (ref::hann_enbw_lines * df), 1e-9);

  const auto off = welch_psd(sinusoid(a, 10.125, dt, 20 * L), dt, {L, 0.5});
  EXPECT_REL_NEAR(band_power(off, 10.125 - 4 * df, 10.125 + 4 * df), ref::sinusoid_power(a),
                  kHalfBinPower);
}

// A band's mean and peak line values: a sinusoid on a line puts all its power a²/2 in that line
// and its two neighbours (Σ = (a²/2)/Δf), its peak (a²/2)/(1.5 Δf) on its own line; a band of 5
// lines around it has the mean (a²/2)/(5 Δf). A spacing rounded as a CSV rounds it (1 part in 1e12
// here) leaves the edge lines in.
TEST(BandLevel, MeanAndPeakOfTheLinesInTheBand) {
  const double a = 1.3, L_dt = 0.005 * (1.0 + 1e-12);
  const std::size_t L = 800;
  const auto S = welch_psd(sinusoid(a, 10.0, 0.005, 20 * L), L_dt, {L, 0.5});
  const double df = S.f[1], p = ref::sinusoid_power(a);
  const auto b = band_level(S, 9.5, 10.5);
  EXPECT_EQ(b.lines, 5u);
  EXPECT_NEAR(b.mean, p / (5.0 * df), 1e-9);
  EXPECT_NEAR(b.peak, p / (ref::hann_enbw_lines * df), 1e-9);
  EXPECT_EQ(band_level(S, 10.0, 10.0).lines, 1u);
  EXPECT_THROW(band_level(S, 10.05, 10.2), std::invalid_argument);
}

TEST(WelchPsd, RejectsBadParameters) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch_psd(x, 0.01, {4, 0.5}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.01, {200, 0.5}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.01, {64, 1.0}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, -1.0, {64, 0.5}), std::invalid_argument);
}

TEST(WelchPsd, SegmentLengthFromSeconds) {
  EXPECT_EQ(segment_samples_for(4.0, 0.005, 100000), 800u);
  EXPECT_EQ(segment_samples_for(4.0, 0.005, 500), 500u);  // short record: whole record
  EXPECT_THROW(segment_samples_for(0.0, 0.005, 500), std::invalid_argument);
}

// Same input, same bits (docs/model.md §8, determinism).
TEST(WelchPsd, Deterministic) {
  const auto x = white_noise(1.0, 5000, 3);
  const auto a = welch_psd(x, 0.01, {512, 0.5});
  const auto b = welch_psd(x, 0.01, {512, 0.5});
  EXPECT_EQ(a.value, b.value);
}

}  // namespace spectrum_test

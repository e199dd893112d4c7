// Zero-phase Butterworth low-pass (docs/model.md §9: forces filtered at 20 Hz before Q/P and ΔP/P̄).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "model/metrics/low_pass.hpp"
#include "suites/support/rel_near.hpp"

namespace low_pass_test {

using namespace ttdyn::metrics;

// Frequency warping of the bilinear design at 60 Hz of 2 kHz is 0.3 %: 2 % from the analog response.
constexpr double kAnalogWarping = 0.02;
// 2 Hz passes the 20 Hz zero-phase filter (|H|² ≈ 1 − 1e-8): the rest is margin for edge transients.
constexpr double kPassbandRms = 1e-3;

std::vector<double> sine(double a, double f, double dt, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a * std::sin(2.0 * std::numbers::pi * f * i * dt);
  return x;
}

double rms_mid(const std::vector<double>& x) {  // middle half: away from the edges
  double s = 0.0;
  const std::size_t i0 = x.size() / 4, i1 = 3 * x.size() / 4;
  for (std::size_t i = i0; i < i1; ++i) s += x[i] * x[i];
  return std::sqrt(s / static_cast<double>(i1 - i0));
}

// The pre-warped bilinear design puts the −3 dB point exactly at fc and has unit DC gain.
// Tolerance 1e-12: the identities are exact up to round-off.
TEST(Butterworth, CutoffAndDcGain) {
  for (int order : {1, 2, 3, 4, 6}) {
    const auto f = design_butterworth_low_pass(order, 20.0, 2000.0);
    EXPECT_NEAR(magnitude_response(f, 0.0), 1.0, 1e-12) << order;
    EXPECT_NEAR(magnitude_response(f, 20.0), 1.0 / std::sqrt(2.0), 1e-12) << order;
    // Far below Nyquist the digital filter follows the analog 1/sqrt(1 + (f/fc)^{2n}) closely
    // (frequency warping at 60 Hz of 2 kHz is 0.3 %): 2 % tolerance.
    const double analog = 1.0 / std::sqrt(1.0 + std::pow(3.0, 2 * order));
    EXPECT_REL_NEAR(magnitude_response(f, 60.0), analog, kAnalogWarping) << order;
  }
}

// Forward–backward squares the magnitude: a sine at fc comes out at half its amplitude, in phase.
// Measured over the middle half of 2 s at 20 Hz (40 periods): 0.5 % tolerance on the amplitude.
TEST(ZeroPhase, SquaresMagnitudeAndKeepsPhase) {
  const double dt = 1.0 / 2000.0;
  const auto x = sine(1.0, 20.0, dt, 4000);
  const auto y = zero_phase_low_pass(x, dt, 20.0, 4);
  EXPECT_NEAR(rms_mid(y) / rms_mid(x), 0.5, 0.005);
  // In phase: y ≈ 0.5·x sample by sample in the middle.
  for (std::size_t i = 1000; i < 3000; i += 37) EXPECT_NEAR(y[i], 0.5 * x[i], 5e-3) << i;

  const auto low = zero_phase_low_pass(sine(1.0, 2.0, dt, 4000), dt, 20.0, 4);
  EXPECT_REL_NEAR(rms_mid(low), 1.0 / std::sqrt(2.0), kPassbandRms);  // |H(0.1 fc)|² ≈ 1 − 1e-8
  const auto high = zero_phase_low_pass(sine(1.0, 100.0, dt, 4000), dt, 20.0, 4);
  EXPECT_LT(rms_mid(high), 1e-5);  // (20/100)^16 ≈ 6.6e-12 of the amplitude
}

// A symmetric pulse keeps its peak at the same sample (zero phase) and a constant record stays
// constant to the last sample (edge handling: steady-state start, odd reflection).
TEST(ZeroPhase, PeakStaysPutAndEdgesDoNotRing) {
  const double dt = 1e-3;
  std::vector<double> x(3001);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = (static_cast<double>(i) - 1500.0) * dt;
    x[i] = 70e3 + 20e3 * std::exp(-t * t / (2 * 0.02 * 0.02));  // wheel load with a 20 ms bump
  }
  const auto y = zero_phase_low_pass(x, dt, 20.0, 4);
  const auto peak = std::max_element(y.begin(), y.end()) - y.begin();
  EXPECT_EQ(peak, 1500);
  EXPECT_LT(y[1500], x[1500]);  // smoothed
  EXPECT_NEAR(y.front(), 70e3, 1e-6 * 70e3);
  EXPECT_NEAR(y.back(), 70e3, 1e-6 * 70e3);
  const std::vector<double> c(500, 3.5);
  for (double v : zero_phase_low_pass(c, dt, 20.0, 4)) EXPECT_NEAR(v, 3.5, 1e-12);
}

// At the solver's rate (Δt = 1.4e-5 s, fs = 71.4 kHz) a 20 Hz cut-off puts the poles within 2e-3 of
// z = 1; the biquad cascade must still give the textbook response: 2 Hz passes (|H|² = 1 − 1e-16),
// 20 Hz is halved, 200 Hz is gone (|H|² ≈ 1e-16, so anything above round-off level would be a
// precision failure; 1e-6 leaves room for the edge transient outside the measured middle half).
TEST(ZeroPhase, WellConditionedAtSolverRate) {
  const double dt = 1.4e-5;
  const std::size_t n = 2 * 71429;  // 2 s
  const auto pass = zero_phase_low_pass(sine(1.0, 2.0, dt, n), dt, 20.0, 4);
  EXPECT_REL_NEAR(rms_mid(pass), rms_mid(sine(1.0, 2.0, dt, n)), kPassbandRms);
  const auto half = zero_phase_low_pass(sine(1.0, 20.0, dt, n), dt, 20.0, 4);
  EXPECT_NEAR(rms_mid(half) / rms_mid(sine(1.0, 20.0, dt, n)), 0.5, 5e-3);
  const auto stop = zero_phase_low_pass(sine(1.0, 200.0, dt, n), dt, 20.0, 4);
  EXPECT_LT(rms_mid(stop), 1e-6);
}

TEST(ZeroPhase, RejectsBadParameters) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(zero_phase_low_pass(x, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(zero_phase_low_pass(x, 1e-3, 600.0), std::invalid_argument);  // above Nyquist
  EXPECT_THROW(zero_phase_low_pass(x, 1e-3, 20.0, 0), std::invalid_argument);
  EXPECT_THROW(zero_phase_low_pass({1.0}, 1e-3, 20.0), std::invalid_argument);
}

}  // namespace low_pass_test

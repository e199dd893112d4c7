// docs/model.md §10.9: Sperling index of pure sinusoids vs the closed forms of
// reference/analytic/sperling_sinusoid.hpp, for every branch of both weightings, both window lengths,
// integer and non-integer numbers of periods; two sinusoids; filter form vs spectral form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "model/metrics/sperling.hpp"
#include "reference/analytic/sperling_sinusoid.hpp"
#include "suites/support/rel_near.hpp"

namespace sperling_closed_form_test {

using namespace ttdyn::metrics;
namespace ref = ttdyn::reference::sperling;

constexpr double dt = 1.0 / 500.0;  // 500 Hz: car-body output rate, 40 Hz band well resolved

// Whole periods: exact lines, round-off only; not the 1 %, which hides RMS-for-peak (−10 %).
constexpr double kIntegerPeriods = 1e-6;
// Half-bin sinusoid: the finite geometric sum gives the exact line amplitudes, so round-off only.
constexpr double kDirichletLines = 1e-9;
// Half-bin, filter form: energy kept but for lines leaked outside 0.5–40 Hz, B varying across lines.
constexpr double kFilterFormHalfBin = 0.015;
// Two sinusoids on separate lines: the 10th-power sum is exact, so the closed forms' round-off.
constexpr double kTenthPowerSum = 1e-6;
// White noise: each window's W from ≈ 200 Rayleigh-distributed lines, averaged over ≥ 10 windows.
constexpr double kNoiseWindowMean = 0.02;
// The filter form does not depend on the window length: its 5 s and 18 s means within 1 %.
constexpr double kFilterFormWindowLength = 0.01;

std::vector<double> sinusoid(double a, double f, double seconds, double phase = 0.7) {
  std::vector<double> x(static_cast<std::size_t>(std::llround(seconds / dt)));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = a * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) * dt + phase);
  return x;
}

ref::Branch branch(RideDirection d) {
  return d == RideDirection::vertical ? ref::Branch::vertical : ref::Branch::lateral;
}

struct Case {
  RideDirection dir;
  double f;  // Hz
};

// 1, 2 Hz: first branch of both; 8 Hz: second branch of both; 15 Hz: second (vertical); 22 Hz:
// third vertical / second lateral; 30 Hz: third of both.
const Case cases[] = {
    {RideDirection::vertical, 1.0}, {RideDirection::vertical, 2.0}, {RideDirection::vertical, 8.0},
    {RideDirection::vertical, 15.0}, {RideDirection::vertical, 22.0}, {RideDirection::vertical, 30.0},
    {RideDirection::lateral, 1.0},  {RideDirection::lateral, 2.0},  {RideDirection::lateral, 8.0},
    {RideDirection::lateral, 15.0},  {RideDirection::lateral, 22.0},  {RideDirection::lateral, 30.0},
};

// Integer number of periods per window (all test frequencies are multiples of 1/5 s and 1/18 s):
// the line is exact, so both forms reproduce their closed forms to round-off; the 1 % is
// asserted as 1e-6 relative here because anything looser would hide a convention error (e.g. RMS
// instead of peak amplitude moves W by 2^{-0.15} = −10 %).
TEST(SperlingClosedForm, SinusoidIntegerPeriodsBothFormsBothWindows) {
  const double a = 0.35;  // m/s² peak
  for (double window : {5.0, 18.0}) {
    for (const Case& c : cases) {
      const auto x = sinusoid(a, c.f, 2.0 * window);
      const auto spec = sperling_index(x, dt, c.dir, {window, SperlingMethod::spectral});
      const auto filt = sperling_index(x, dt, c.dir, {window, SperlingMethod::filter});
      const double Ws = ref::W_spectral(a, c.f, branch(c.dir));
      const double Wf = ref::W_filter(a, c.f, branch(c.dir));
      ASSERT_EQ(spec.window_W.size(), 2u);
      EXPECT_REL_NEAR(spec.W_max, Ws, kIntegerPeriods) << "f=" << c.f << " window=" << window;
      EXPECT_REL_NEAR(spec.window_W[0], Ws, kIntegerPeriods);
      EXPECT_REL_NEAR(filt.W_max, Wf, kIntegerPeriods) << "f=" << c.f << " window=" << window;
      if (window == 5.0)
        std::printf("[sinusoid a=%.2f] %-8s f=%5.1f Hz  W_spectral=%.4f (closed %.4f)  W_filter=%.4f "
                    "(closed %.4f)  filter/spectral=%.3f\n",
                    a, c.dir == RideDirection::vertical ? "vertical" : "lateral", c.f, spec.W_max, Ws,
                    filt.W_max, Wf, Wf / Ws);
    }
  }
}

// Non-integer number of periods: the sinusoid sits half-way between two lines of the 5 s window
// (f + 0.1 Hz). The rectangular window leaks its amplitude and the cube-sum drops to 14ζ(3)/π³ of a³,
// so the spectral form reads 0.9407 of the closed form (F/f varies over the few lines carrying the
// cubes: ±1.5 % allowed around that prediction). The line amplitudes from the closed-form geometric sum
// (exact for the finite N, both frequency terms, independent of the FFT) must match to 1e-9. The filter form conserves energy: its W stays
// within 1.5 % of the closed form (the energy of the leaked lines is all inside the band except for
// those that fall outside 0.5–40 Hz, and B varies across the lines).
TEST(SperlingClosedForm, SinusoidNonIntegerPeriodsWindowingEffect) {
  const double a = 0.35, window = 5.0, N = window / dt;
  const double predicted = std::pow(ref::half_bin_cube_sum_factor(), 0.1);
  for (const Case& c : cases) {
    const double f = c.f + 0.1;
    const auto x = sinusoid(a, f, window, 0.0);
    const auto spec = sperling_index(x, dt, c.dir, {window, SperlingMethod::spectral});
    const auto filt = sperling_index(x, dt, c.dir, {window, SperlingMethod::filter});
    const double Ws = ref::W_spectral(a, f, branch(c.dir));
    // Exact line amplitudes from the closed-form geometric sum, then the spectral form over the band.
    double sum = 0.0;
    const double k0 = f * window;
    for (int k = 1; k <= static_cast<int>(N / 2); ++k) {
      const double fk = k / window;
      const double Ak = ref::rectangular_window_line_amplitude(a, 0.0, k0, k, N);
      const double Fk = ref::F(fk, branch(c.dir));
      if (Fk > 0.0) sum += Ak * Ak * Ak * Fk / fk;
    }
    const double W_dirichlet = 3.57 * std::pow(sum, 0.1);
    EXPECT_NEAR(spec.W_max / Ws, predicted, 0.015) << "f=" << f;
    EXPECT_REL_NEAR(spec.W_max, W_dirichlet, kDirichletLines) << "f=" << f;
    EXPECT_REL_NEAR(filt.W_max, ref::W_filter(a, f, branch(c.dir)), kFilterFormHalfBin) << "f=" << f;
    std::printf("[half-bin] %-8s f=%5.1f Hz  spectral/closed=%.4f (14zeta3/pi^3 predicts %.4f)  "
                "filter/closed=%.4f\n",
                c.dir == RideDirection::vertical ? "vertical" : "lateral", f, spec.W_max / Ws, predicted,
                filt.W_max / ref::W_filter(a, f, branch(c.dir)));
  }
}

// Two sinusoids on lines combine by the 10th-power sum (the lines are separate, so it is exact).
TEST(SperlingClosedForm, TwoSinusoidsCombineByTenthPowerSum) {
  for (RideDirection d : {RideDirection::vertical, RideDirection::lateral}) {
    auto x = sinusoid(0.30, 2.0, 10.0, 0.1);
    const auto y = sinusoid(0.20, 8.0, 10.0, 1.9);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
    const auto r = sperling_index(x, dt, d);
    const double expected = ref::combine({ref::W_spectral(0.30, 2.0, branch(d)),
                                          ref::W_spectral(0.20, 8.0, branch(d))});
    EXPECT_REL_NEAR(r.W_max, expected, kTenthPowerSum);
    // and not the plain sum or the larger of the two
    EXPECT_GT(r.W_max, std::max(ref::W_spectral(0.30, 2.0, branch(d)), ref::W_spectral(0.20, 8.0, branch(d))));
  }
}

// Broadband: Gaussian white noise (σ = 0.1 m/s², 500 Hz, 180 s). For a Gaussian signal of one-sided
// density S the line amplitudes are Rayleigh with E[A²] = 2SΔf, E[A³] = Γ(5/2)(2SΔf)^{3/2}, so
//   spectral: E[W¹⁰] ≈ 3.57¹⁰ Σ Γ(5/2)(2SΔf)^{3/2} F/f    filter: W = 4.42 (Σ B² S Δf)^{0.15}.
// Each form matches its expectation (mean over windows, 2 %: ~200 lines per window and ≥ 10 windows);
// the spectral form scales as Δf^{1/20}, so 5 s windows read (18/5)^{0.05} = 1.066 × the 18 s value,
// the filter form does not depend on the window (1 %). The agreement between the forms is stated
// from the numbers printed (it depends on the window for the reason above).
TEST(SperlingClosedForm, FilterFormVsSpectralFormOnBroadbandNoise) {
  const double sigma = 0.1, T = 180.0;
  std::mt19937_64 gen(2026);
  std::normal_distribution<double> nd(0.0, sigma);
  std::vector<double> x(static_cast<std::size_t>(T / dt));
  for (auto& v : x) v = nd(gen);
  const double S = 2.0 * sigma * sigma * dt;  // one-sided density [(m/s²)²/Hz]
  const double gamma52 = 0.75 * std::sqrt(std::numbers::pi);

  for (RideDirection d : {RideDirection::vertical, RideDirection::lateral}) {
    double mean_spec[2], mean_filt[2];
    const double windows[2] = {5.0, 18.0};
    for (int w = 0; w < 2; ++w) {
      const auto rs = sperling_index(x, dt, d, {windows[w], SperlingMethod::spectral});
      const auto rf = sperling_index(x, dt, d, {windows[w], SperlingMethod::filter});
      mean_spec[w] = mean_filt[w] = 0.0;
      for (double v : rs.window_W) mean_spec[w] += v / static_cast<double>(rs.window_W.size());
      for (double v : rf.window_W) mean_filt[w] += v / static_cast<double>(rf.window_W.size());
      const double df = 1.0 / windows[w];
      double s10 = 0.0, ms = 0.0;
      for (int k = 1; k * df <= 40.0; ++k) {
        const double f = k * df;
        const double F = ref::F(f, branch(d));
        if (F == 0.0) continue;
        s10 += gamma52 * std::pow(2.0 * S * df, 1.5) * F / f;
        ms += std::pow(ref::B(f, branch(d)), 2) * S * df;
      }
      const double Ws_expected = 3.57 * std::pow(s10, 0.1);
      const double Wf_expected = 4.42 * std::pow(ms, 0.15);
      EXPECT_REL_NEAR(mean_spec[w], Ws_expected, kNoiseWindowMean) << "window " << windows[w];
      EXPECT_REL_NEAR(mean_filt[w], Wf_expected, kNoiseWindowMean) << "window " << windows[w];
      std::printf("[noise sigma=0.1] %-8s window=%4.1f s  W_spectral=%.4f (expect %.4f)  "
                  "W_filter=%.4f (expect %.4f)  filter/spectral=%.3f\n",
                  d == RideDirection::vertical ? "vertical" : "lateral", windows[w], mean_spec[w],
                  Ws_expected, mean_filt[w], Wf_expected, mean_filt[w] / mean_spec[w]);
    }
    EXPECT_NEAR(mean_spec[0] / mean_spec[1], std::pow(18.0 / 5.0, 0.05), 0.01);
    EXPECT_REL_NEAR(mean_filt[0], mean_filt[1], kFilterFormWindowLength);
  }
}

}  // namespace sperling_closed_form_test

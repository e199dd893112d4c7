// docs/model.md §10.9: the time-domain realization of Sperling's weighting B(f) against the closed form of
// the filter form for sinusoids, and against the frequency-domain filter form on an in-band multisine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "model/metrics/sperling.hpp"
#include "model/metrics/sperling_filter.hpp"
#include "reference/analytic/sperling_sinusoid.hpp"
#include "suites/support/rel_near.hpp"

namespace sperling_filter_time_domain_test {

using namespace ttdyn::metrics;
namespace ref = ttdyn::reference::sperling;

constexpr double sample_dt = 1.0 / 500.0;

// Bilinear frequency warping at 500 Hz: ≤ 1.2 % in B up to 30 Hz, ≤ 0.4 % in W; 1 % with margin.
constexpr double kSinusoidWarping = 0.01;
// The same in-band signal through both filter forms: warping ≤ 0.6 % in W at 40 Hz.
constexpr double kMultisineWarping = 0.01;

ref::Branch ride_branch(RideDirection d) {
  return d == RideDirection::vertical ? ref::Branch::vertical : ref::Branch::lateral;
}

// After the start-up transient (first window dropped), the causal weighting filter's RMS gives
// W = 4.42 (B a/√2)^{0.3}: 1 % in W covers the bilinear frequency warping at 500 Hz (≤ 1.2 % in B
// up to 30 Hz → ≤ 0.4 % in W) with margin; the other windows are identical in steady state.
TEST(SperlingFilterTimeDomain, SinusoidsMatchClosedForm) {
  const double a = 0.35;
  for (RideDirection d : {RideDirection::vertical, RideDirection::lateral}) {
    for (double f : {1.0, 2.0, 8.0, 15.0, 22.0, 30.0}) {
      std::vector<double> x(static_cast<std::size_t>(20.0 / sample_dt));
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = a * std::sin(2.0 * std::numbers::pi * f * i * sample_dt);
      const auto r = sperling_filter_form_time_domain(x, sample_dt, d, {5.0});
      ASSERT_EQ(r.window_W.size(), 4u);
      const double closed = ref::W_filter(a, f, ride_branch(d));
      for (std::size_t w = 1; w < 4; ++w)
        EXPECT_REL_NEAR(r.window_W[w], closed, kSinusoidWarping) << "f=" << f;
      std::printf("[time-domain B] %-8s f=%5.1f Hz  W=%.4f closed=%.4f ratio=%.4f\n",
                  d == RideDirection::vertical ? "vertical" : "lateral", f, r.window_W[2], closed,
                  r.window_W[2] / closed);
    }
  }
}

// A multisine of 150 lines between 0.6 and 39.8 Hz with random phases (all content inside the band,
// whole periods in each 5 s window): the time-domain filter and the frequency-domain filter form
// see the same signal, so they must agree within 1 % (warping ≤ 0.6 % in W at 40 Hz).
TEST(SperlingFilterTimeDomain, AgreesWithFrequencyDomainFormInBand) {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  std::vector<double> x(static_cast<std::size_t>(30.0 / sample_dt), 0.0);
  for (int k = 3; k <= 199; k += 1) {
    if (k % 4 == 0) continue;  // leave gaps so the spectrum is not flat
    const double f = 0.2 * k, ph = phase(gen), amp = 0.02 / std::sqrt(f);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += amp * std::sin(2.0 * std::numbers::pi * f * i * sample_dt + ph);
  }
  for (RideDirection d : {RideDirection::vertical, RideDirection::lateral}) {
    const auto td = sperling_filter_form_time_domain(x, sample_dt, d, {5.0});
    const auto fd = sperling_index(x, sample_dt, d, {5.0, SperlingMethod::filter});
    for (std::size_t w = 1; w < td.window_W.size(); ++w)
      EXPECT_REL_NEAR(td.window_W[w], fd.window_W[w], kMultisineWarping) << "window " << w;
    std::printf("[multisine] %-8s time-domain W=%.4f frequency-domain W=%.4f\n",
                d == RideDirection::vertical ? "vertical" : "lateral", td.window_W[3], fd.window_W[3]);
  }
}

}  // namespace sperling_filter_time_domain_test

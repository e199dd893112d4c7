// The extreme of a sampled smooth signal (model/metrics/sampled_peak.hpp) against a tone's known
// amplitude, at every phase of the samples relative to the peak.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "model/metrics/sampled_peak.hpp"

namespace sampled_peak_test {

using ttdyn::metrics::interpolated_extreme;
constexpr double kPi = std::numbers::pi;

TEST(SampledPeak, A30HzToneAt1kHzIsFoundBetweenItsSamples) {
  const double f = 30.0, fs = 1000.0;
  double worst_sample = 0.0, worst_vertex = 0.0;
  for (int k = 0; k <= 50; ++k) {
    // The peak falls k/50 of a step after a sample.
    const double phase = -2.0 * kPi * f / fs * (k / 50.0);
    std::vector<double> x(40);
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = std::cos(2.0 * kPi * f * static_cast<double>(i) / fs + phase);
    std::size_t imax = 5;  // the largest sample of the first full period after index 5
    for (std::size_t i = 5; i < 5 + 34; ++i)
      if (x[i] > x[imax]) imax = i;
    worst_sample = std::max(worst_sample, 1.0 - x[imax]);
    worst_vertex = std::max(worst_vertex, std::abs(1.0 - interpolated_extreme(x, imax)));
  }
  // The largest sample falls short by up to 1 − cos(π f / fs) (the peak half a step away).
  EXPECT_NEAR(worst_sample, 1.0 - std::cos(kPi * f / fs), 2e-4);
  EXPECT_LT(worst_vertex, 5e-5);  // 3.9e-5 with the peak half a step away
  EXPECT_LT(worst_vertex, 0.03 * worst_sample);
}

TEST(SampledPeak, MinimaAndEndsAndNonExtremes) {
  const std::vector<double> x{3.0, 1.0, 2.0, 5.0};
  // A minimum: parabola through (−1,3), (0,1), (1,2) has its vertex at 0.9 below... value 0.9375.
  EXPECT_DOUBLE_EQ(interpolated_extreme(x, 1), 1.0 - 0.25 * (3.0 - 2.0) * (0.5 * 1.0 / 3.0));
  EXPECT_EQ(interpolated_extreme(x, 0), 3.0);  // an end
  EXPECT_EQ(interpolated_extreme(x, 3), 5.0);
  EXPECT_EQ(interpolated_extreme(x, 2), 2.0);  // not an extreme: the sample itself
}

}  // namespace sampled_peak_test

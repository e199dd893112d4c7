// Sperling index: band, branch edges, windows and argument checks (docs/model.md §9). The closed-form
// comparisons are in suites/analytic/metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "model/metrics/sperling.hpp"
#include "suites/support/rel_near.hpp"

namespace sperling_unit_test {

using namespace ttdyn::metrics;

// The published table's branches meet at their edges (5.9 Hz vertical, 5.4 Hz lateral) within 5 %.
constexpr double kBranchesMeet = 0.05;

TEST(SperlingCorrection, BranchesAndBand) {
  using D = RideDirection;
  EXPECT_EQ(sperling_correction(0.4, D::vertical), 0.0);
  EXPECT_EQ(sperling_correction(41.0, D::lateral), 0.0);
  EXPECT_DOUBLE_EQ(sperling_correction(2.0, D::vertical), 0.325 * 4.0);
  EXPECT_DOUBLE_EQ(sperling_correction(10.0, D::vertical), 4.0);
  EXPECT_DOUBLE_EQ(sperling_correction(30.0, D::vertical), 1.0);
  EXPECT_DOUBLE_EQ(sperling_correction(2.0, D::lateral), 3.2);
  EXPECT_DOUBLE_EQ(sperling_correction(10.0, D::lateral), 6.5);
  EXPECT_DOUBLE_EQ(sperling_correction(30.0, D::lateral), 1.0);
  // Edges belong to the lower branch; the table's branches meet within 5 % there.
  EXPECT_DOUBLE_EQ(sperling_correction(5.9, D::vertical), 0.325 * 5.9 * 5.9);
  EXPECT_REL_NEAR(sperling_correction(5.9, D::vertical), sperling_correction(5.9001, D::vertical),
                  kBranchesMeet);
  EXPECT_REL_NEAR(sperling_correction(5.4, D::lateral), sperling_correction(5.4001, D::lateral),
                  kBranchesMeet);
}

// The record is cut into consecutive windows; each window's W is reported and the maximum is W.
// A sinusoid whose amplitude doubles after 10 s: windows 0–1 and 2–3 differ by 2^{0.3} exactly
// (W ∝ a^{0.3}; the 8 Hz line is exact in 5 s windows).
TEST(SperlingIndex, WindowsAndMaximum) {
  const double dt = 0.005;
  std::vector<double> a(4000 + 17);  // 20.085 s: the 0.085 s tail is not a window
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = (i < 2000 ? 0.1 : 0.2) * std::sin(2.0 * std::numbers::pi * 8.0 * i * dt);
  const auto r = sperling_index(a, dt, RideDirection::vertical);
  ASSERT_EQ(r.window_W.size(), 4u);
  EXPECT_EQ(r.window_samples, 1000u);
  EXPECT_DOUBLE_EQ(r.window_start_s[2], 10.0);
  EXPECT_NEAR(r.window_W[0], r.window_W[1], 1e-9);
  EXPECT_NEAR(r.window_W[2] / r.window_W[0], std::pow(2.0, 0.3), 1e-9);
  EXPECT_DOUBLE_EQ(r.W_max, r.window_W[3]);
}

TEST(SperlingIndex, RejectsBadArguments) {
  const std::vector<double> a(100, 0.0);
  EXPECT_THROW(sperling_index(a, 0.0, RideDirection::lateral), std::invalid_argument);
  EXPECT_THROW(sperling_index(a, 0.01, RideDirection::lateral, {-5.0}), std::invalid_argument);
  EXPECT_THROW(sperling_index(a, 0.01, RideDirection::lateral, {5.0}), std::invalid_argument);  // 1 s record
}

}  // namespace sperling_unit_test

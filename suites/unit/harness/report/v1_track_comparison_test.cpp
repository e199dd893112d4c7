// The V1 flexible-vs-equivalent claims (paper Figs. 9–10): the peak measure, the two criteria and
// their edges, and the low-pass option, on synthetic series whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/harness/report/v1_track_comparison.hpp"

namespace v1_track_comparison_test {

using namespace ttdyn::harness::report;
using ttdyn::system::ChannelTable;

// t on 1 kHz over 2 s; channel "f" = base + a·sin(2π·2 t) + spike (one sample of height s at 1 s).
ChannelTable series(double a, double spike, double base = 0.0) {
  ChannelTable t;
  t.channels.push_back({"t", "s", {}});
  t.channels.push_back({"f", "N", {}});
  t.channels.push_back({"g", "N", {}});
  for (int i = 0; i <= 2000; ++i) {
    const double s = i * 1e-3;
    t.channels[0].values.push_back(s);
    t.channels[1].values.push_back(base + a * std::sin(2 * M_PI * 2 * s) + (i == 1000 ? spike : 0.0));
    t.channels[2].values.push_back(-0.5 * a);
  }
  return t;
}

TEST(V1Claims, PeakIsTheLargestMagnitudeOverAllChannels) {
  PeakQuantity q{"f", {"f", "g"}, "N", 0.0, ClaimKind::slightly_larger};
  EXPECT_DOUBLE_EQ(peak_magnitude(series(3.0, 0.0), q), 3.0);   // sin(2π·2·0.125) = 1 is sampled
  EXPECT_DOUBLE_EQ(peak_magnitude(series(3.0, -10.0), q), 10.0);  // negative spike counts
  q.channels = {"missing"};
  EXPECT_THROW(peak_magnitude(series(1.0, 0.0), q), std::out_of_range);
}

TEST(V1Claims, LowPassRemovesASpikeButKeepsASlowPeak) {
  // A one-sample spike of 10 on a 2 Hz sine of amplitude 1: raw peak 10 + sin(2π·2·1 s) = 10. The
  // 30 Hz low-pass spreads the spike's area (10 × 1 ms) over ≈ 1/(2·30 Hz): it adds at most
  // ≈ 2·fc·dt·10 = 0.6 (the filter's impulse-response peak), so the peak stays below 1.7.
  PeakQuantity q{"f", {"f"}, "N", 0.0, ClaimKind::about_ten_percent_more};
  EXPECT_NEAR(peak_magnitude(series(1.0, 10.0), q), 10.0, 1e-12);
  q.low_pass_hz = 30.0;
  const double lp = peak_magnitude(series(1.0, 10.0), q);
  EXPECT_LT(lp, 1.7);
  EXPECT_GT(lp, 0.99);
  EXPECT_NEAR(peak_magnitude(series(1.0, 0.0), q), 1.0, 0.01);  // 2 Hz passes unchanged
}

TEST(V1Claims, CriteriaAndTheirEdges) {
  EXPECT_FALSE(claim_holds(ClaimKind::slightly_larger, 0.0));
  EXPECT_TRUE(claim_holds(ClaimKind::slightly_larger, 0.04));
  EXPECT_TRUE(claim_holds(ClaimKind::slightly_larger, 0.20));
  EXPECT_FALSE(claim_holds(ClaimKind::slightly_larger, 0.21));
  EXPECT_FALSE(claim_holds(ClaimKind::slightly_larger, -0.01));
  EXPECT_FALSE(claim_holds(ClaimKind::about_ten_percent_more, 0.049));
  EXPECT_TRUE(claim_holds(ClaimKind::about_ten_percent_more, 0.10));
  EXPECT_FALSE(claim_holds(ClaimKind::about_ten_percent_more, 0.151));
  EXPECT_FALSE(claim_holds(ClaimKind::about_ten_percent_more, -0.10));
}

TEST(V1Claims, RowStatesBothPeaksTheDifferenceAndTheVerdict) {
  const PeakQuantity q{"force", {"f"}, "N", 0.0, ClaimKind::about_ten_percent_more};
  const ClaimRow holds = compare_peaks(series(1.1e3, 0.0), series(1.0e3, 0.0), q, "case");
  EXPECT_TRUE(holds.holds);
  EXPECT_NE(holds.our_value.find("1.1 vs 1 kN (+10.0 %)"), std::string::npos) << holds.our_value;
  const ClaimRow fails = compare_peaks(series(0.9e3, 0.0), series(1.0e3, 0.0), q, "case");
  EXPECT_FALSE(fails.holds);
  EXPECT_NE(fails.our_value.find("-10.0 %"), std::string::npos) << fails.our_value;
}

}  // namespace v1_track_comparison_test

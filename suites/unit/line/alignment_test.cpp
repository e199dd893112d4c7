// Track alignment (docs/model.md §3, §4): curvature and cant of tangent / transition / circle, signs,
// derivatives, heading, relative frames, the linear-ramp cant-rate jumps.
#include <gtest/gtest.h>

#include <cmath>

#include "model/line/alignment.hpp"

namespace {

using namespace ttdyn::line;

// docs/model.md §9 V4: 200 m tangent, 490 m transition, R = 9000 m × 400 m with 125 mm cant, 490 m, 200 m.
Alignment v4(RampShape ramp = RampShape::half_cosine, CurveHand hand = CurveHand::right) {
  return Alignment({{SegmentKind::tangent, 200.0},
                    {SegmentKind::transition, 490.0},
                    {SegmentKind::circle, 400.0, 9000.0, 0.125, hand},
                    {SegmentKind::transition, 490.0},
                    {SegmentKind::tangent, 200.0}},
                   ramp);
}

TEST(Alignment, CircleValuesAndSigns) {
  const Alignment a = v4();
  const auto c = a.at(900.0);
  EXPECT_DOUBLE_EQ(c.curvature, 1.0 / 9000.0);  // right-hand: κ > 0
  EXPECT_NEAR(c.cant_angle, std::asin(0.125 / 1.5), 1e-15);  // left rail high: φ_se > 0
  EXPECT_EQ(c.dcant_ds, 0.0);
  const auto l = v4(RampShape::half_cosine, CurveHand::left).at(900.0);
  EXPECT_DOUBLE_EQ(l.curvature, -1.0 / 9000.0);
  EXPECT_NEAR(l.cant_angle, -std::asin(0.125 / 1.5), 1e-15);
  EXPECT_EQ(a.at(100.0).curvature, 0.0);
  EXPECT_EQ(a.at(1700.0).cant_angle, 0.0);
  EXPECT_EQ(a.at(-50.0).curvature, 0.0);  // before the line: tangent continues
}

TEST(Alignment, HalfCosineTransitionIsSmoothAtItsEnds) {
  const Alignment a = v4();
  const auto mid = a.at(200.0 + 245.0);
  EXPECT_NEAR(mid.curvature, 0.5 / 9000.0, 1e-15);
  EXPECT_NEAR(std::sin(mid.cant_angle) * 1.5, 0.0625, 1e-12);  // half the cant height
  // Slopes vanish at both ends (no φ̈_se impulse), and are largest mid-ramp: π/2·h/L.
  EXPECT_NEAR(a.at(200.0).dcant_ds, 0.0, 1e-15);
  EXPECT_NEAR(a.at(690.0).dcurvature_ds, 0.0, 1e-15);
  EXPECT_NEAR(mid.dcurvature_ds, M_PI / 2.0 / 9000.0 / 490.0, 1e-15);
  EXPECT_EQ(a.cant_rate_jumps(100.0, 1000.0), 0.0);
}

TEST(Alignment, DerivativesMatchFiniteDifferences) {
  const Alignment a = v4();
  const double h = 1e-3;
  for (double s : {230.0, 400.0, 600.0, 1200.0, 1500.0}) {
    const auto p = a.at(s + h), m = a.at(s - h), c = a.at(s);
    // Central differences: error O(h²·f''') ≈ 1e−6·(π/L)³·φ ≈ 1e−15; tolerance 1e−9 relative.
    EXPECT_NEAR((p.cant_angle - m.cant_angle) / (2 * h), c.dcant_ds, 1e-9 * 1e-3) << s;
    EXPECT_NEAR((p.dcant_ds - m.dcant_ds) / (2 * h), c.d2cant_ds2, 1e-9) << s;
    EXPECT_NEAR((p.curvature - m.curvature) / (2 * h), c.dcurvature_ds, 1e-12) << s;
    EXPECT_NEAR((p.heading - m.heading) / (2 * h), c.curvature, 1e-10) << s;
  }
}

TEST(Alignment, HeadingThroughTheCurve) {
  const Alignment a = v4();
  // Each half-cosine transition turns by κ_c·L/2; the circle by κ_c·400.
  EXPECT_NEAR(a.heading(690.0), 245.0 / 9000.0, 1e-12);
  EXPECT_NEAR(a.heading(1580.0), (245.0 + 400.0 + 245.0) / 9000.0, 1e-12);
  EXPECT_NEAR(a.heading(1800.0), a.heading(1580.0), 1e-12);
}

TEST(Alignment, RelativeFrameOfABogieOnATightCurve) {
  // docs/model.md §4: 8.75 m ahead on R = 600 m the frame is ≈ 64 mm to the side and yawed 14.6 mrad.
  const Alignment a({{SegmentKind::tangent, 100.0}, {SegmentKind::circle, 300.0, 600.0, 0.1}});
  const auto r = a.relative(200.0, 208.75);
  EXPECT_NEAR(r.yaw, 8.75 / 600.0, 1e-12);
  EXPECT_NEAR(r.dy, 600.0 * (1.0 - std::cos(8.75 / 600.0)), 1e-9);  // 63.8 mm toward the centre
  EXPECT_NEAR(r.dx, 600.0 * std::sin(8.75 / 600.0), 1e-9);
  EXPECT_EQ(r.roll, 0.0);
}

TEST(Alignment, LinearRampCantRateJumps) {
  const Alignment a = v4(RampShape::linear);
  const double slope = 0.125 / 490.0 / 1.5;  // dφ/ds at the ramp start (cos φ = 1 there)
  EXPECT_NEAR(a.cant_rate_jumps(199.0, 201.0), slope, 1e-15);
  const double cb = std::sqrt(1.0 - std::pow(0.125 / 1.5, 2));
  EXPECT_NEAR(a.cant_rate_jumps(689.0, 691.0), -slope / cb, 1e-15);
  EXPECT_EQ(a.cant_rate_jumps(300.0, 600.0), 0.0);
  // Inside the ramp the slope is h'/(1.5 cos φ) and κ' is constant.
  EXPECT_NEAR(a.at(400.0).dcurvature_ds, 1.0 / 9000.0 / 490.0, 1e-15);
}

TEST(Alignment, RejectsBadSegments) {
  EXPECT_THROW(Alignment({{SegmentKind::circle, 100.0, -5.0, 0.1}}), std::invalid_argument);
  EXPECT_THROW(Alignment({{SegmentKind::transition, 100.0}}), std::invalid_argument);
  EXPECT_THROW(Alignment({{SegmentKind::tangent, 0.0}}), std::invalid_argument);
  EXPECT_THROW(Alignment({{SegmentKind::circle, 100.0, 600.0, 1.6}}), std::invalid_argument);
}

}  // namespace

// Bilinear damper (paper Eqs. (4), (6), (7)) and bump-stop (Eq. (5), table form) laws on both
// sides of their break points (docs/model.md §4).
#include <gtest/gtest.h>

#include "model/vehicle/force_laws.hpp"

namespace {

using namespace ttdyn::vehicle;

// The crh380a yaw damper: C1 = 2452.5 kN·s/m up to 4 mm/s, then 49.95 kN·s/m.
BilinearDamperParameters yaw_damper() { return {2452.5e3, 0.004, 49.95e3, 8.82e6}; }

TEST(BilinearDamper, LinearBelowTheBreakVelocity) {
  const auto d = yaw_damper();
  for (double v : {-0.0039, -0.001, 0.0, 0.002, 0.0039})
    EXPECT_DOUBLE_EQ(bilinear_damper_force(d, v), d.c1 * v) << v;
  EXPECT_DOUBLE_EQ(bilinear_damper_slope(d, 0.003), d.c1);
}

TEST(BilinearDamper, SecondSlopeBeyondTheBreakAndOdd) {
  const auto d = yaw_damper();
  const double f0 = d.c1 * d.v0;  // 9.81 kN at the break
  EXPECT_NEAR(bilinear_damper_force(d, 0.1), f0 + d.c2 * (0.1 - d.v0), 1e-9);
  EXPECT_NEAR(bilinear_damper_force(d, -0.1), -(f0 + d.c2 * (0.1 - d.v0)), 1e-9);
  EXPECT_DOUBLE_EQ(bilinear_damper_slope(d, 0.05), d.c2);
  // Continuous at the break from both sides (relative 1e-9: only the ε step is left).
  const double eps = 1e-12;
  EXPECT_NEAR(bilinear_damper_force(d, d.v0 - eps), bilinear_damper_force(d, d.v0 + eps),
              1e-9 * f0);
  EXPECT_NEAR(bilinear_damper_force(d, d.v0), f0, 1e-9 * f0);
}

TEST(BilinearDamper, InverseRecoversTheVelocityOnBothBranches) {
  const auto d = yaw_damper();
  for (double v : {-0.3, -0.004, -0.001, 0.0, 0.0005, 0.0041, 0.25}) {
    const double f = bilinear_damper_force(d, v);
    EXPECT_NEAR(bilinear_damper_velocity(d, f), v, 1e-14 + 1e-12 * std::abs(v)) << v;
  }
}

// crh380a lateral bump-stop: clearance 20 mm; 2/5/11/25.5/49 kN at 26/32/38/44/48 mm total.
BumpStopParameters bump() {
  BumpStopParameters b;
  b.clearance = 0.020;
  b.deflection_beyond = {0.006, 0.012, 0.018, 0.024, 0.028};
  b.force = {2e3, 5e3, 11e3, 25.5e3, 49e3};
  return b;
}

TEST(BumpStop, NoForceInsideTheClearance) {
  const auto b = bump();
  for (double d : {-0.020, -0.01, 0.0, 0.0199999, 0.020}) EXPECT_EQ(bump_stop_force(b, d), 0.0);
}

TEST(BumpStop, TablePointsInterpolationAndOddSymmetry) {
  const auto b = bump();
  EXPECT_NEAR(bump_stop_force(b, 0.026), 2e3, 1e-9);
  EXPECT_NEAR(bump_stop_force(b, 0.038), 11e3, 1e-9);
  EXPECT_NEAR(bump_stop_force(b, -0.044), -25.5e3, 1e-9);
  EXPECT_NEAR(bump_stop_force(b, 0.023), 1e3, 1e-9);           // first segment, from (δ, 0)
  EXPECT_NEAR(bump_stop_force(b, 0.035), 8e3, 1e-9);           // between 32 and 38 mm
  EXPECT_NEAR(bump_stop_force(b, -0.035), -8e3, 1e-9);
  // Just past the clearance the force is small and grows (no jump at the break).
  EXPECT_GT(bump_stop_force(b, 0.0201), 0.0);
  EXPECT_LT(bump_stop_force(b, 0.0201), 40.0);
}

TEST(BumpStop, ExtrapolatesWithTheLastSlope) {
  const auto b = bump();
  const double last_slope = (49e3 - 25.5e3) / 0.004;  // 5.875 MN/m
  EXPECT_NEAR(bump_stop_force(b, 0.050), 49e3 + last_slope * 0.002, 1e-6);
  EXPECT_NEAR(bump_stop_force(b, -0.060), -(49e3 + last_slope * 0.012), 1e-6);
}

TEST(BumpStop, OneSegmentTableIsTheLinearLawOfEq5) {
  BumpStopParameters b;
  b.clearance = 0.015;
  const double K = 1.2e6;
  b.deflection_beyond = {0.01};
  b.force = {K * 0.01};
  for (double d : {0.016, 0.02, 0.05, -0.03})
    EXPECT_NEAR(bump_stop_force(b, d), (d > 0 ? 1 : -1) * K * (std::abs(d) - 0.015), 1e-9);
  EXPECT_EQ(bump_stop_force(b, 0.01), 0.0);
}

}  // namespace

// Kalker coefficients and Shen–Hedrick–Elkins saturation (docs/model.md §7.2).
#include <cmath>

#include <gtest/gtest.h>

#include "model/contact/creep.hpp"
#include "suites/support/rel_near.hpp"

namespace creep_test {
using namespace ttdyn::contact;

// At u = |F|/(μN) ≈ 8e-4 the SHE law departs from the linear one by ≈ u/3.
constexpr double kSmallCreepage = 1e-3;

TEST(Kalker, TableNodesAndInterpolation) {
  // Nodes are reproduced exactly (up to the interpolation weights' rounding).
  EXPECT_NEAR(kalker_coefficients(0.5, 0.25).c11, 3.62, 1e-12);
  EXPECT_NEAR(kalker_coefficients(1.0, 0.5).c22, 3.98, 1e-12);
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.9, 0.25).c23, 1.59, 1e-12);
  EXPECT_NEAR(kalker_coefficients(10.0, 0.5).c33, 0.228, 1e-12);
  EXPECT_NEAR(kalker_coefficients(0.1, 0.25).c33, 8.28, 1e-12);
  // ν = 0.3 is 0.8·(ν = 0.25) + 0.2·(ν = 0.5) at every node (the cross-check quoted in docs/model.md §7.2).
  const auto k = kalker_coefficients(0.3, 0.3);
  EXPECT_NEAR(k.c11, 0.8 * 3.44 + 0.2 * 4.80, 1e-12);
  EXPECT_NEAR(k.c33, 0.8 * 2.96 + 0.2 * 3.72, 1e-12);
  // Halfway between a/b = 0.6 and 0.7, and between b/a = 0.5 and 0.4 (a/b = 2 … 2.5).
  EXPECT_NEAR(kalker_coefficients(0.65, 0.25).c22, 0.5 * (3.14 + 3.28), 1e-12);
  EXPECT_NEAR(kalker_coefficients(1.0 / 0.45, 0.25).c11, 0.5 * (5.10 + 5.57), 1e-12);
  // Clamped beyond the table.
  EXPECT_NEAR(kalker_coefficients(20.0, 0.25).c11, 11.7, 1e-12);
  EXPECT_THROW(kalker_coefficients(1.0, 0.2), std::invalid_argument);
}

CreepCoefficients example() { return kalker_linear(6e-3, 4e-3, 8.2e10, 0.28); }

TEST(Creep, SmallCreepagesAreLinear) {
  const auto f = example();
  const Creepages c{1e-6, -2e-6, 1e-5};
  const auto lin = linear_creep_forces(f, c);
  const auto she = shen_hedrick_elkins(f, c, 8e4, 0.3);
  // u = |F|/(μN) ≈ 8e-4 here; SHE departs from linear by ≈ u/3 relative → within 1e-3 of linear,
  // and exactly by the SHE factor 1 − u/3 + u²/27.
  const double u = std::hypot(lin.fx, lin.fy) / (0.3 * 8e4);
  EXPECT_LT(u, 1e-3);
  EXPECT_REL_NEAR(she.fx, lin.fx, kSmallCreepage);
  EXPECT_NEAR(she.fy / lin.fy, 1.0 - u / 3.0 + u * u / 27.0, 1e-12);
  EXPECT_NEAR(she.mz / lin.mz, 1.0 - u / 3.0 + u * u / 27.0, 1e-12);
  // The linear law itself: Fx = −f11 ξx, Fy = −f22 ξy − f23 φ, Mz = f23 ξy − f33 φ.
  EXPECT_DOUBLE_EQ(lin.fx, -f.f11 * 1e-6);
  EXPECT_DOUBLE_EQ(lin.fy, f.f22 * 2e-6 - f.f23 * 1e-5);
  EXPECT_DOUBLE_EQ(lin.mz, -f.f23 * 2e-6 - f.f33 * 1e-5);
  // f11 = G·ab·C11 with C11(a/b = 1.5, ν = 0.28) interpolated from the table.
  const auto k = kalker_coefficients(1.5, 0.28);
  EXPECT_NEAR(f.f11, 8.2e10 * 6e-3 * 4e-3 * k.c11, 1e-6 * f.f11);
}

TEST(Creep, LargeCreepagesSaturateAtMuN) {
  const auto f = example();
  const double N = 8e4, mu = 0.3;
  const auto she = shen_hedrick_elkins(f, {0.05, 0.03, 0.0}, N, mu);
  EXPECT_NEAR(std::hypot(she.fx, she.fy), mu * N, 1e-9 * mu * N);
  // Direction kept: opposite to the creepage.
  EXPECT_LT(she.fx, 0.0);
  EXPECT_LT(she.fy, 0.0);
}

TEST(Creep, SheCurveAtOneTwoThree) {
  // F'/(μN) = u − u²/3 + u³/27: 19/27, 26/27, 1.
  EXPECT_NEAR(she_saturated_ratio(1.0), 19.0 / 27.0, 1e-15);
  EXPECT_NEAR(she_saturated_ratio(2.0), 26.0 / 27.0, 1e-15);
  EXPECT_NEAR(she_saturated_ratio(3.0), 1.0, 1e-15);
  EXPECT_EQ(she_saturated_ratio(5.0), 1.0);
  // Through the force routine: pick ξx so that the linear force is exactly u·μN.
  const auto f = example();
  const double N = 8e4, mu = 0.3;
  for (double u : {1.0, 2.0, 3.0}) {
    const auto she = shen_hedrick_elkins(f, {u * mu * N / f.f11, 0.0, 0.0}, N, mu);
    EXPECT_NEAR(-she.fx / (mu * N), she_saturated_ratio(u), 1e-12) << u;
  }
}

TEST(Creep, OddSymmetry) {
  const auto f = example();
  for (double xi : {1e-4, 2e-3, 1e-2}) {
    const auto a = shen_hedrick_elkins(f, {xi, 0.5 * xi, 0.0}, 8e4, 0.3);
    const auto b = shen_hedrick_elkins(f, {-xi, -0.5 * xi, 0.0}, 8e4, 0.3);
    EXPECT_DOUBLE_EQ(a.fx, -b.fx);
    EXPECT_DOUBLE_EQ(a.fy, -b.fy);
    EXPECT_DOUBLE_EQ(a.mz, -b.mz);
  }
}

TEST(Creep, SpinMomentOpposesSpin) {
  const auto f = example();
  // Positive spin (about t3, into the rail): the spin moment on the wheel opposes it, and the
  // spin-induced lateral force is −f23·φ.
  const auto s = shen_hedrick_elkins(f, {0.0, 0.0, 0.05}, 8e4, 0.3);
  EXPECT_LT(s.mz, 0.0);
  EXPECT_LT(s.fy, 0.0);
  const auto lin = linear_creep_forces(f, {0.0, 0.0, 0.05});
  EXPECT_NEAR(s.fy / lin.fy, s.saturation, 1e-12);
  EXPECT_DOUBLE_EQ(lin.mz, -f.f33 * 0.05);
}

}  // namespace creep_test

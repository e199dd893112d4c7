// docs/model.md §10.3: the model's Hertz routine (AGM integrals, a tabulated start and Newton steps,
// model/contact/hertz.cpp) against the closed form with std::comp_ellint and bisection
// (reference/analytic/hertz_elliptic.hpp).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "model/contact/hertz.hpp"
#include "reference/analytic/hertz_elliptic.hpp"
#include "suites/support/rel_near.hpp"

namespace hertz_test {
using namespace ttdyn;

constexpr double E = 2.1e11, nu = 0.28;
// Zhai's empirical G of a conical tread against Hertz's for a 300 mm crown: the same order only.
constexpr double kZhaiAgainstHertz = 0.25;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(Hertz, SphereOnPlaneLimit) {
  const double e_star = contact::contact_modulus(E, nu);
  for (double R : {0.01, 0.3, 0.46}) {
    for (double N : {1e3, 7e4}) {
      const double A = 0.5 / R;
      const auto c = contact::hertz_contact(contact::hertz_shape(A, A, e_star), N);
      const auto ref = reference::hertz_sphere_on_plane(N, R, e_star);
      // Both evaluate closed forms; 1e-12 leaves room for the Carlson tail (~1e-18) and rounding.
      EXPECT_LT(rel(c.a, ref.major), 1e-12);
      EXPECT_DOUBLE_EQ(c.a, c.b);
      EXPECT_LT(rel(c.approach, c.a * c.a / R), 1e-12);  // δ = a²/R
      EXPECT_LT(rel(c.approach, ref.approach), 1e-12);
      EXPECT_LT(rel(c.max_pressure, ref.max_pressure), 1e-12);
    }
  }
}

TEST(Hertz, EllipticalCasesAgreeWithTheClosedForm) {
  const double e_star = contact::contact_modulus(E, nu);
  // Ratios from nearly circular to very slender; the wheel–rail tread case (wheel r 0.46 m on a
  // 300 mm crown) among them. The issue asks for ≤ 1e-6 relative.
  const double cases[][2] = {{1.0, 1.1}, {1.0, 1.5}, {1.087, 1.667}, {1.0, 3.0},
                             {1.0, 10.0}, {2.0, 100.0}, {0.5, 200.0}};
  for (const auto& c : cases) {
    for (bool swap : {false, true}) {
      const double A = swap ? c[1] : c[0], B = swap ? c[0] : c[1];
      const double N = 8.0e4;
      const auto h = contact::hertz_contact(contact::hertz_shape(A, B, e_star), N);
      const auto ref = reference::hertz_elliptic(std::min(A, B), std::max(A, B), N, e_star);
      // The major axis lies along the direction of the smaller curvature.
      const double major = A <= B ? h.a : h.b, minor = A <= B ? h.b : h.a;
      EXPECT_LT(rel(major, ref.major), 1e-6) << A << " " << B;
      EXPECT_LT(rel(minor, ref.minor), 1e-6) << A << " " << B;
      EXPECT_LT(rel(h.approach, ref.approach), 1e-6) << A << " " << B;
      EXPECT_LT(rel(h.max_pressure, ref.max_pressure), 1e-6) << A << " " << B;
    }
  }
}

// The ellipse solve across the whole range of curvature ratios, between and on the nodes of its
// start table (t = ln ratio every 0.05 up to 8) and beyond it (ratio > e⁸ ≈ 2981, the bracketed
// solve): semi-axes and approach against the closed form. Tolerance: the reference bisects e to
// 1e-15 but forms b = a·√(1 − e²) with 1 − e² = k² ≈ ratio^(−4/3), whose round-off grows with the
// ratio (seen: 1.3e-12 up to the table's end, 6.4e-12 at ratio 1.2e4); 1e-11 covers that and is far
// below the contact replay's 1e-9.
constexpr double kSweepTol = 1e-11;
TEST(Hertz, RatioSweepAgreesWithTheClosedForm) {
  const double e_star = contact::contact_modulus(E, nu);
  for (int i = 0; i <= 120; ++i) {
    const double ratio = std::exp(0.0013 + 9.5 * i / 120.0);  // 1.0013 … 13000
    const double A = 0.5 / 0.43, B = A * ratio, N = 6e4;
    const auto h = contact::hertz_contact(contact::hertz_shape(A, B, e_star), N);
    const auto ref = reference::hertz_elliptic(A, B, N, e_star);
    EXPECT_REL_NEAR(h.a, ref.major, kSweepTol) << "B/A = " << ratio;
    EXPECT_REL_NEAR(h.b, ref.minor, kSweepTol) << "B/A = " << ratio;
    EXPECT_REL_NEAR(h.approach, ref.approach, kSweepTol) << "B/A = " << ratio;
  }
}

// Where the table ends the bracketed solve takes over: the same root on both sides, G continuous
// to round-off (a relative step of 2e-12 in the ratio moves G by ~1e-12).
constexpr double kTableSeamTol = 1e-11;
TEST(Hertz, TableEndIsSeamless) {
  const double e_star = contact::contact_modulus(E, nu), end = std::exp(8.0);
  const double below = contact::hertz_shape(1.0, end * (1.0 - 1e-12), e_star).G;
  const double above = contact::hertz_shape(1.0, end * (1.0 + 1e-12), e_star).G;
  EXPECT_REL_NEAR(below, above, kTableSeamTol);
}

TEST(Hertz, ContactConstantAndUnilateralSpring) {
  const double e_star = contact::contact_modulus(E, nu);
  const auto shape = contact::hertz_shape(1.087, 1.667, e_star);
  // δ = G·N^{2/3}: G does not depend on the load, and Eq. (21) inverts it exactly.
  for (double N : {1e2, 5e4, 2e5}) {
    const auto c = contact::hertz_contact(shape, N);
    EXPECT_LT(rel(c.approach / std::pow(N, 2.0 / 3.0), shape.G), 1e-14);
    EXPECT_LT(rel(contact::hertz_normal_force(c.approach, shape.G), N), 1e-12);
  }
  EXPECT_EQ(contact::hertz_normal_force(-1e-6, shape.G), 0.0);  // separation: no tension
  EXPECT_EQ(contact::hertz_normal_force(0.0, shape.G), 0.0);
  // Order of magnitude: Zhai's empirical G for a 0.43 m conical tread (≈ 5.2e-8) and the Hertz G
  // of a wheel (r 0.43 m) on a 300 mm crown agree within 25 %.
  const double hertz_G = contact::hertz_shape(0.5 / 0.43, 0.5 / 0.3, e_star).G;
  EXPECT_REL_NEAR(hertz_G, contact::zhai_G_conical(0.43), kZhaiAgainstHertz);
  EXPECT_NEAR(contact::zhai_G_conical(0.43), 4.57e-8 * std::pow(0.43, -0.149), 1e-22);
  EXPECT_NEAR(contact::zhai_G_worn(0.43), 3.86e-8 * std::pow(0.43, -0.115), 1e-22);
}

TEST(Hertz, NonHertzianCurvaturesAreRefused) {
  EXPECT_THROW(contact::hertz_shape(1.0, -0.1, 1e11), std::invalid_argument);
  EXPECT_THROW(contact::hertz_shape(0.0, 1.0, 1e11), std::invalid_argument);
}

}  // namespace hertz_test

namespace hertz_test {

TEST(Hertz, RadiiInterfaceOfTheCommand) {
  // `ttdyn hertz --load 80000 --wheel-rolling-radius 0.46 --wheel-transverse-radius inf
  //  --rail-transverse-radius 0.3` evaluates hertz_from_radii: same closed form, ≤ 1e-6.
  const double inf = std::numeric_limits<double>::infinity();
  const auto h = contact::hertz_from_radii(8e4, 0.46, inf, inf, 0.3, E, nu);
  const auto ref = reference::hertz_elliptic(0.5 / 0.46, 0.5 / 0.3, 8e4, contact::contact_modulus(E, nu));
  EXPECT_LT(rel(h.a, ref.major), 1e-6);  // rolling direction has the smaller curvature: major axis
  EXPECT_LT(rel(h.b, ref.minor), 1e-6);
  EXPECT_LT(rel(h.approach, ref.approach), 1e-6);
  EXPECT_LT(rel(h.max_pressure, ref.max_pressure), 1e-6);
  // Concave wheel profile (throat, R = −0.2 m) over a 0.3 m crown is conformal: refused.
  EXPECT_THROW(contact::hertz_from_radii(8e4, 0.46, -0.2, inf, 0.3, E, nu), std::invalid_argument);
}

}  // namespace hertz_test

// The closed form of reference/analytic/hertz_elliptic.hpp against Hertz's tabulated coefficients:
// the semi-axes a = m·c, b = n·c with c = (3P/(4E*(A+B)))^(1/3) and m, n functions of the angle θ,
// cos θ = (B − A)/(A + B), as tabulated by Timoshenko & Goodier, Theory of Elasticity, 2nd ed.
// (1951), §140 (the table reprinted in most contact and railway texts). A test of the reference
// itself: the model's Hertz routine is tested against this reference in hertz_test.cpp.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "reference/analytic/hertz_elliptic.hpp"
#include "suites/support/rel_near.hpp"

namespace ttdyn::test::hertz_table {

// The table gives three decimal places: rounding alone is up to 0.1 % of the smallest entries
// (n ≈ 0.49), and the classical tables carry errors in the last place (Cooper, "Hertzian
// contact-stress deformation coefficients", J. Appl. Mech. 36 (1969) 296, recomputed them to six
// places and lists them). The worst row here (n at 70°) differs by 0.26 %.
constexpr double kTableTolerance = 3e-3;
// Two cube roots of the same product in a different order: a few ulps.
constexpr double kRoundOff = 1e-15;

struct Row {
  double theta_deg, m, n;
};
// Timoshenko & Goodier (1951), §140, θ from 30° to 90°.
constexpr Row kTable[] = {{30, 2.731, 0.493}, {35, 2.397, 0.530}, {40, 2.136, 0.567},
                          {45, 1.926, 0.604}, {50, 1.754, 0.641}, {55, 1.611, 0.678},
                          {60, 1.486, 0.717}, {65, 1.378, 0.759}, {70, 1.284, 0.802},
                          {75, 1.202, 0.846}, {80, 1.128, 0.893}, {85, 1.061, 0.944}};

TEST(HertzCoefficientsTable, SemiAxesMatchTimoshenkoGoodier) {
  const double load = 1.0e5, e_star = 1.15e11;  // any: m and n do not depend on them
  for (const Row& r : kTable) {
    const double c = std::cos(r.theta_deg * std::numbers::pi / 180.0);
    const double sum = 2.0;  // A + B [1/m]
    const double A = 0.5 * sum * (1.0 - c), B = 0.5 * sum * (1.0 + c);
    const double scale = std::cbrt(3.0 * load / (4.0 * e_star * sum));
    const auto h = reference::hertz_elliptic(A, B, load, e_star);
    EXPECT_REL_NEAR(h.major / scale, r.m, kTableTolerance) << "m at " << r.theta_deg << " deg";
    EXPECT_REL_NEAR(h.minor / scale, r.n, kTableTolerance) << "n at " << r.theta_deg << " deg";
  }
}

TEST(HertzCoefficientsTable, NinetyDegreesIsTheSphere) {
  // θ = 90°, A = B: m = n = 1 exactly (the table's last row), the sphere-on-plane formula.
  const double load = 1.0e5, e_star = 1.15e11, R = 0.46;
  const auto h = reference::hertz_sphere_on_plane(load, R, e_star);
  const double scale = std::cbrt(3.0 * load / (4.0 * e_star * (1.0 / R)));
  EXPECT_REL_NEAR(h.major, scale, kRoundOff);
}

}  // namespace ttdyn::test::hertz_table

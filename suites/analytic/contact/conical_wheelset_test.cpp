// docs/model.md §10.7: a conical wheel (no flange) on a knife-edge rail, through the model's contact
// geometry, against Klingel's closed forms (reference/analytic/conical_wheelset.hpp).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "reference/analytic/conical_wheelset.hpp"
#include "suites/support/rel_near.hpp"

namespace conical_wheelset_test {
using namespace ttdyn::contact;

constexpr double lambda = 0.05;  // cone slope

// The rolled closed forms neglect the crown's own shift R·φ and O(φ²) at φ ≈ 4e-4 rad.
constexpr double kRolledEquilibrium = 2e-4;
// RK4 in x with 0.2 m steps and zero crossings by linear interpolation: each < 1e-6 at ~40 m.
constexpr double kKlingelIntegration = 1e-5;

Profile cone() {  // wheel radius falls toward the field side: z (down) = −λ·y
  std::vector<ProfilePoint> pts;
  for (int i = 0; i <= 120; ++i) {
    const double y = -0.060 + 1e-3 * i;
    pts.push_back({y, -lambda * y});
  }
  return Profile(pts, "cone");
}

Profile knife_edge() {  // a 1 mm radius crown: contact where its slope is the cone's
  std::vector<ProfilePoint> pts;
  for (int i = 0; i <= 60; ++i) {
    const double a = -1.2 + 2.4 * i / 60.0;
    pts.push_back({1e-3 * std::sin(a), 1e-3 * (1.0 - std::cos(a))});
  }
  return Profile(pts, "knife edge");
}

Mounting mounting() {
  Mounting m;
  m.flange_back_distance = 1.360;
  m.flange_back_position = -0.070;  // cone's y = 0 at 750 mm from the track centre
  m.nominal_radius = 0.46;
  m.gauge = 1.4982;  // puts the knife edge under y ≈ 0 of the cone
  m.gauge_height = 0.014;
  return m;
}

struct Cone {
  Profile w = cone(), r = knife_edge();
  WheelRailGeometry left{w, r, mounting(), Side::left};
  WheelRailGeometry right{w, r, mounting(), Side::right};
};

TEST(ConicalWheelset, RollingRadiusDifferenceIsTwoLambdaY) {
  Cone c;
  for (double y : {-6e-3, -2e-3, 0.5e-3, 3e-3, 7e-3}) {
    // Unrolled wheelset: both contacts sit where the crown's slope equals λ, the same rail point on
    // both sides, so Δr = λ·(2y) exactly; 1e-9 m is the bound (rounding is ~1e-16).
    ContactGeometry l, r;
    c.left.evaluate({y, 0.0, 0.0, 0.0}, {}, l);
    c.right.evaluate({y, 0.0, 0.0, 0.0}, {}, r);
    ASSERT_TRUE(l.found && r.found);
    EXPECT_NEAR(r.rolling_radius - l.rolling_radius,
                ttdyn::reference::conical_rolling_radius_difference(lambda, y), 1e-9);
    // Contact angle = cone angle (the crown's slope there matches; 1e-6 rad allows for the spline
    // through the 2.4-rad arc of 61 points).
    EXPECT_NEAR(r.contact_angle, std::atan(lambda), 1e-6);
    EXPECT_NEAR(l.contact_angle, std::atan(lambda), 1e-6);
  }
}

TEST(ConicalWheelset, EquilibriumRollShiftsTheContacts) {
  Cone c;
  const RigidWheelset ws(c.left, c.right);
  ContactGeometry centre;
  c.right.evaluate({0.0, 0.0, 0.0, 0.0}, {}, centre);
  const double r0 = centre.rolling_radius, b0 = centre.y;
  for (double y : {-5e-3, 2e-3, 6e-3}) {
    const auto st = ws.equilibrium(y, 0.0);
    // At its equilibrium roll (φ ≈ −Δr/(2 b0) ≈ −4e-4 rad) the wheelset's contacts move along the
    // cones by r0·φ: Δr = 2λy/(1 − λ r0/b0), 3.2 % above 2λy. Neglected: the crown's own shift R·φ
    // and O(φ²) → bound 2e-4 relative.
    const double expected = ttdyn::reference::conical_rolled_radius_difference(lambda, y, r0, b0);
    EXPECT_REL_NEAR(st.rolling_radius_difference(), expected, kRolledEquilibrium);
    EXPECT_GT(expected / (2 * lambda * y), 1.03);
    EXPECT_LT(st.pose.roll * y, 0.0);  // the wheel on the larger radius lifts its end of the axle
    EXPECT_NEAR(st.pose.roll, -st.rolling_radius_difference() / (2 * b0), 2e-3 * std::abs(st.pose.roll));
  }
  // The harmonic equivalent conicity of a pure cone at its rolled equilibrium: λ/(1 − λ r0/b0).
  EXPECT_REL_NEAR(ws.equivalent_conicity(3e-3, 32), lambda / (1.0 - lambda * r0 / b0),
                  kRolledEquilibrium);
}

TEST(ConicalWheelset, KlingelWavelength) {
  Cone c;
  // Kinematic wheelset: dy/dx = ψ, dψ/dx = −Δr(y)/(2·b0·r0), with Δr from the model's geometry (roll
  // 0, as in Klingel's derivation). RK4 in x with 0.2 m steps; the period from the upward zero
  // crossings (linear interpolation). Both errors are < 1e-6 relative at ~40 m wavelength.
  ContactGeometry l, r;
  c.right.evaluate({0.0, 0.0, 0.0, 0.0}, {}, r);
  const double r0 = r.rolling_radius, b0 = r.y;
  auto dr = [&](double y) {
    c.left.evaluate({y, 0.0, 0.0, 0.0}, {}, l);
    c.right.evaluate({y, 0.0, 0.0, 0.0}, {}, r);
    return r.rolling_radius - l.rolling_radius;
  };
  auto rhs = [&](double y, double psi, double& dy, double& dpsi) {
    dy = psi;
    dpsi = -dr(y) / (2.0 * b0 * r0);
  };
  double y = 0.0, psi = 1e-4, x = 0.0;
  const double h = 0.2;
  std::vector<double> crossings;
  while (crossings.size() < 3 && x < 500.0) {
    double k1y, k1p, k2y, k2p, k3y, k3p, k4y, k4p;
    rhs(y, psi, k1y, k1p);
    rhs(y + 0.5 * h * k1y, psi + 0.5 * h * k1p, k2y, k2p);
    rhs(y + 0.5 * h * k2y, psi + 0.5 * h * k2p, k3y, k3p);
    rhs(y + h * k3y, psi + h * k3p, k4y, k4p);
    const double yn = y + h / 6.0 * (k1y + 2 * k2y + 2 * k3y + k4y);
    const double pn = psi + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
    if (x > 0.0 && y < 0.0 && yn >= 0.0) crossings.push_back(x + h * (-y) / (yn - y));
    y = yn;
    psi = pn;
    x += h;
  }
  ASSERT_EQ(crossings.size(), 3u);
  const double wavelength = 0.5 * (crossings[2] - crossings[0]);
  EXPECT_REL_NEAR(wavelength, ttdyn::reference::klingel_wavelength(r0, b0, lambda),
                  kKlingelIntegration);
}

}  // namespace conical_wheelset_test

// Contact geometry on the Manchester benchmark set-up (docs/model.md §7.1): the sanity anchor, the contact
// jumps, mirror symmetry, displaced and rolled rails, and the coarse search against a brute-force
// direct scan.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"

namespace {
using namespace ttdyn::contact;

TEST(ContactGeometry, BenchmarkSanityAnchorCentred) {
  fixtures::BenchmarkPair p;
  const RigidWheelset ws(p.left, p.right);
  const auto st = ws.equilibrium(0.0, 0.0);
  for (const ContactGeometry* g : {&st.left, &st.right}) {
    ASSERT_TRUE(g->found);
    // docs/model.md §7.1 anchor: "near ±753 mm", "≈ 0.024 rad", "≈ 459.9 mm": one unit of the last quoted
    // digit (1 mm, 0.001 rad) and half of it for the radius (0.05 mm). Seen: 753.24 mm, 0.02432 rad,
    // 459.907 mm.
    EXPECT_NEAR(g->y, 0.753, 1e-3);
    EXPECT_NEAR(g->contact_angle, 0.024, 1e-3);
    EXPECT_NEAR(g->rolling_radius, 0.4599, 5e-5);
    EXPECT_NEAR(g->separation, 0.0, 1e-12);  // equilibrium: both wheels just touch
    // The second candidate near 742 mm is within ~10 µm of touching (here 8 µm, bound 12 µm).
    ASSERT_GE(g->candidate_count, 2u);
    EXPECT_NEAR(g->candidates[1].y, 0.742, 1e-3);
    EXPECT_GT(g->candidates[1].separation, 0.0);
    EXPECT_LT(g->candidates[1].separation, 12e-6);
  }
  EXPECT_NEAR(st.pose.roll, 0.0, 1e-12);  // symmetric set-up
}

TEST(ContactGeometry, TreadContactJumpsNearTwoTenthsOfAMillimetre) {
  fixtures::BenchmarkPair p;
  const RigidWheelset ws(p.left, p.right);
  // Shifting the wheelset right, the right wheel's contact jumps from ≈ 753 mm to ≈ 742 mm; docs/model.md
  // §7.1 places the jump at ≈ 0.2 mm. Locate it to 0.01 mm and accept 0.1…0.3 mm.
  double jump = std::numeric_limits<double>::quiet_NaN();
  for (double y = 0.0; y <= 0.5e-3; y += 1e-5) {
    if (ws.equilibrium(y, 0.0).right.y < 0.748) {
      jump = y;
      break;
    }
  }
  EXPECT_GT(jump, 0.1e-3);
  EXPECT_LT(jump, 0.3e-3);
  EXPECT_NEAR(ws.equilibrium(jump, 0.0).right.y, 0.742, 1e-3);
}

TEST(ContactGeometry, FlangeTakesOverBetweenSixAndSevenMillimetres) {
  fixtures::BenchmarkPair p;
  const RigidWheelset ws(p.left, p.right);
  // With increasing y the right contact moves toward the flange (its track y decreases, the angle
  // grows) and jumps onto the flange (δ > 1 rad, docs/model.md §7.2: δ ≈ 1.2 rad in flange contact).
  double previous_y = 1.0, flange_at = std::numeric_limits<double>::quiet_NaN();
  for (double y = 0.5e-3; y <= 8e-3; y += 0.05e-3) {
    const auto st = ws.equilibrium(y, 0.0);
    if (st.right.contact_angle > 1.0) {
      flange_at = y;
      EXPECT_LT(st.right.contact_angle, 1.3);
      break;
    }
    EXPECT_LE(st.right.y, previous_y + 1e-9) << "y = " << y;
    previous_y = st.right.y;
  }
  // docs/model.md §7.1: "the flange takes over at a lateral shift of ≈ 6.5–7 mm". Seen: 6.25 mm, which the
  // profiles themselves explain: flange face 32.5 mm from the flange back at 10 mm below the taping
  // line (EN 13715) → 712.5 mm, gauge face 10 mm below the rail top → ≈ 718.6 mm: ≈ 6.1 mm of
  // clearance. Accept 6.0–7.0 mm.
  EXPECT_GT(flange_at, 6.0e-3);
  EXPECT_LT(flange_at, 7.0e-3);
}

TEST(ContactGeometry, MinusYIsTheMirrorOfPlusY) {
  fixtures::BenchmarkPair p;
  const RigidWheelset ws(p.left, p.right);
  for (double y : {0.35e-3, 1.7e-3, 4.2e-3, 7.5e-3}) {
    const auto a = ws.equilibrium(y, 0.0), b = ws.equilibrium(-y, 0.0);
    // Same profiles, mirrored frames: identical up to rounding in the iterations (1e-12 m/rad).
    EXPECT_NEAR(a.right.y, b.left.y, 1e-12);
    EXPECT_NEAR(a.left.y, b.right.y, 1e-12);
    EXPECT_NEAR(a.right.contact_angle, b.left.contact_angle, 1e-10);
    EXPECT_NEAR(a.right.rolling_radius, b.left.rolling_radius, 1e-12);
    EXPECT_NEAR(a.left.rolling_radius, b.right.rolling_radius, 1e-12);
    EXPECT_NEAR(a.pose.roll, -b.pose.roll, 1e-12);
    EXPECT_NEAR(a.pose.z, b.pose.z, 1e-12);
  }
}

TEST(ContactGeometry, MovingTheRailIsMovingTheWheelsetTheOtherWay) {
  fixtures::BenchmarkPair p;
  for (const WheelRailGeometry* g : {&p.left, &p.right}) {
    const WheelsetPose ws{1.3e-3, 2e-5, -4e-4, 2e-3};
    const RailPose rail{0.6e-3, -0.1e-3, 0.0};
    ContactGeometry a, b;
    g->evaluate(ws, rail, a);
    g->evaluate({ws.y - rail.y, ws.z - rail.z, ws.roll, ws.yaw}, {}, b);
    ASSERT_TRUE(a.found && b.found);
    // Pure relative translation: the same contact to rounding (1e-12 m).
    EXPECT_NEAR(a.separation, b.separation, 1e-12);
    EXPECT_NEAR(a.contact_angle, b.contact_angle, 1e-9);
    EXPECT_NEAR(a.rolling_radius, b.rolling_radius, 1e-12);
    EXPECT_NEAR(a.rail_profile_y, b.rail_profile_y, 1e-10);
    // The contact point moves with the rail.
    const double side = g->side() == Side::right ? 1.0 : -1.0;
    EXPECT_NEAR(a.y - b.y, side * rail.y, 1e-10);
  }
}

TEST(ContactGeometry, RollingTheRailTurnsTheContactAngle) {
  fixtures::BenchmarkPair p;
  const WheelRailGeometry& g = p.right;
  const double phi = 3e-3;  // rail roll [rad]
  // Turning wheelset and rail together by φ about the rail's torsion centre T changes nothing in
  // the rail's frame, so the contact angle against the track vertical falls by exactly φ.
  const double ty = g.rail_origin_y(), tz = g.torsion_centre_z();
  const double cy = 0.0, cz = -g.mounting().nominal_radius;  // axle centre at rest
  const double c = std::cos(phi), s = std::sin(phi);
  const double ny = ty + c * (cy - ty) - s * (cz - tz), nz = tz + s * (cy - ty) + c * (cz - tz);
  ContactGeometry a, b;
  g.evaluate({0.0, 0.0, 0.0, 0.0}, {}, a);
  g.evaluate({ny - cy, nz - cz, phi, 0.0}, {0.0, 0.0, phi}, b);
  EXPECT_NEAR(b.separation, a.separation, 1e-12);
  EXPECT_NEAR(b.contact_angle_rail, a.contact_angle_rail, 1e-9);
  EXPECT_NEAR(b.contact_angle, a.contact_angle - phi, 1e-9);
  EXPECT_NEAR(b.rolling_radius, a.rolling_radius, 1e-12);
  // Rolling the rail alone (away from the tread's contact jump, wheelset 1.5 mm to the left): the
  // rail turns by φ about T, h ≈ 94.6 mm below the contact, so its surface at the old contact point
  // turns by φ and moves out by h·φ. Tangency of the two profiles then moves the contact; to first
  // order the contact angle changes by Δδ = −φ·c_w·(1 − c_r·h)/(c_w + c_r), c_w and c_r the convex
  // transverse curvatures. Second-order terms are ~φ·|Δy|·κ' — bound 10 % of Δδ.
  const WheelsetPose off{-1.5e-3, 0.0, 0.0, 0.0};
  const double small = 5e-4;
  ContactGeometry r0, r1;
  g.evaluate(off, {}, r0);
  g.evaluate(off, {0.0, 0.0, small}, r1);
  const double h = g.torsion_centre_z() - r0.z;
  const double cw = r0.wheel_curvature_transverse, cr = r0.rail_curvature_transverse;
  const double expected = -small * cw * (1.0 - cr * h) / (cw + cr);
  EXPECT_NEAR(r1.contact_angle - r0.contact_angle, expected, 0.1 * std::abs(expected) + 1e-7);
  ContactGeometry& r = r1;
  const ContactGeometry& a0 = r0;
  // The left rail rolled by −φ (mirror image) gives the same change on the left wheel.
  ContactGeometry l0, l1;
  p.left.evaluate({-off.y, 0.0, 0.0, 0.0}, {}, l0);
  p.left.evaluate({-off.y, 0.0, 0.0, 0.0}, {0.0, 0.0, -small}, l1);
  EXPECT_NEAR(l1.contact_angle - l0.contact_angle, r.contact_angle - a0.contact_angle, 1e-10);
}

TEST(ContactGeometry, SearchAgreesWithABruteForceScan) {
  fixtures::BenchmarkPair p;
  // Several poses, including yaw and a deep flange contact: the searched minimum must equal the
  // minimum of separation_at found by a 2 µm scan of the whole wheel, refined by a 10 nm scan within
  // ±4 µm (its own error ≈ Δz''·(10 nm)²/8 < 1e-13 m), to 1e-12 m; and lie no higher than any point.
  const LocalPose poses[] = {{{0.0, 0.0, 0.0, 0.0}, {}},
                             {{2.0e-3, 1e-4, -1e-3, 4e-3}, {0.3e-3, 0.0, 1e-3}},
                             {{7.5e-3, -3e-3, -6e-3, -3e-3}, {}}};
  for (const auto& pose : poses) {
    ContactGeometry g;
    p.right.evaluate_local(pose, g);
    ASSERT_TRUE(g.found);
    double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
    const double L = p.right.wheel_profile().length();
    for (double s = 0.0; s <= L; s += 2e-6) {
      const double d = p.right.separation_at(pose, s);
      if (d < best) best = d, best_s = s;
    }
    const double coarse_s = best_s;
    for (double s = coarse_s - 4e-6; s <= coarse_s + 4e-6; s += 1e-8) {
      const double d = p.right.separation_at(pose, s);
      if (d < best) best = d, best_s = s;
    }
    EXPECT_NEAR(g.separation, best, 1e-12);
    EXPECT_LE(g.separation, best + 1e-14);
    EXPECT_NEAR(g.wheel_s, best_s, 1e-6);
  }
}

TEST(ContactGeometry, ResultDoesNotDependOnTheCoarseSampling) {
  // The coarse pass only brackets the minima; refinement is on the splines. Halving/quartering the
  // sample spacings must give the same contact to rounding (1e-12 m, 1e-10 rad).
  const Mounting m = fixtures::benchmark_mounting();
  const WheelRailGeometry a(fixtures::s1002(), fixtures::uic60(), m, Side::right, {5e-4, 2e-4});
  const WheelRailGeometry b(fixtures::s1002(), fixtures::uic60(), m, Side::right, {2.5e-4, 5e-5});
  for (const WheelsetPose ws : {WheelsetPose{1e-3, 0.0, -1e-4, 1e-3}, WheelsetPose{7e-3, 0.0, -6e-3, 0.0},
                                WheelsetPose{-4e-3, 1e-4, 3e-4, -2e-3}}) {
    ContactGeometry ga, gb;
    a.evaluate(ws, {}, ga);
    b.evaluate(ws, {}, gb);
    EXPECT_NEAR(ga.separation, gb.separation, 1e-12);
    EXPECT_NEAR(ga.contact_angle, gb.contact_angle, 1e-10);
    EXPECT_NEAR(ga.rolling_radius, gb.rolling_radius, 1e-12);
    EXPECT_NEAR(ga.y, gb.y, 1e-10);
  }
}

TEST(ContactGeometry, VehicleMountingHasMoreFlangeClearance) {
  // Vehicle cases: 1353 mm back-to-back and r0 = 0.43 m (docs/model.md §7.1, §4.1) leave ≈ 3.5 mm more
  // clearance per side than the 1360 mm benchmark set-up.
  Mounting m = fixtures::benchmark_mounting();
  m.flange_back_distance = 1.353;
  m.nominal_radius = 0.43;
  const WheelRailGeometry l(fixtures::s1002(), fixtures::uic60(), m, Side::left);
  const WheelRailGeometry r(fixtures::s1002(), fixtures::uic60(), m, Side::right);
  const RigidWheelset ws(l, r);
  EXPECT_NEAR(ws.equilibrium(0.0, 0.0).right.rolling_radius, 0.43, 1e-3);
  double flange_at = 0.0;
  for (double y = 0.0; y <= 14e-3; y += 0.05e-3) {
    if (ws.equilibrium(y, 0.0).right.contact_angle > 1.0) {
      flange_at = y;
      break;
    }
  }
  // 3.5 mm more than the benchmark's 6.0–7.0 mm, ±0.5 mm.
  EXPECT_GT(flange_at, 9.0e-3);
  EXPECT_LT(flange_at, 11.0e-3);
}

}  // namespace

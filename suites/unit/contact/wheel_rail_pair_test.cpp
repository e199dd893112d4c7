// One wheel on its rail (docs/model.md §7.2): normal force, creepages from the relative velocities, force
// resolution for wheelset and rail, mirror symmetry and displaced-rail equivalences.
#include <cmath>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"

namespace {
using namespace ttdyn::contact;

struct Pairs {
  ContactMaterial material{};
  WheelRailPair left{fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(), Side::left,
                     material};
  WheelRailPair right{fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(),
                      Side::right, material};
};

// A running wheelset, 1.5 mm left of centre (away from the tread's contact jump), pressed 60 µm
// below touching; free rolling for the right wheel.
WheelOnRailKinematics running(const Pairs& p, double y = -1.5e-3) {
  const RigidWheelset ws(p.left.geometry(), p.right.geometry());
  const auto st = ws.equilibrium(y, 0.0);
  WheelOnRailKinematics k;
  k.wheelset.pose.y = y;
  k.wheelset.pose.z = st.pose.z + 60e-6;
  k.wheelset.pose.roll = st.pose.roll;
  k.speed = 80.0;
  k.rolling_speed = k.speed / st.right.rolling_radius;
  return k;
}

TEST(WheelRailPair, NormalForceFromTheApproach) {
  Pairs p;
  const auto k = running(p);
  WheelRailContactResult r;
  p.right.evaluate(k, r);
  ASSERT_TRUE(r.in_contact);
  const auto& g = r.geometry;
  EXPECT_NEAR(g.separation, -60e-6, 1e-9);  // pressed 60 µm down from touching
  EXPECT_NEAR(r.patches[0].normal_approach, 60e-6 * std::cos(g.contact_angle_rail), 1e-9);
  EXPECT_NEAR(r.normal_force, std::pow(r.patches[0].normal_approach / r.patches[0].hertz.G, 1.5), 1e-9 * r.normal_force);
  // A tread contact of this depth carries tens of kN (≈ a static wheel load).
  EXPECT_GT(r.normal_force, 2e4);
  EXPECT_LT(r.normal_force, 2e5);
  // Free rolling on this wheel, no lateral motion: only the spin of the coned tread remains. The
  // axle's angular velocity −Ω·axle projected on the normal t3 gives φ = −(Ω/v)·sin(δ + φ_ws) and
  // δ + φ_ws is the wheel profile's own slope angle: φ = −sin(δ_w)/r exactly (rounding: 1e-9 1/m).
  EXPECT_NEAR(r.patches[0].creepages.longitudinal, 0.0, 1e-12);
  EXPECT_NEAR(r.patches[0].creepages.lateral, 0.0, 1e-6);
  EXPECT_NEAR(r.patches[0].creepages.spin, -std::sin(g.wheel_angle) / g.rolling_radius, 1e-9);
  EXPECT_LT(r.patches[0].creepages.spin, 0.0);  // right wheel on a tread sloping down outward
  // Resolution (force of the wheel on the rail; Fy on the wheel along t2 = (cos δ, −sin δ)):
  // P = N cos δ + Fy sin δ, Q = N sin δ − Fy cos δ. Rounding only: 1e-9 relative.
  const double cd = std::cos(g.contact_angle), sd = std::sin(g.contact_angle);
  EXPECT_NEAR(r.P, r.normal_force * cd + r.patches[0].creep.fy * sd, 1e-9 * r.normal_force);
  EXPECT_NEAR(r.Q, r.normal_force * sd - r.patches[0].creep.fy * cd, 1e-9 * r.normal_force);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(r.force_on_rail[i], -r.force_on_wheelset[i]);
}

TEST(WheelRailPair, RailTorsionMomentAboutTheTorsionCentre) {
  Pairs p;
  WheelRailContactResult r;
  p.right.evaluate(running(p), r);
  ASSERT_TRUE(r.in_contact);
  // Lever arms from the torsion centre (rail crown line, 94.53 mm below the top) to the contact.
  const double ey = r.contact_point[1] - p.right.geometry().rail_origin_y();
  const double ez = r.contact_point[2] - p.right.geometry().torsion_centre_z();
  EXPECT_NEAR(r.rail_torsion_moment, ey * r.P - ez * r.Q, 1e-9 * r.P);
  EXPECT_NEAR(ez, -0.0946, 1e-3);  // the contact is ≈ 94.5 mm above the torsion centre
}

TEST(WheelRailPair, LeftIsTheMirrorOfRight) {
  Pairs p;
  auto k = running(p, 2.3e-3);
  k.wheelset.rate.y = 0.02;
  k.wheelset.pose.yaw = 1.5e-3;
  k.wheelset.rate.yaw = 0.01;
  k.wheelset.rate.roll = 0.003;
  k.frame_yaw_rate = 80.0 / 3000.0;
  k.rail.pose.y = 0.2e-3;
  k.rail.pose.roll = 1e-4;
  k.rail.rate.roll = 0.01;
  k.irregularity.rate.y = 0.01;
  WheelOnRailKinematics mk = k;  // mirror image: lateral, roll and yaw quantities change sign
  for (double* v : {&mk.wheelset.pose.y, &mk.wheelset.rate.y, &mk.wheelset.pose.yaw,
                    &mk.wheelset.rate.yaw, &mk.wheelset.pose.roll, &mk.wheelset.rate.roll,
                    &mk.frame_yaw_rate, &mk.rail.pose.y, &mk.rail.pose.roll, &mk.rail.rate.roll,
                    &mk.irregularity.rate.y})
    *v = -*v;
  WheelRailContactResult r, l;
  p.right.evaluate(k, r);
  p.left.evaluate(mk, l);
  ASSERT_TRUE(r.in_contact && l.in_contact);
  const double tol = 1e-9 * r.normal_force;
  EXPECT_NEAR(l.force_on_wheelset[0], r.force_on_wheelset[0], tol);
  EXPECT_NEAR(l.force_on_wheelset[1], -r.force_on_wheelset[1], tol);
  EXPECT_NEAR(l.force_on_wheelset[2], r.force_on_wheelset[2], tol);
  EXPECT_NEAR(l.moment_on_wheelset[0], -r.moment_on_wheelset[0], tol);
  EXPECT_NEAR(l.moment_on_wheelset[1], r.moment_on_wheelset[1], tol);
  EXPECT_NEAR(l.moment_on_wheelset[2], -r.moment_on_wheelset[2], tol);
  EXPECT_NEAR(l.rail_torsion_moment, -r.rail_torsion_moment, tol);
  EXPECT_NEAR(l.Q, r.Q, tol);
  EXPECT_NEAR(l.P, r.P, tol);
}

TEST(WheelRailPair, RailMotionIsRelativeMotion) {
  Pairs p;
  const auto base = running(p);
  // Rail displaced by d (and moving at u) ≡ wheelset displaced by −d (moving at −u); the
  // irregularity acts exactly like a rail displacement.
  auto a = base, b = base, c = base;
  a.rail.pose.y = 0.4e-3;
  a.rail.pose.z = 30e-6;
  a.rail.rate.y = 0.05;
  a.rail.rate.z = -0.02;
  b.wheelset.pose.y -= 0.4e-3;
  b.wheelset.pose.z -= 30e-6;
  b.wheelset.rate.y -= 0.05;
  b.wheelset.rate.z += 0.02;
  c.irregularity.pose.y = 0.4e-3;
  c.irregularity.pose.z = 30e-6;
  c.irregularity.rate.y = 0.05;
  c.irregularity.rate.z = -0.02;
  WheelRailContactResult ra, rb, rc;
  p.right.evaluate(a, ra);
  p.right.evaluate(b, rb);
  p.right.evaluate(c, rc);
  ASSERT_TRUE(ra.in_contact);
  // The wheelset's lateral motion also moves the contact point relative to the axle centre, which
  // changes moments but not forces; forces agree to the geometry's rounding.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ra.force_on_wheelset[i], rb.force_on_wheelset[i], 1e-6 * ra.normal_force) << i;
    EXPECT_DOUBLE_EQ(ra.force_on_wheelset[i], rc.force_on_wheelset[i]) << i;
  }
  EXPECT_NEAR(ra.patches[0].creepages.lateral, rb.patches[0].creepages.lateral, 1e-12);
  // Wheel minus rail material velocity (0, −0.05, +0.02) m/s on t2 = (0, cos δ, −sin δ), over v;
  // the free-rolling base adds < 1e-6 (previous test) → bound 2e-6.
  const double cd = std::cos(ra.geometry.contact_angle), sd = std::sin(ra.geometry.contact_angle);
  EXPECT_NEAR(ra.patches[0].creepages.lateral, (-0.05 * cd - 0.02 * sd) / 80.0, 2e-6);
}

TEST(WheelRailPair, YawGivesLateralCreepage) {
  Pairs p;
  auto k = running(p);
  k.wheelset.pose.yaw = 2e-3;  // nose to the right: the wheel runs to the right over the rail
  WheelRailContactResult r;
  p.right.evaluate(k, r);
  ASSERT_TRUE(r.in_contact);
  // ξy ≈ −ψ·cos δ (the rolling velocity turned by ψ); the contact's yaw-induced shift and the
  // Ω·r/v ≈ 1 factor change it by < 1 %.
  EXPECT_NEAR(r.patches[0].creepages.lateral, -2e-3 * std::cos(r.geometry.contact_angle), 2e-5);
  EXPECT_GT(r.patches[0].creep.fy, 0.0);  // creep force on the wheel opposes the lateral slip
}

TEST(WheelRailPair, CurveRotationGivesDifferentialLongitudinalCreepage) {
  Pairs p;
  auto k = running(p);
  k.frame_yaw_rate = 80.0 / 2000.0;  // right-hand curve, R = 2000 m
  WheelRailContactResult r, l;
  p.right.evaluate(k, r);
  p.left.evaluate(k, l);
  // The inner (right) wheel's material is carried back by ω·b: Δξx = −(v/R)·y_c / v = −y_c/R.
  WheelOnRailKinematics straight = k;
  straight.frame_yaw_rate = 0.0;
  WheelRailContactResult r0, l0;
  p.right.evaluate(straight, r0);
  p.left.evaluate(straight, l0);
  EXPECT_NEAR(r.patches[0].creepages.longitudinal - r0.patches[0].creepages.longitudinal, -r.contact_point[1] / 2000.0,
              1e-7);
  EXPECT_NEAR(l.patches[0].creepages.longitudinal - l0.patches[0].creepages.longitudinal, -l.contact_point[1] / 2000.0,
              1e-7);
}

TEST(WheelRailPair, SeparatedWheelCarriesNothing) {
  Pairs p;
  auto k = running(p);
  k.wheelset.pose.z -= 1e-3;  // lift 1 mm
  WheelRailContactResult r;
  p.right.evaluate(k, r);
  EXPECT_TRUE(r.geometry.found);
  EXPECT_GT(r.geometry.separation, 0.9e-3);
  EXPECT_FALSE(r.in_contact);
  EXPECT_EQ(r.normal_force, 0.0);
  EXPECT_EQ(r.P, 0.0);
  EXPECT_EQ(r.Q, 0.0);
}

TEST(WheelRailPair, ZhaiOptionsUseTheEmpiricalConstant) {
  ContactMaterial m;
  m.normal_model = NormalModel::zhai_worn;
  const WheelRailPair pair(fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(),
                           Side::right, m);
  Pairs p;
  WheelRailContactResult r;
  pair.evaluate(running(p), r);
  EXPECT_DOUBLE_EQ(r.patches[0].hertz.G, zhai_G_worn(r.geometry.rolling_radius));
  EXPECT_NEAR(r.normal_force, std::pow(r.patches[0].normal_approach / r.patches[0].hertz.G, 1.5), 1e-9 * r.normal_force);
}

}  // namespace

// The inter-car connection set (docs/model.md §5): coupler + L/R inter-vehicle dampers + diaphragm
// between two car bodies, evaluated in the front body's frame.
#include <gtest/gtest.h>

#include <cmath>

#include "model/coupling/intercar_connection.hpp"
#include "suites/unit/system/train_fixture.hpp"

namespace connection_test {

using namespace ttdyn;
using namespace ttdyn::coupling;
using Vec3 = Eigen::Vector3d;

constexpr double kH = 1.52;  // crh380a car-body CG height above rail, m

// Frame of the rear car 25 m behind on tangent track.
ConnectionFrame tangent_frame() {
  const line::Alignment line;
  return connection_frame(line, 100.0, 75.0);
}

// Total force and moment about the front frame's origin of both bodies' loads (the rear one
// carried back into the front frame): must vanish for internal forces.
void pair_resultant(const ConnectionFrame& fr, const CarBodyMotion& a, const CarBodyMotion& b,
                    const ConnectionLoads& L, Vec3& force, Vec3& moment) {
  const Vec3 ca = Vec3(0, 0, -kH) + a.u;
  const Vec3 cb = fr.origin + fr.R * (Vec3(0, 0, -kH) + b.u);
  const Vec3 fb = fr.R * L.rear.force, mb = fr.R * L.rear.moment;
  force = L.front.force + fb;
  moment = ca.cross(L.front.force) + L.front.moment + cb.cross(fb) + mb;
}

TEST(InterCarConnection, AttachmentGeometryFollowsTheParameterSet) {
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  // Pivots 0.6 m inside the 24.5 m bodies' facing ends, 1.0 m above rail (z down: +0.52 m).
  EXPECT_DOUBLE_EQ(c.coupler_front().x(), -(12.25 - 0.6));
  EXPECT_DOUBLE_EQ(c.coupler_rear().x(), 12.25 - 0.6);
  EXPECT_NEAR(c.coupler_front().z(), 0.52, 1e-12);
  EXPECT_DOUBLE_EQ(c.damper_front(0).y(), -1.2);
  EXPECT_DOUBLE_EQ(c.damper_rear(1).y(), 1.2);
  EXPECT_NEAR(c.damper_front(0).z(), 1.52 - 3.4, 1e-12);
}

TEST(InterCarConnection, NominalTangentConfigurationCarriesNothing) {
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  ConnectionLoads L;
  c.evaluate(tangent_frame(), {}, {}, L);
  EXPECT_NEAR(L.coupler.length, 1.7, 1e-12);  // 25 − 24.5 + 2·0.6 m between the pivots
  EXPECT_NEAR(L.damper[0].length, 0.5, 1e-12);  // the 0.5 m gap between the body ends
  EXPECT_EQ(L.coupler.force, 0.0);
  EXPECT_EQ(L.front.force.norm(), 0.0);
  EXPECT_EQ(L.rear.moment.norm(), 0.0);
}

TEST(InterCarConnection, CouplerOnBothSidesOfTheSlackAndTheStageChange) {
  // Pull the rear body back by Δ: the coupler sees Δ directly (no angle).
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  const auto fr = tangent_frame();
  ConnectionLoads L;
  auto force_at = [&](double dx) {
    CarBodyMotion rear;
    rear.u.x() = -dx;  // rear body moves backward: elongation
    c.evaluate(fr, {}, rear, L);
    return L.coupler.force;
  };
  EXPECT_EQ(force_at(0.9e-3), 0.0);   // inside the 1 mm slack
  EXPECT_EQ(force_at(-0.9e-3), 0.0);
  EXPECT_NEAR(force_at(0.011), 1e7 * 0.010, 1e-3);    // stage 1, tension
  EXPECT_NEAR(force_at(-0.011), -1e7 * 0.010, 1e-3);  // stage 1, compression
  const double at_change = 1e7 * 0.039;
  EXPECT_NEAR(force_at(0.050), at_change + 5e7 * 0.010, 1e-2);  // stage 2
  EXPECT_NEAR(force_at(-0.050), -(at_change + 5e7 * 0.010), 1e-2);
  // Tension pulls the front body backward.
  force_at(0.011);
  EXPECT_LT(L.front.force.x(), 0.0);
  EXPECT_GT(L.rear.force.x(), 0.0);
}

TEST(InterCarConnection, AnglesAndForceResolutionWithAKnownLateralOffset) {
  // Rear body 0.1 m to the right of the front one and closing at 0.05 m/s laterally-free: the
  // coupler is tilted by atan(0.1/1.7) to both bodies, stretched by hypot(1.7, 0.1) − 1.7 =
  // 2.94 mm (past the slack), the dampers by hypot(0.5, 0.1) − 0.5, the diaphragm by 0.1 m.
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  const auto fr = tangent_frame();
  CarBodyMotion front, rear;
  rear.u.y() = 0.1;
  rear.du.x() = -0.02;  // the rear body drops back: damper rates > 0
  ConnectionLoads L;
  c.evaluate(fr, front, rear, L);
  const double Lc = std::hypot(1.7, 0.1);
  EXPECT_NEAR(L.coupler.length, Lc, 1e-12);
  EXPECT_NEAR(L.coupler.elongation, Lc - 1.7, 1e-12);
  EXPECT_NEAR(L.coupler.force, 1e7 * (Lc - 1.7 - 0.001), 1e-4);
  const double angle = std::atan(0.1 / 1.7);
  EXPECT_NEAR(L.coupler.lateral_angle_front, angle, 1e-12);  // toward +y at the far end
  EXPECT_NEAR(L.coupler.lateral_angle_rear, -angle, 1e-12);  // seen from the rear body
  EXPECT_NEAR(L.coupler.vertical_angle_front, 0.0, 1e-12);
  // The axial force resolved: on the front body F·(−cos, +sin) in x, y.
  const double Fc = L.coupler.force;
  const double Fd = L.damper[0].force + L.damper[1].force;
  const double Ld = std::hypot(0.5, 0.1);
  EXPECT_NEAR(L.damper[0].elongation, Ld - 0.5, 1e-12);
  EXPECT_NEAR(L.damper[0].rate, 0.02 * 0.5 / Ld, 1e-12);
  EXPECT_NEAR(L.damper[0].force, 1e5 * 0.02 * 0.5 / Ld, 1e-6);  // low branch, inside the stop
  const double fy_diaphragm = 5e5 * 0.1;
  EXPECT_NEAR(L.diaphragm.force.y(), fy_diaphragm, 1e-6);
  EXPECT_NEAR(L.front.force.x(), -(Fc * 1.7 / Lc + Fd * 0.5 / Ld) + 0.0, 1e-6);
  EXPECT_NEAR(L.front.force.y(), Fc * 0.1 / Lc + Fd * 0.1 / Ld + fy_diaphragm, 1e-6);
  // Forces and moments balance on the pair (internal loads). Scale: ~1e5 N × 25 m levers;
  // round-off ~1e-16 relative, so 1e-6 N and N·m are generous.
  Vec3 F, M;
  pair_resultant(fr, front, rear, L, F, M);
  EXPECT_NEAR(F.norm(), 0.0, 1e-6);
  EXPECT_NEAR(M.norm(), 0.0, 1e-6);
}

TEST(InterCarConnection, BalanceHoldsForGeneralMotionOnACantedCurve) {
  // R = 600 m, 100 mm cant: the frames differ by 42 mrad of yaw; arbitrary small motions of
  // both bodies. The axial elements act along the line of their points (exact balance); the
  // diaphragm's moment imbalance is δ × Kδ = 0 for an isotropic translational stiffness plus
  // (nominal gap vector) × f, with the two nominal points O(κ³) apart.
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  const line::Alignment line({{line::SegmentKind::circle, 2000.0, 600.0, 0.1}});
  const double sf = 1000.0, sr = 975.0;
  const auto fr = connection_frame(line, sf, sr);
  CarBodyMotion a, b;
  a.u = Vec3(0.003, -0.004, 0.002);
  a.theta = Vec3(0.002, -0.001, 0.0015);
  b.u = Vec3(-0.006, 0.005, -0.001);
  b.theta = Vec3(-0.001, 0.0008, -0.002);
  a.du = Vec3(0.01, 0.02, -0.01);
  b.dtheta = Vec3(0.01, 0.0, 0.02);
  ConnectionLoads L;
  c.evaluate(fr, a, b, L);
  Vec3 F, M;
  pair_resultant(fr, a, b, L, F, M);
  EXPECT_GT(L.front.force.norm(), 1e3);  // something is loaded
  EXPECT_NEAR(F.norm(), 0.0, 1e-6);
  // The moments are taken with the nominal arms ρ, conjugate to the small-rotation kinematics
  // u + θ×ρ (energy-consistent, suites/unit/coupling/connection_power_test.cpp): each element's
  // pair then misses the couple (θ_a×ρ_a − θ_b×ρ_b)×f, second order, bounded by
  // (|θ_a| + |θ_b|)·max|ρ|·Σ|f|; plus the diaphragm's gap mismatch (< 1 mm) × f.
  const double max_arm = 0.5 * p.car_centre_spacing + kH;  // ≥ every attachment offset, m
  const double element_forces = std::abs(L.coupler.force) + std::abs(L.damper[0].force) +
                                std::abs(L.damper[1].force) + L.diaphragm.force.norm();
  const double second_order = (a.theta.norm() + b.theta.norm()) * max_arm * element_forces;
  EXPECT_NEAR(M.norm(), 0.0, second_order + 1e-3 * L.front.force.norm());
}

}  // namespace connection_test

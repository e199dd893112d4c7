// Inter-vehicle connection laws (paper Eqs. (8)–(9), docs/model.md §5, §14) and the axial element's
// force resolution on a two-car geometry with a known lateral offset.
#include <gtest/gtest.h>

#include "model/coupling/axial_element.hpp"
#include "model/coupling/draft_gear.hpp"

namespace {

using namespace ttdyn::coupling;

CouplerParameters coupler() {  // the crh380a-intercar values
  return {0.6, 1.0, 0.001, 1.0e7, 0.040, 5.0e7};
}

TEST(CouplerLaw, ZeroInsideTheSlackBothWays) {
  const auto p = coupler();
  EXPECT_EQ(coupler_force(0.0, p), 0.0);
  EXPECT_EQ(coupler_force(0.999e-3, p), 0.0);
  EXPECT_EQ(coupler_force(-0.999e-3, p), 0.0);
}

TEST(CouplerLaw, FirstStageIsOddAndLinearFromTheSlack) {
  const auto p = coupler();
  EXPECT_DOUBLE_EQ(coupler_force(0.011, p), 1.0e7 * 0.010);   // tension
  EXPECT_DOUBLE_EQ(coupler_force(-0.011, p), -1.0e7 * 0.010); // compression: the sign Eq. (8) drops
}

TEST(CouplerLaw, SecondStageContinuesContinuouslyWithTheStiffSlope) {
  const auto p = coupler();
  const double at_change = 1.0e7 * (0.040 - 0.001);
  EXPECT_NEAR(coupler_force(0.040, p), at_change, 1e-6);
  EXPECT_NEAR(coupler_force(0.040 + 1e-9, p), at_change, 1.0);  // continuous (within 5e7·1e-9 N)
  EXPECT_DOUBLE_EQ(coupler_force(0.050, p), at_change + 5.0e7 * 0.010);
  EXPECT_DOUBLE_EQ(coupler_force(-0.050, p), -(at_change + 5.0e7 * 0.010));
}

TEST(InterCarDamperLaw, BilinearDampingAndStopWithDampingKeptBeyondTheStop) {
  const InterCarDamperParameters p{1.2, 3.4, 1.0e5, 0.1, 2.0e4, 1.0e7, 0.080};
  EXPECT_DOUBLE_EQ(intercar_damper_force(0.0, 0.05, p), 1.0e5 * 0.05);           // low branch
  EXPECT_DOUBLE_EQ(intercar_damper_force(0.0, -0.2, p), -(1.0e5 * 0.1 + 2.0e4 * 0.1));  // high
  EXPECT_DOUBLE_EQ(intercar_damper_force(0.079, 0.0, p), 0.0);                   // inside the stop
  EXPECT_DOUBLE_EQ(intercar_damper_force(-0.090, 0.0, p), -1.0e7 * 0.010);       // on the stop
  // Eq. (9) as printed drops the damping on the stop; docs/model.md §14 keeps it:
  EXPECT_DOUBLE_EQ(intercar_damper_force(0.090, 0.05, p), 1.0e7 * 0.010 + 1.0e5 * 0.05);
}

TEST(AxialElement, ForcesAndMomentsBalanceOnTwoCarsWithALateralOffset) {
  // Car 1 CG at the origin, car 2 CG 25 m behind (x backward is −x) and 0.1 m to the right.
  // Coupler pivots 0.6 m inside the facing body ends (bodies 24.5 m long), 1.0 m above rail; the
  // CGs are 1.52 m above rail, so with z down each pivot sits at z = +0.52 m from its CG.
  const Eigen::Vector3d c1(0.0, 0.0, 0.0), c2(-25.0, 0.1, 0.0);
  const Eigen::Vector3d r1(-(12.25 - 0.6), 0.0, 0.52), r2(12.25 - 0.6, 0.0, 0.52);
  const Eigen::Vector3d p1 = c1 + r1, p2 = c2 + r2;
  const auto g = axial_geometry(p1, p2, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_NEAR(g.length, std::hypot(1.7, 0.1), 1e-12);
  // The lateral angle of the coupler to the car bodies is atan(0.1 / 1.7).
  EXPECT_NEAR(std::atan2(g.unit.y(), -g.unit.x()), std::atan(0.1 / 1.7), 1e-12);
  // Car 2 moving forward at 0.01 m/s closes the gap: the rate is −0.01·cos(angle).
  EXPECT_NEAR(g.rate, -0.01 * 1.7 / std::hypot(1.7, 0.1), 1e-12);

  const double F = 1.0e5;  // tension
  const auto L = resolve_axial_force(F, g, r1, r2);
  EXPECT_NEAR((L.on1.force + L.on2.force).norm(), 0.0, 1e-9);
  // Total moment about the common origin: (c1 × f1 + m1) + (c2 × f2 + m2) = 0.
  const Eigen::Vector3d total = c1.cross(L.on1.force) + L.on1.moment + c2.cross(L.on2.force) +
                                L.on2.moment;
  EXPECT_NEAR(total.norm(), 0.0, 1e-6);  // 1e5 N × 25 m lever: round-off ~1e-9 relative
  // The lateral component on car 1 pulls it toward car 2's side (+y) with F·sin(angle).
  EXPECT_NEAR(L.on1.force.y(), F * 0.1 / std::hypot(1.7, 0.1), 1e-9);
  // Tension pulls car 1 backward (−x) and car 2 forward.
  EXPECT_LT(L.on1.force.x(), 0.0);
  EXPECT_GT(L.on2.force.x(), 0.0);
  // The yaw moment on car 1 (about z, down) from a +y force at the rear end (x < 0) is
  // r × f: (−11.65)·(+f_y) → negative yaw, i.e. the rear swings right, nose left.
  EXPECT_LT(L.on1.moment.z(), 0.0);
}

}  // namespace

// docs/model.md §10.3, second half: the model's wheel–rail approach at a static wheel load, through the
// whole per-wheel pipeline (geometry curvatures → Hertz → Eq. (21)), against the closed form
// δ = G·P^{2/3} of reference/analytic/hertz_elliptic.hpp for the same curvatures.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/contact/rigid_wheelset.hpp"
#include "model/contact/wheel_rail_pair.hpp"
#include "reference/analytic/hertz_elliptic.hpp"
#include "tools/harness/profiles/profile_reader.hpp"
#include "suites/support/rel_near.hpp"

namespace static_approach_test {
using namespace ttdyn;

// The reference's own solve (bisection for e, the standard library's K and E) is good to ≈ 1e-6.
constexpr double kHertzTolerance = 1e-6;

TEST(StaticApproach, VehicleWheelAtItsStaticLoad) {
  const std::string dir = std::string(TTDYN_REFERENCE_DATA_DIR) + "/profiles/";
  const auto wheel = harness::load_profile(dir + "MBench_S1002_v3.prw");
  const auto rail = harness::load_profile(dir + "MBench_UIC60_v3.prr");
  contact::Mounting m;
  m.flange_back_distance = 1.353;
  m.nominal_radius = 0.43;
  const contact::ContactMaterial mat;
  const contact::WheelRailPair left(wheel, rail, m, contact::Side::left, mat);
  const contact::WheelRailPair right(wheel, rail, m, contact::Side::right, mat);
  const contact::RigidWheelset ws(left.geometry(), right.geometry());
  // 1.5 mm off centre: away from the tread's contact jump (docs/model.md §7.1 warns against sitting on it).
  const double y = -1.5e-3;
  const auto st = ws.equilibrium(y, 0.0);
  const double P_static = 7.0e4;  // N, about a CRH380A wheel load
  // Press the wheelset down until the right wheel's normal force is the static load (bisection on
  // the vertical displacement beyond touching).
  contact::WheelOnRailKinematics k;
  k.wheelset.pose.y = y;
  k.wheelset.pose.roll = st.pose.roll;
  k.speed = 1.0;
  k.rolling_speed = 1.0 / st.right.rolling_radius;
  contact::WheelRailContactResult r;
  double lo = 0.0, hi = 1e-3;
  for (int i = 0; i < 200; ++i) {
    k.wheelset.pose.z = st.pose.z + 0.5 * (lo + hi);
    right.evaluate(k, r);
    (r.normal_force < P_static ? lo : hi) = 0.5 * (lo + hi);
  }
  ASSERT_TRUE(r.in_contact);
  ASSERT_EQ(r.patch_count, 1u);  // a single tread patch 1.5 mm off centre
  EXPECT_NEAR(r.normal_force, P_static, 1e-6 * P_static);
  const auto& g = r.geometry;
  const double A = 0.5 * g.wheel_curvature_rolling;
  const double B = 0.5 * (g.wheel_curvature_transverse + g.rail_curvature_transverse);
  ASSERT_GT(B, 0.0);
  const double e_star = mat.youngs_modulus / (2.0 * (1.0 - mat.poisson_ratio * mat.poisson_ratio));
  const auto ref = reference::hertz_elliptic(std::min(A, B), std::max(A, B), P_static, e_star);
  // The approach along the normal equals Hertz's δ at the static load (≤ 1e-6 relative, the
  // reference's own solve), and the vertical penetration is δ / cos δ_rail.
  EXPECT_REL_NEAR(r.patches[0].normal_approach, ref.approach, kHertzTolerance);
  EXPECT_REL_NEAR(-g.separation * std::cos(g.contact_angle_rail), ref.approach, kHertzTolerance);
  // Semi-axes and peak pressure of the ellipse likewise.
  EXPECT_REL_NEAR(std::max(r.patches[0].hertz.a, r.patches[0].hertz.b), ref.major, kHertzTolerance);
  EXPECT_REL_NEAR(r.patches[0].hertz.max_pressure, ref.max_pressure, kHertzTolerance);
  // A plausible tread contact: ~0.1 mm approach, ~1 GPa.
  EXPECT_GT(ref.approach, 3e-5);
  EXPECT_LT(ref.approach, 2e-4);
  EXPECT_GT(ref.max_pressure, 5e8);
  EXPECT_LT(ref.max_pressure, 2e9);
}

}  // namespace static_approach_test

// Multi-point wheel–rail contact on the benchmark profile pair (S1002 on UIC60, docs/model.md §7.1), in the
// benchmark mounting (1360 mm) and the vehicle's (1353 mm, r0 = 0.43 m): every penetrating local
// minimum of the wheel–rail distance is a patch of its own, so the normal force moves continuously
// across the tread's contact jumps; a wheel carries one patch per penetration the distance shows
// (direct scan); the sums on wheel and rail (incl. the rail's torsion moment) are the patches'.
//
// Not covered, and why: on this pair the flange does not come in as a separate minimum. Near the
// flange onset the S1002 root and the UIC60 gauge corner are nearly conformal (Δz varies by a few
// µm over ~8 mm of wheel arc, contact angle 0.6 → 1.22 rad), and the single loaded minimum slides
// up the root within ~0.1 mm of shift; the normal approach −Δz·cos δ and Hertz's G change with it,
// so the normal force steps there whatever the number of patches (see the report of issue 15).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "reference/analytic/hertz_elliptic.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"
#include "suites/unit/contact/continuity_scan.hpp"

namespace {
using namespace ttdyn::contact;

using namespace scan;

// Independent single-point control: the deepest minimum alone with Johnson's closed-form Hertz
// (reference/analytic/hertz_elliptic.hpp), the rule this change replaces.
double deepest_only(const ContactPoint& g, double e_star) {
  if (!(g.separation < 0.0)) return 0.0;
  const double A = 0.5 * g.wheel_curvature_rolling;
  const double B = 0.5 * (g.wheel_curvature_transverse + g.rail_curvature_transverse);
  const double delta = -g.separation * std::cos(g.contact_angle_rail);
  // Approach ∝ N^{2/3}: one evaluation at 1 N fixes N(δ) = (δ/δ₁)^{3/2}.
  const double d1 = ttdyn::reference::hertz_elliptic(std::min(A, B), std::max(A, B), 1.0, e_star)
                        .approach;
  return std::pow(delta / d1, 1.5);
}

TEST(MultiPointContact, NormalForceSumIsContinuousAcrossTheCentredTreadJump) {
  RightWheel w;
  // The tread's contact jump 753 ↔ 742 mm lies near 0.2 mm of shift (geometry_test.cpp); loaded,
  // the two minima lie in one interpenetration region and share their common depth.
  const auto sum = [&](double y) { return loaded_at(w.pair, y).normal_force; };
  EXPECT_LT(worst_step(sum, -1e-3, 1e-3), kMaxStep);
}

TEST(MultiPointContact, NormalForceSumIsContinuousAcrossTheOuterTreadJump) {
  RightWheel w(vehicle_mounting());
  // In the vehicle mounting a second tread jump (≈ 738 ↔ 727 mm) lies near 8.5 mm of shift (the
  // V1l defect's range): two patches carry together from ≈ 8.0 to 9.1 mm.
  const double y0 = 7.8e-3, y1 = 9.3e-3;
  const auto sum = [&](double y) { return loaded_at(w.pair, y).normal_force; };
  EXPECT_LT(worst_step(sum, y0, y1), kMaxStep);
  // The single-point rule jumps there (so the scan can see a jump): at least 5 % of P0.
  const double e_star = contact_modulus(w.material.youngs_modulus, w.material.poisson_ratio);
  const auto single = [&](double y) { return deepest_only(loaded_at(w.pair, y).geometry, e_star); };
  EXPECT_GT(worst_step(single, y0, y1), 5.0 * kMaxStep);
}

// Penetrating local minima of the distance found by an independent direct scan: the vertical
// distance at every 2 µm of wheel arc, minima below zero separated by a gap (Δz > 0) between them.
std::vector<double> separate_penetrations(const WheelRailGeometry& g, const LocalPose& pose) {
  std::vector<double> minima;
  const double ds = 2e-6, length = g.wheel_profile().length();
  double prev2 = std::numeric_limits<double>::infinity(), prev1 = prev2;
  bool gap_since_last = true;
  for (double s = 0.0; s <= length; s += ds) {
    const double cur = g.separation_at(pose, s);
    if (cur > 0.0) gap_since_last = true;
    if (prev1 < 0.0 && prev1 < prev2 && prev1 <= cur) {
      if (gap_since_last) minima.push_back(prev1);
      else minima.back() = std::min(minima.back(), prev1);
      gap_since_last = false;
    }
    prev2 = prev1;
    prev1 = cur;
  }
  return minima;
}

TEST(MultiPointContact, OnePatchPerSeparatePenetration) {
  RightWheel w(vehicle_mounting());
  int two_patch_states = 0;
  // Shifts over the tread, its outer jump and the flange; presses from light to heavy.
  for (double y = 0.0; y <= 11e-3; y += 0.25e-3) {
    for (double press : {10e-6, 30e-6, 100e-6}) {
      double z = 0.0;
      const WheelRailContactResult r = pressed_at(w.pair, y, press, 0.0, &z);
      const auto minima = separate_penetrations(w.pair.geometry(), LocalPose{{y, z, 0.0, 0.0}, {}});
      SCOPED_TRACE(testing::Message() << "y = " << y << ", press = " << press);
      // Patches separated by a gap (no shared depth): exactly the scan's separate penetrations.
      std::vector<double> separate;
      bool merged = false;
      for (std::size_t i = 0; i < r.patch_count; ++i) {
        if (r.patches[i].point.shared_penetration == 0.0) separate.push_back(r.patches[i].point.separation);
        else merged = true;
      }
      if (merged) continue;  // one interpenetration region with several minima: not a scan count
      ASSERT_EQ(separate.size(), minima.size());
      std::sort(separate.begin(), separate.end());
      auto scanned = minima;
      std::sort(scanned.begin(), scanned.end());
      // Depths equal to the direct scan's (its 2 µm grid: ≤ κ·ds²/8 ≈ 1e-9 m with κ ≲ 1e3 1/m).
      for (std::size_t i = 0; i < separate.size(); ++i) EXPECT_NEAR(separate[i], scanned[i], 2e-9);
      for (std::size_t i = 0; i < r.patch_count; ++i) EXPECT_GT(r.patches[i].normal_force, 0.0);
      if (separate.size() >= 2) ++two_patch_states;
    }
  }
  EXPECT_GE(two_patch_states, 1);
}

TEST(MultiPointContact, WheelAndRailTakeTheSumOfThePatches) {
  RightWheel w(vehicle_mounting());
  WheelOnRailKinematics k;
  k.wheelset.pose.y = 8.5e-3;  // the outer tread jump: two patches (see above)
  // Running, so that every patch has creep forces too.
  k.speed = 50.0;
  k.rolling_speed = k.speed / 0.46;
  k.wheelset.rate.y = 0.01;
  WheelRailContactResult r0;
  w.pair.evaluate(k, r0);
  k.wheelset.pose.z = r0.geometry.separation + 30e-6;  // 30 µm below touching: both minima in
  WheelRailContactResult r;
  w.pair.evaluate(k, r);
  ASSERT_EQ(r.patch_count, 2u);
  const auto& g = w.pair.geometry();
  std::array<double, 3> f{}, fr{};
  double torsion = 0.0, Q = 0.0, P = 0.0, N = 0.0;
  for (std::size_t i = 0; i < r.patch_count; ++i) {
    const auto& p = r.patches[i];
    for (int j = 0; j < 3; ++j) {
      f[j] += p.force_on_wheelset[j];
      fr[j] += p.force_on_rail[j];
    }
    // Each patch's load on the rail at its own point: lever arms from the torsion centre (right
    // rail: side-local = track frame), moment about +x of the force on the rail.
    const double ey = p.contact_point[1] - g.rail_origin_y();
    const double ez = p.contact_point[2] - g.torsion_centre_z();
    torsion += ey * p.force_on_rail[2] - ez * p.force_on_rail[1];
    Q += p.Q;
    P += p.P;
    N += p.normal_force;
  }
  const double tol = 1e-9 * r.normal_force;  // rounding of the sums
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(r.force_on_wheelset[j], f[j], tol);
    EXPECT_NEAR(r.force_on_rail[j], -r.force_on_wheelset[j], tol);  // action = reaction
    EXPECT_NEAR(r.force_on_rail[j], fr[j], tol);
  }
  EXPECT_NEAR(r.rail_torsion_moment, torsion, 1e-9 * std::abs(torsion));
  EXPECT_NEAR(r.Q, Q, tol);
  EXPECT_NEAR(r.P, P, tol);
  EXPECT_NEAR(r.normal_force, N, tol);
  // The patches' lever arms differ: one resultant at one point would not give this moment (the
  // two patches lie ≈ 10 mm apart laterally).
  EXPECT_GT(std::abs(r.patches[0].contact_point[1] - r.patches[1].contact_point[1]), 0.008);
}

}  // namespace

// Multi-point contact (docs/model.md §7.1–7.2): where a wheel of the benchmark pair (S1002 on UIC60, in the
// vehicle cases' mounting: 1353 mm, r0 = 0.43 m) carries two patches, each patch's normal force is its own Hertz solution — Johnson's closed form
// (reference/analytic/hertz_elliptic.hpp) for that patch's curvatures at that patch's normal
// approach δ_n = −Δz·cos δ_rail — and not a share of one wheel force.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "reference/analytic/hertz_elliptic.hpp"
#include "tools/harness/profiles/profile_reader.hpp"
#include "suites/support/rel_near.hpp"

namespace multipoint_hertz_test {
using namespace ttdyn;

// The reference's own solve (200 bisections of e, K and E of the standard library): 1e-6 relative
// covers it with margin, as in static_approach_test.cpp.
constexpr double kHertzTolerance = 1e-6;

TEST(MultiPointHertz, EachPatchIsItsOwnHertzContact) {
  const std::string dir = std::string(TTDYN_REFERENCE_DATA_DIR) + "/profiles/";
  const auto wheel = harness::load_profile(dir + "MBench_S1002_v3.prw");
  const auto rail = harness::load_profile(dir + "MBench_UIC60_v3.prr");
  contact::Mounting m;
  m.flange_back_distance = 1.353;
  m.nominal_radius = 0.43;
  const contact::ContactMaterial mat;
  const contact::WheelRailPair right(wheel, rail, m, contact::Side::right, mat);
  const double e_star = mat.youngs_modulus / (2.0 * (1.0 - mat.poisson_ratio * mat.poisson_ratio));
  int patches_checked = 0, two_patch_states = 0;
  // Lateral shifts over the outer tread jump (≈ 738 ↔ 727 mm near 8.5 mm of shift), where two
  // minima carry together, each pressed 10…100 µm below touching.
  for (double y = 7.8e-3; y <= 9.3e-3; y += 0.1e-3) {
    for (double press : {10e-6, 30e-6, 100e-6}) {
      contact::WheelOnRailKinematics k;
      k.wheelset.pose.y = y;
      contact::WheelRailContactResult r;
      right.evaluate(k, r);
      k.wheelset.pose.z = r.geometry.separation + press;
      right.evaluate(k, r);
      if (r.patch_count >= 2) ++two_patch_states;
      for (std::size_t i = 0; i < r.patch_count; ++i) {
        const auto& p = r.patches[i];
        const auto& g = p.point;
        if (g.shared_penetration != 0.0) continue;  // only separate patches: the plain Hertz case
        SCOPED_TRACE(testing::Message() << "y = " << y << ", press = " << press << ", patch " << i);
        const double A = 0.5 * g.wheel_curvature_rolling;
        const double B = 0.5 * (g.wheel_curvature_transverse + g.rail_curvature_transverse);
        ASSERT_GT(B, mat.min_curvature_ratio * A);  // non-conformal: no clamp
        // Normal approach from the patch's own penetration and contact angle.
        EXPECT_NEAR(p.normal_approach, -g.separation * std::cos(g.contact_angle_rail), 1e-12);
        const auto ref = reference::hertz_elliptic(std::min(A, B), std::max(A, B), p.normal_force,
                                                   e_star);
        EXPECT_REL_NEAR(p.normal_approach, ref.approach, kHertzTolerance);
        EXPECT_REL_NEAR(std::max(p.hertz.a, p.hertz.b), ref.major, kHertzTolerance);
        EXPECT_REL_NEAR(std::min(p.hertz.a, p.hertz.b), ref.minor, kHertzTolerance);
        ++patches_checked;
      }
    }
  }
  EXPECT_GT(two_patch_states, 3);  // two patches together in several states
  EXPECT_GT(patches_checked, 20);
}

}  // namespace multipoint_hertz_test

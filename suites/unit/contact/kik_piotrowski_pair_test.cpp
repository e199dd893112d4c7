// The Kik–Piotrowski normal contact on the benchmark profile pair in the vehicle mounting (S1002 on
// UIC60 at 1353 mm, docs/model.md §7.1, §7.2): through the flange onset, where the S1002 root and the
// UIC60 gauge corner are nearly conformal and one Hertz patch at the deepest point steps (issue 15),
// the normal-force sum is continuous in the lateral shift.
// Where two minima lie in one region (the tread's contact jumps) the region's two treatments are
// blended by the depth of their col (wheel_rail_pair.cpp); without the blend the force stepped by
// 5.8 kN at 8.31 mm and 7.3 kN at 8.77 mm of shift (60 µm press) as the col rose through Δz = 0.
#include <cmath>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/continuity_scan.hpp"

namespace {
using namespace ttdyn::contact;
using namespace ttdyn::contact::scan;

ContactMaterial kik_piotrowski_material() {
  ContactMaterial m;
  m.normal_model = NormalModel::kik_piotrowski;
  return m;
}

// The wheel pressed a fixed depth below first touch at each shift: the pose then moves continuously
// with y (first touch is the minimum of a continuous distance), so a step of the force is the
// contact model's own. 60 µm is about the static approach of a 65 kN wheel on the flange.
constexpr double kPress = 60e-6;

double pressed_sum(const WheelRailPair& pair, double y) {
  WheelOnRailKinematics k;
  k.y = y;
  WheelRailContactResult r;
  pair.evaluate(k, r);
  k.z = r.geometry.separation + kPress;
  pair.evaluate(k, r);
  return r.normal_force;
}

TEST(KikPiotrowskiPair, NormalForceSumIsContinuousThroughTheFlangeOnset) {
  const RightWheel kp(vehicle_mounting(), kik_piotrowski_material());
  const RightWheel hz(vehicle_mounting());
  const double y0 = 9.0e-3, y1 = 11.0e-3;
  EXPECT_LT(worst_step([&](double y) { return pressed_sum(kp.pair, y); }, y0, y1), kMaxStep);
  // The Hertz patch at the deepest point jumps there (so the scan can see a jump): ≥ 10 % of P0.
  EXPECT_GT(worst_step([&](double y) { return pressed_sum(hz.pair, y); }, y0, y1), 10.0 * kMaxStep);
}

TEST(KikPiotrowskiPair, NormalForceSumIsContinuousAcrossTheTreadJumps) {
  const RightWheel kp(vehicle_mounting(), kik_piotrowski_material());
  EXPECT_LT(worst_step([&](double y) { return pressed_sum(kp.pair, y); }, -1e-3, 9e-3), kMaxStep);
  // At the static wheel load too (the press then varies with y), in the benchmark mounting's
  // centred tread jump.
  const RightWheel bench(ttdyn::contact::fixtures::benchmark_mounting(), kik_piotrowski_material());
  const auto loaded = [&](double y) { return loaded_at(bench.pair, y).normal_force; };
  EXPECT_LT(worst_step(loaded, -1e-3, 1e-3), kMaxStep);
}

// The region's strips carry the force: the patch is where the load is (between the region's
// edges) and leans like the strips between its flattest and steepest.
TEST(KikPiotrowskiPair, FlangePatchLiesInsideItsRegion) {
  const RightWheel kp(vehicle_mounting(), kik_piotrowski_material());
  WheelOnRailKinematics k;
  k.y = 10.3e-3;
  WheelRailContactResult r;
  kp.pair.evaluate(k, r);
  k.z = r.geometry.separation + kPress;
  kp.pair.evaluate(k, r);
  ASSERT_EQ(r.patch_count, 1u);
  const auto& g = kp.pair.geometry();
  const LocalPose pose{{k.y, k.z, 0.0, 0.0}, {}};
  EXPECT_LT(g.separation_at(pose, r.patches[0].point.wheel_s), 0.0);
  EXPECT_GT(r.patches[0].point.contact_angle, 0.5);   // leaning toward the flange …
  EXPECT_LT(r.patches[0].point.contact_angle, 1.25);  // … not beyond its flank (≈ 1.22 rad)
}

}  // namespace

// The Kik–Piotrowski normal contact on the benchmark profile pair in the vehicle mounting (S1002 on
// UIC60 at 1353 mm, docs/model.md §7.1, §7.2): through the flange onset, where the S1002 root and the
// UIC60 gauge corner are nearly conformal and one Hertz patch at the deepest point steps (issue 15),
// the normal-force sum is continuous in the lateral shift.
// Where two minima lie in one region (the tread's contact jumps) the region's two treatments are
// blended by the depth of their col (wheel_rail_pair.cpp); without the blend the force stepped by
// 5.8 kN at 8.31 mm and 7.3 kN at 8.77 mm of shift (60 µm press) as the col rose through Δz = 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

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

// The wheel pressed a fixed depth below first touch at each shift (continuity_scan.hpp,
// pressed_at). 60 µm is about the static approach of a 65 kN wheel on the flange.
constexpr double kPress = 60e-6;

double pressed_sum(const WheelRailPair& pair, double y) {
  return pressed_at(pair, y, kPress).normal_force;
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
  const double y = 10.3e-3;
  double z = 0.0;
  const WheelRailContactResult r = pressed_at(kp.pair, y, kPress, 0.0, &z);
  ASSERT_EQ(r.patch_count, 1u);
  const auto& g = kp.pair.geometry();
  const LocalPose pose{{y, z, 0.0, 0.0}, {}};
  EXPECT_LT(g.separation_at(pose, r.patches[0].point.wheel_s), 0.0);
  EXPECT_GT(r.patches[0].point.contact_angle, 0.5);   // leaning toward the flange …
  EXPECT_LT(r.patches[0].point.contact_angle, 1.25);  // … not beyond its flank (≈ 1.22 rad)
}

// The interpenetration regions (Δz < 0) along the wheel arc by an independent direct scan of the
// distance every 5 µm: [first, last] penetrating arc length of each.
std::vector<std::array<double, 2>> scanned_regions(const WheelRailGeometry& g, const LocalPose& pose) {
  std::vector<std::array<double, 2>> regions;
  const double ds = 5e-6, length = g.wheel_profile().length();
  bool inside = false;
  for (double s = 0.0; s <= length; s += ds) {
    const bool penetrates = g.separation_at(pose, s) < 0.0;
    if (penetrates && !inside) regions.push_back({s, s});
    if (penetrates) regions.back()[1] = s;
    inside = penetrates;
  }
  return regions;
}

// Over the tread, its jumps, the root and the flange, light to heavy presses, and with an angle of
// attack (yaw up to 10 mrad; R 600 m asks ≈ 3 mrad of a leading wheelset): every region the scan
// finds carries a patch (its load centroid inside it, a positive force), and no patch lies outside
// every region: where the geometry shows two penetrations apart, the wheel carries both.
TEST(KikPiotrowskiPair, EveryInterpenetrationRegionCarriesItsPatch) {
  const RightWheel kp(vehicle_mounting(), kik_piotrowski_material());
  int two_region_states = 0;
  for (double yaw : {0.0, 5e-3, 10e-3})
    for (double y = 0.0; y <= 11.5e-3; y += 0.25e-3)
      for (double press : {10e-6, 30e-6, 100e-6}) {
        double z = 0.0;
        const WheelRailContactResult r = pressed_at(kp.pair, y, press, yaw, &z);
        const auto regions = scanned_regions(kp.pair.geometry(), LocalPose{{y, z, 0.0, yaw}, {}});
        SCOPED_TRACE(testing::Message() << "y = " << y << ", yaw = " << yaw << ", press = " << press);
        ASSERT_GE(regions.size(), 1u);
        // A patch's centroid within a region, allowing the scan's own 5 µm grid at its edges.
        auto region_of = [&](double s) {
          for (std::size_t j = 0; j < regions.size(); ++j)
            if (s >= regions[j][0] - 5e-6 && s <= regions[j][1] + 5e-6) return static_cast<int>(j);
          return -1;
        };
        std::vector<int> carried(regions.size(), 0);
        for (std::size_t i = 0; i < r.patch_count; ++i) {
          EXPECT_GT(r.patches[i].normal_force, 0.0);
          const int j = region_of(r.patches[i].point.wheel_s);
          EXPECT_GE(j, 0) << "patch " << i << " at wheel arc " << r.patches[i].point.wheel_s;
          if (j >= 0) carried[static_cast<std::size_t>(j)] = 1;
        }
        for (std::size_t j = 0; j < regions.size(); ++j)
          EXPECT_EQ(carried[j], 1) << "region " << regions[j][0] << "…" << regions[j][1] << " m";
        if (regions.size() >= 2) ++two_region_states;
      }
  // The scan does meet separate regions (the tread's outer jump near 8.5 mm). Tread and flange do not
  // penetrate apart on this pair up to 10 mrad: from 10.0 to 10.25 mm of shift one region reaches
  // from the root (0.5 rad) onto the flank (1.22 rad), and its patch moves there continuously.
  EXPECT_GE(two_region_states, 1);
}

}  // namespace

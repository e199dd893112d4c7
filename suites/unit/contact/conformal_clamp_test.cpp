// The conformal-contact clamp of the Hertz curvatures (ContactMaterial::min_curvature_ratio): a
// hollow wheel hugging a rail crown of nearly its own radius has a lateral relative curvature B far
// below the rolling one A; the clamp raises B to 0.01·A, and every patch where it acts is counted,
// per wheel and over a run (ProfileWheelsetContact::conformal_clamps, which the harness writes to
// run.toml), with the smallest B/A met and the time it was met.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/system/profile_wheelset_contact.hpp"
#include "model/line/alignment.hpp"

namespace {
using namespace ttdyn;

constexpr double kRailCrownRadius = 0.30;    // [m]
constexpr double kWheelHollowRadius = 0.301; // [m] concave, a little flatter than the rail crown
constexpr double kNominalRadius = 0.46;      // [m]

// z = y²/(2R) sampled every 0.5 mm over ±half_width: a parabola, whose curvature at the vertex is
// 1/R exactly (the spline reproduces it there to round-off far from the natural ends).
contact::Profile parabola(double radius, double half_width, const char* name) {
  std::vector<contact::ProfilePoint> pts;
  for (double y = -half_width; y <= half_width + 1e-12; y += 5e-4)
    pts.push_back({y, y * y / (2.0 * radius)});
  return contact::Profile(std::move(pts), name);
}

contact::Mounting mounting_over_crown(double rail_half_width) {
  // Every rail point lies within gauge_height of the top, so the gauge point is the rail's first
  // point; the flange backs are placed so that the wheel's y = 0 sits over the rail crown.
  contact::Mounting m;
  m.nominal_radius = kNominalRadius;
  m.gauge = 1.435;
  m.gauge_height = 0.014;
  m.flange_back_position = -0.070;
  m.flange_back_distance = 2.0 * (0.5 * m.gauge + rail_half_width + m.flange_back_position);
  return m;
}

struct ConformalPair {
  contact::Profile wheel = parabola(kWheelHollowRadius, 0.05, "hollow wheel");
  contact::Profile rail = parabola(kRailCrownRadius, 0.03, "rail crown");
  contact::Mounting mounting = mounting_over_crown(0.03);
  contact::ContactMaterial material{};
  contact::WheelRailPair left{wheel, rail, mounting, contact::Side::left, material};
  contact::WheelRailPair right{wheel, rail, mounting, contact::Side::right, material};
};

// B/A of the hollow wheel on the crown at the vertex: A = ½·(1/r0), B = ½·(1/R_rail − 1/R_wheel).
double expected_ratio() { return (1.0 / kRailCrownRadius - 1.0 / kWheelHollowRadius) * kNominalRadius; }

TEST(ConformalClamp, HollowWheelOnCrownIsClampedAndCounted) {
  ConformalPair p;
  ASSERT_LT(expected_ratio(), p.material.min_curvature_ratio);  // the case is beyond the bound
  contact::WheelOnRailKinematics k;
  k.wheelset.pose.z = 50e-6;  // 50 µm below touching (z = 0 touches at the crown)
  contact::WheelRailContactResult r;
  p.right.evaluate(k, r);
  ASSERT_EQ(r.patch_count, 1u);
  EXPECT_TRUE(r.patches[0].hertz_clamped);
  EXPECT_EQ(r.clamped_patches, 1u);
  // The spline's vertex curvatures: round-off of the 0.5 mm parabola samples, ≤ 1e-6 of B/A's
  // 1/R terms (3.3 1/m × 0.46 m) — well below the 1e-4 allowed here.
  EXPECT_NEAR(r.min_curvature_ratio, expected_ratio(), 1e-4);
  EXPECT_NEAR(r.patches[0].curvature_ratio, expected_ratio(), 1e-4);
}

TEST(ConformalClamp, RunCountsEveryClampWithTheWorstTime) {
  ConformalPair p;
  const line::Alignment straight;
  const excitation::NoIrregularity none;
  system::ProfileWheelsetContact contact(p.left, p.right, straight, none, 1, 50e3);
  EXPECT_EQ(contact.conformal_clamps().patches, 0);  // the static set-up is not counted
  vehicle::WheelsetMotion m;
  m.speed = 10.0;
  vehicle::WheelsetContactForces f;
  contact.evaluate(0.5, m, vehicle::WheelsetRails{}, f);
  // Deeper: the same curvature ratio up to round-off, so either time may be the worst.
  m.pose.z = 1e-5;
  contact.evaluate(0.75, m, vehicle::WheelsetRails{}, f);
  const auto c = contact.conformal_clamps();
  EXPECT_EQ(c.patches, 4);  // two wheels, two evaluations
  EXPECT_NEAR(c.min_curvature_ratio, expected_ratio(), 1e-4);
  EXPECT_TRUE(c.worst_time == 0.5 || c.worst_time == 0.75);
  contact.reset_conformal_clamps();
  EXPECT_EQ(contact.conformal_clamps().patches, 0);
}

}  // namespace

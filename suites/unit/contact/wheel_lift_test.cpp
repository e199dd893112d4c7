// The run's count of lifted wheels (ProfileWheelsetContact::wheel_lifts, written to run.toml): a
// wheel with no loaded patch is counted per evaluation, a wheelset with both wheels off is counted
// with the time of its first evaluation, and a reset starts the count anew. The geometry is exact:
// a flat wheel 50 µm into a flat-topped rail is in contact, 50 µm above it is not.
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "model/excitation/irregularity.hpp"
#include "model/line/alignment.hpp"
#include "model/system/profile_wheelset_contact.hpp"

namespace {
using namespace ttdyn;

// z = y²/(2R) over ±half_width every 0.5 mm: a gently crowned profile (R ≫ the patch).
contact::Profile crowned(double radius, double half_width, const char* name) {
  std::vector<contact::ProfilePoint> pts;
  for (double y = -half_width; y <= half_width + 1e-12; y += 5e-4)
    pts.push_back({y, y * y / (2.0 * radius)});
  return contact::Profile(std::move(pts), name);
}

struct CrownedPair {
  contact::Profile wheel = crowned(-2.0, 0.05, "flat wheel");  // slightly hollow: never conformal
  contact::Profile rail = crowned(0.30, 0.03, "rail crown");
  contact::Mounting mounting = [] {
    contact::Mounting m;
    m.nominal_radius = 0.46;
    m.gauge = 1.435;
    m.gauge_height = 0.014;
    m.flange_back_position = -0.070;
    m.flange_back_distance = 2.0 * (0.5 * m.gauge + 0.03 + m.flange_back_position);
    return m;
  }();
  contact::ContactMaterial material{};
  contact::WheelRailPair left{wheel, rail, mounting, contact::Side::left, material};
  contact::WheelRailPair right{wheel, rail, mounting, contact::Side::right, material};
};

TEST(WheelLift, CountsLiftedWheelsAndWheelsetsWithTheFirstTime) {
  CrownedPair p;
  const line::Alignment straight;
  const excitation::NoIrregularity none;
  system::ProfileWheelsetContact contact(p.left, p.right, straight, none, 2, 50e3);
  vehicle::WheelsetMotion m;
  m.speed = 10.0;
  vehicle::WheelsetContactForces f;
  auto at = [&](double t, int wheelset, double z, double roll) {
    m.index = wheelset;
    m.pose.z = z;  // from the static state, down positive
    m.pose.roll = roll;
    contact.evaluate(t, m, vehicle::WheelsetRails{}, f);
  };
  at(0.1, 0, 0.0, 0.0);  // at rest: both wheels loaded
  EXPECT_GT(f.wheel[0].P, 0.0);
  EXPECT_GT(f.wheel[1].P, 0.0);
  EXPECT_EQ(contact.wheel_lifts().wheel_evaluations, 0);
  // Static approach: a Hertz contact at 50 kN is tens of µm deep; 1 mm up lifts both wheels.
  at(0.2, 1, -1e-3, 0.0);
  at(0.3, 0, -1e-3, 0.0);
  // Rolled by 2 mrad about the centre: one wheel 1.5 mm up, the other 1.5 mm down.
  at(0.4, 0, 0.0, 2e-3);
  EXPECT_EQ(f.wheel[0].P == 0.0, !(f.wheel[1].P == 0.0)) << "exactly one wheel off";
  const system::WheelLiftStats l = contact.wheel_lifts();
  EXPECT_EQ(l.wheel_evaluations, 5);     // 2 + 2 + 1
  EXPECT_EQ(l.wheelset_evaluations, 2);  // t = 0.2 (wheelset 1) and 0.3 (wheelset 0)
  EXPECT_DOUBLE_EQ(l.first_wheelset_time, 0.2);
  contact.reset_conformal_clamps();
  EXPECT_EQ(contact.wheel_lifts().wheel_evaluations, 0);
  EXPECT_EQ(contact.wheel_lifts().wheelset_evaluations, 0);
}

}  // namespace

// The normal contact on the Manchester benchmark A-2.2 (S1002 on UIC60 at 1360 mm, docs/model.md §7.1)
// against CONTACT, an independent exact half-space solver (E.A.H. Vollebregt; results transcribed in
// reference/data/contact/mbench-a22/, Apache-2.0): with the benchmark's wheelset pose and 10 kN
// prescribed on the right wheel, the normal force, its angle and the contact's place on the rail.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/contact/wheel_rail_pair.hpp"
#include "suites/unit/contact/contact_fixtures.hpp"
#include "suites/support/rel_near.hpp"

namespace contact_benchmark_test {
using namespace ttdyn::contact;

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::string& name) {
  std::ifstream in(std::string(TTDYN_SOURCE_DIR) + "/reference/data/contact/mbench-a22/" + name);
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      continue;
    }
    Row r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

double num(const Row& r, const std::string& k) { return std::stod(r.at(k)); }

// The right wheel at the case's pose, pressed until its vertical load is `load` (bisection on z).
WheelRailContactResult at_load(const WheelRailPair& pair, double y, double yaw, double roll,
                               double load, double rolling_speed) {
  WheelOnRailKinematics k;
  k.speed = 2.0;  // [m/s] VS = 2000 mm/s
  k.rolling_speed = rolling_speed;
  k.wheelset.pose.y = y;
  k.wheelset.pose.yaw = yaw;
  k.wheelset.pose.roll = roll;
  WheelRailContactResult r;
  pair.evaluate(k, r);
  double lo = r.geometry.separation, hi = lo + 1e-3;
  for (int i = 0; i < 80; ++i) {
    k.wheelset.pose.z = 0.5 * (lo + hi);
    pair.evaluate(k, r);
    (r.P < load ? lo : hi) = k.wheelset.pose.z;
  }
  return r;
}

// Tolerances. The normal force at 10 kN vertical load is set by the contact angle and by the creep
// force's vertical share (large in flange contact: FS·sin δ ≈ 0.4·FZ); our Shen–Hedrick–Elkins
// creep against CONTACT's exact rolling solution leaves ≤ 2 % there, and CONTACT revisions differ by
// 0.3 % (README.md): 3 %. Angles: the profiles' spline slopes against CONTACT's, 0.01 rad. Place on
// the rail: Kik–Piotrowski's load centroid against CONTACT's reference point, which is the
// geometric contact point (not the centroid) in non-Hertzian patches (case 2: the region spans 8 mm),
// 1.5 mm. Approach: Kik–Piotrowski's ε = 0.55 approximates the elastic approach within a few per cent
// on Hertzian patches (3.2 % at equal load for a circle, kik_piotrowski.hpp), 6 %.
constexpr double kNormalForceTol = 0.03, kAngleTol = 0.01, kPlaceTol = 1.5e-3, kApproachTol = 0.06;

// Hertz's approach in the non-Hertzian case 2 is 31 % above CONTACT's (0.0255 against 0.0195 mm),
// Kik–Piotrowski's 4.6 %: only the latter is held to kApproachTol.
TEST(ContactBenchmark, RightWheelAgainstContact) {
  const auto cases = read_csv("cases.csv");
  const auto patches = read_csv("patches.csv");
  ASSERT_FALSE(cases.empty());
  ContactMaterial kp_material;
  kp_material.normal_model = NormalModel::kik_piotrowski;
  const WheelRailPair kp(fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(),
                         Side::right, kp_material);
  const WheelRailPair hz(fixtures::s1002(), fixtures::uic60(), fixtures::benchmark_mounting(),
                         Side::right, ContactMaterial{});
  for (const Row& c : cases) {
    if (c.at("source") != "right") continue;
    const Row* p = nullptr;
    for (const Row& q : patches)
      if (q.at("source") == "right" && q.at("case") == c.at("case")) p = &q;
    ASSERT_NE(p, nullptr);
    const double y = num(c, "y_ws_mm") * 1e-3, yaw = num(c, "yaw_ws_rad"),
                 roll = num(c, "roll_ws_rad"), load = num(c, "fz_prescribed_N");
    const double omega = -num(c, "vpitch_ws_rad_s");
    const auto rk = at_load(kp, y, yaw, roll, load, omega);
    const auto rh = at_load(hz, y, yaw, roll, load, omega);
    SCOPED_TRACE(testing::Message() << "right case " << c.at("case") << ", y = " << y * 1e3 << " mm");
    const double fn = num(*p, "fn_N"), angle = -num(*p, "deltcp_tr_rad"),
                 place = num(*p, "ycp_r_mm") * 1e-3, approach = num(*p, "approach_mm") * 1e-3;
    // Angle and place: the normal-force weighted means over the patches (CONTACT merges the two
    // regions of case 11 into one patch, README.md; Kik–Piotrowski keeps them apart, and blends two
    // treatments where a region holds two minima).
    ASSERT_GE(rk.patch_count, 1u);
    double angle_mean = 0.0, place_mean = 0.0;
    for (std::size_t i = 0; i < rk.patch_count; ++i) {
      angle_mean += rk.patches[i].normal_force * rk.patches[i].point.contact_angle / rk.normal_force;
      place_mean += rk.patches[i].normal_force * rk.patches[i].point.rail_profile_y / rk.normal_force;
    }
    EXPECT_REL_NEAR(rk.normal_force, fn, kNormalForceTol);
    EXPECT_REL_NEAR(rh.normal_force, fn, kNormalForceTol);
    if (c.at("case") != "11") {  // CONTACT's one patch over two regions has no one angle or place
      EXPECT_NEAR(angle_mean, angle, kAngleTol);
      EXPECT_NEAR(place_mean, place, kPlaceTol);
    }
    // The approach: the rigid overlap of the deepest point along its normal at the 10 kN pose,
    // which the normal stiffness sets.
    const ContactPoint& deepest = rk.geometry.candidates[0];
    const double overlap = -deepest.separation * std::cos(deepest.contact_angle_rail);
    EXPECT_REL_NEAR(overlap, approach, kApproachTol);
  }
}

}  // namespace contact_benchmark_test

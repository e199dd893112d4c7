// Static state of the car coupled to the track (issue 8, docs/model.md §7.3, §6): the V1v-quick case on
// the flexible, equivalent and rigid tracks, through the same coupled system.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/system/coupled_train_track.hpp"
#include "model/track/equivalent_track.hpp"
#include "model/track/flexible_track.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "suites/support/read_back.hpp"
#include "suites/support/rel_near.hpp"

namespace coupled_static_test {

using namespace ttdyn;

const std::string kCase = std::string(TTDYN_SOURCE_DIR) + "/suites/cases/V1v-quick.toml";

// Issue 8: each wheel 64.7 kN within 0.5 %; the car body's pitch splits the load by a few 1e-4 only.
constexpr double kWheelLoadIsP0 = 5e-3;
constexpr double kWheelLoadSum = 1e-8;  // the car's Newton bound 1e-9 per body, summed
constexpr double kTrackAlone = 1e-6;    // the same static solver and loads: its iterative tolerance
// The equivalent track's point stiffness is the flexible one averaged over the sleeper cycle.
constexpr double kSleeperCycle = 0.05;
// The wheelset sinks by the rail deflection: the Hertz approach differs by the 1e-3 load changes.
constexpr double kRailDeflection = 0.02;
constexpr double kEquivalentTrack = 0.05;  // flexible against equivalent: the sleeper cycle again

struct Static {
  std::unique_ptr<harness::VehicleSetup> s;
  system::CoupledStaticResult r;
};

Static solve(const std::string& model) {
  auto c = harness::load_case(kCase);
  c.tree.set("track.model", model);
  Static out;
  out.s = harness::build_vehicle_model(c);
  out.r = out.s->system->static_equilibrium();
  return out;
}

// Mean static vertical displacement of the four wheelsets (z down, from the car's zero state).
double mean_wheelset_z(const Static& st) {
  double z = 0.0;
  for (int k = 0; k < 4; ++k) z += st.r.x[vehicle::Car::dof(vehicle::Car::wheelset(k), 2)];
  return z / 4.0;
}

TEST(CoupledStatic, FlexibleTrackWheelLoadsAreP0AndSumToTheWeight) {
  const Static st = solve("flexible");
  ASSERT_TRUE(st.r.converged);
  const double weight = st.s->car().weight();
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      // Issue 8: 64.7 kN within 0.5 % (the pitch of the car body shares the load unevenly by a
      // few 1e-4 only; the rail stiffness under the wheels does not change a statically
      // determinate-enough load split noticeably).
      EXPECT_REL_NEAR(st.r.wheel_loads[0][k][s], 64.7e3, kWheelLoadIsP0)
          << "ws" << k + 1 << " side " << s;
      sum += st.r.wheel_loads[0][k][s];
    }
  // The car's Newton bound 1e-9 per body limits the sum to ~1e-8 of the weight.
  EXPECT_REL_NEAR(sum, weight, kWheelLoadSum);
  // The car solve's own bound on the final rails (the last train solve was on them), and the
  // track's residual under the final loads: their change since its last solve, ≤ 1e-7 of P0.
  EXPECT_LE(st.r.cars[0].max_relative_residual, st.r.cars[0].bound);
  EXPECT_LE(st.r.car_relative_residual, 1e-6);
  EXPECT_LE(st.r.track.relative_residual, 1e-8);
  EXPECT_GE(st.r.iterations, 2);
  EXPECT_LE(st.r.last_load_change, 1e-7);
}

// The rail deflection under the wheels equals what the track alone gives for the same loads:
// a fresh flexible track with the same loads at the same load points. This checks that the
// coupled system passes the contact's rail loads unchanged (sign, frame, point) to the track.
// And the deflection is that of the equivalent track's point stiffness (computed by the flexible
// model with unit loads on all points, averaged over the sleeper cycle): z ≈ P/k within the
// sleeper-cycle variation of the compliance (a few %).
TEST(CoupledStatic, RailDeflectionUnderTheWheelsMatchesTheTrackAlone) {
  const Static st = solve("flexible");
  auto c = harness::load_case(kCase);
  const track::TrackParameters p = harness::load_track_parameters(c.tree);
  track::TrackDiscretization d;
  d.window_length = c.tree.number("track.window_length", ttdyn::test::kReadBack);
  d.modes_lateral = static_cast<int>(c.tree.integer("track.modes_lateral", ttdyn::test::kReadBack));
  d.modes_vertical =
      static_cast<int>(c.tree.integer("track.modes_vertical", ttdyn::test::kReadBack));
  d.modes_torsion = static_cast<int>(c.tree.integer("track.modes_torsion", ttdyn::test::kReadBack));
  d.sleeper_modes = static_cast<int>(c.tree.integer("track.sleeper_modes", ttdyn::test::kReadBack));
  track::FlexibleTrackOptions o;
  o.speed = st.s->config.speed;
  track::FlexibleTrack alone(p, d, o);
  std::vector<track::LoadPoint> pts;
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s)
      pts.push_back({s == 0 ? track::Rail::left : track::Rail::right, st.s->system->load_point(k)});
  alone.set_load_points(pts);
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      const auto& L = st.s->system->train().car(0).contact(k).wheel[s].on_rail;
      alone.set_load(2 * k + s, {L.force[2], L.force[1], L.torsion_moment});
    }
  Eigen::VectorXd x = Eigen::VectorXd::Zero(alone.dofs());
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(alone.dofs());
  alone.static_equilibrium(0.0, x);
  track::EquivalentTrack eq(p, d);
  eq.set_load_points(pts);
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      const double z = st.r.rails[0][k][s].pose.z;
      const double z_alone = alone.rail_motion(2 * k + s, x, v).pose.z;
      // Same static solver and loads: agreement to the iterative solver's tolerance.
      EXPECT_REL_NEAR(z, z_alone, kTrackAlone) << "ws" << k + 1 << " side " << s;
      // Order of magnitude of docs/model.md §10.4 (≈ 1 mm under a 64.7 kN wheel on this track).
      EXPECT_GT(z, 0.5e-3);
      EXPECT_LT(z, 2.0e-3);
      const double z_eq = st.r.wheel_loads[0][k][s] / eq.vertical_stiffness(2 * k + s);
      EXPECT_REL_NEAR(z, z_eq, kSleeperCycle) << "ws" << k + 1 << " side " << s;
    }
}

// Static wheel deflection: the rigid track carries the wheels highest; the equivalent and the
// flexible tracks let them sink by about the rail deflection, and by nearly the same amount (the
// equivalent stiffness is the flexible one averaged over the sleeper cycle).
TEST(CoupledStatic, WheelDeflectionOrderingRigidEquivalentFlexible) {
  const Static rigid = solve("rigid"), eq = solve("equivalent"), flex = solve("flexible");
  const double zr = mean_wheelset_z(rigid), ze = mean_wheelset_z(eq), zf = mean_wheelset_z(flex);
  double rail_f = 0.0, rail_e = 0.0;
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      rail_f += flex.r.rails[0][k][s].pose.z / 8.0;
      rail_e += eq.r.rails[0][k][s].pose.z / 8.0;
      EXPECT_EQ(rigid.r.rails[0][k][s].pose.z, 0.0);
    }
  EXPECT_LT(zr, ze);
  EXPECT_LT(zr, zf);
  // The wheelset sinks by the rail deflection (the Hertz approach is the same at the same load,
  // to the 1e-3 of the load differences between the tracks).
  EXPECT_REL_NEAR(ze - zr, rail_e, kRailDeflection);
  EXPECT_REL_NEAR(zf - zr, rail_f, kRailDeflection);
  EXPECT_REL_NEAR(zf, ze, kEquivalentTrack);
  std::printf("static wheelset z: rigid %.6e, equivalent %.6e, flexible %.6e m; rail z: equivalent "
              "%.6e, flexible %.6e m\n", zr, ze, zf, rail_e, rail_f);
}

}  // namespace coupled_static_test

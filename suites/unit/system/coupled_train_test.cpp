// The train coupled to the track (model/system/coupled_train_track.hpp, issue 5), built from the
// case files through the harness as `ttdyn run` builds it:
//  - at rest on level tangent track the inter-car connections carry nothing (rigid) or almost
//    nothing (flexible) and every car's wheel loads are those of the single car (VTM) in the same
//    window, exactly (rigid) or to the effect of those small loads (flexible);
//  - on the rigid track a train whose inter-car elements are inert reproduces the lone car (VTM)
//    car by car — there the cars interact through nothing else. (On the flexible track the cars
//    also interact through the rails, so a lone car is not the reference there; it is not tested.)
//  - the OpenMP car loop gives the same bits with 1 and 2 threads;
//  - a window too short for the train is refused with a message that names the length needed.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/parallel/thread_count.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "suites/support/rel_near.hpp"

namespace coupled_train_test {

using namespace ttdyn;

constexpr double kRigidLoadSum = 1e-8;  // the car's Newton bound 1e-9 per body
// The coupled alternation's load tolerance on the flexible track: 1e-7 of P0 between two sweeps.
constexpr double kFlexibleLoadSum = 2e-7;

harness::LoadedCase ttm_case() {
  return harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/TTM-V1v-quick.toml");
}

// Runs `steps` steps from the coupled static state; returns the final state.
Eigen::VectorXd run(harness::VehicleSetup& s, const system::CoupledStaticResult& st, long steps) {
  auto& sys = *s.system;
  integrator::ZhaiExplicit integ(sys.size(), s.config.dt);
  integ.initialize(sys, 0.0, st.x, Eigen::VectorXd::Zero(sys.size()));
  for (long n = 0; n < steps; ++n) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
  }
  return integ.x();
}

// Static state of the 8-car train vs the lone car (VTM) at car 1's place in the same window.
struct AtRest {
  double connection_relative = 0.0;  // largest connection load / a car's weight
  double worst_load_difference = 0.0;  // max |P − P_lone| / P_lone over all wheels
  double load_sum = 0.0;               // Σ P over all wheels
  double weight = 0.0;                 // Σ weight of the cars
};
AtRest at_rest(const std::string& track_model) {
  auto c = ttm_case();
  c.tree.set("track.model", track_model);
  auto train = harness::build_vehicle_model(c);
  EXPECT_EQ(train->system->cars(), 8);
  const auto st = train->system->static_equilibrium(harness::static_options(*train));
  EXPECT_TRUE(st.converged);
  auto c1 = ttm_case();
  c1.tree.set("track.model", track_model);
  c1.tree.set("formation.cars", "1");
  auto vtm = harness::build_vehicle_model(c1);
  const auto st1 = vtm->system->static_equilibrium(harness::static_options(*vtm));
  AtRest r;
  r.connection_relative = st.max_connection_force_relative;
  double sum = 0.0;
  for (int car = 0; car < 8; ++car)
    for (int k = 0; k < 4; ++k)
      for (int side = 0; side < 2; ++side) {
        const double P = st.wheel_loads[car][k][side], P1 = st1.wheel_loads[0][k][side];
        r.worst_load_difference = std::max(r.worst_load_difference, std::abs(P - P1) / P1);
        sum += P;
      }
  r.load_sum = sum;
  r.weight = 8.0 * train->car(0).weight();
  std::printf("8 cars at rest on the %s track: %d alternations, largest connection load %.3e N "
              "(%.2e of a car's weight), wheel loads vs the lone car %.2e, sum/weight − 1 = %.2e\n",
              track_model.c_str(), st.iterations, st.max_connection_force, r.connection_relative,
              r.worst_load_difference, r.load_sum / r.weight - 1.0);
  return r;
}

// Issue 5 must-show on the rigid track: every car stands at its own static state, which the
// connections (measured from the nominal configuration) see as zero deflection.
TEST(CoupledTrain, AtRestOnRigidTrackConnectionsCarryNothingAndWheelLoadsAreASingleCars) {
  const AtRest r = at_rest("rigid");
  EXPECT_LT(r.connection_relative, 1e-6);    // observed ≈ 1e-22 relative (round-off)
  EXPECT_LT(r.worst_load_difference, 1e-9);  // the same car solve at the same state: equal
  EXPECT_REL_NEAR(r.load_sum, r.weight, kRigidLoadSum);
}

// On the flexible track the cars sink ≈ 0.77 mm and each car's static state pitches slightly (its
// front and rear wheel loads differ by ≈ 3 N of 64.7 kN even as a lone car). Adjacent body ends
// then miss each other by a few µm, and the diaphragms (0.5 MN/m) carry ≈ 3.3–3.8 N vertically
// (observed, all seven alike), 7.4e-6 of a car's weight — above the 1e-6 the issue states for
// rigid rails, so the bound here is 2e-5 W. Those end forces (≈ 3.5 N × 24.5 m between the ends)
// shift ≈ 1.2 N per wheel from the front to the rear bogie of each car (86 N·m over 17.5 m, 4
// wheels), 1.9e-5 of P: bound 5e-5. The sum of the wheel loads is the weight to the coupled
// alternation's load tolerance (1e-7 of P0 between the last two sweeps): bound 2e-7.
TEST(CoupledTrain, AtRestOnFlexibleTrackConnectionsNearlyFreeAndWheelLoadsNearlyASingleCars) {
  const AtRest r = at_rest("flexible");
  EXPECT_LT(r.connection_relative, 2e-5);
  EXPECT_LT(r.worst_load_difference, 5e-5);
  EXPECT_REL_NEAR(r.load_sum, r.weight, kFlexibleLoadSum);
}

// On the rigid track with inert inter-car elements (coupler slack beyond any motion, dampers and
// diaphragm without stiffness or damping) each car of a 2-car train is the lone car at its place.
TEST(CoupledTrain, InertConnectionsOnRigidTrackReproduceTheLoneCarCarByCar) {
  auto inert = [](harness::LoadedCase& c) {
    c.tree.set("track.model", "rigid");
    c.tree.set("run.dt", "5.0e-5");  // rigid track: the car alone is stable to 6.8e-4 s
    c.tree.set("intercar.coupler.slack", "0.5");
    c.tree.set("intercar.coupler.stage_change", "1.0");
    c.tree.set("intercar.damper.damping_low", "0.0");
    c.tree.set("intercar.damper.damping_high", "0.0");
    c.tree.set("intercar.damper.stop_stiffness", "0.0");
    c.tree.set("intercar.diaphragm.translational_stiffness", "0.0");
    c.tree.set("intercar.diaphragm.rotational_stiffness", "0.0");
  };
  // The defect starts 0.5 m ahead of car 1's leading wheelset; in 16000 steps (0.8 s, 67 m) car
  // 2's last wheelset (35 m behind car 1's centre) has passed it too, so both cars move.
  auto defect_near = [](harness::LoadedCase& c) { c.tree.set("irregularity.start", "10.5"); };
  auto c = ttm_case();
  inert(c);
  defect_near(c);
  c.tree.set("formation.cars", "2");
  auto train = harness::build_vehicle_model(c);
  const auto st = train->system->static_equilibrium(harness::static_options(*train));
  const long steps = 16000;
  const Eigen::VectorXd x = run(*train, st, steps);
  const double spacing = train->config.intercar.car_centre_spacing;
  for (int k = 0; k < 2; ++k) {
    auto ck = ttm_case();
    inert(ck);
    defect_near(ck);
    ck.tree.set("formation.cars", "1");
    ck.tree.set("run.start", std::to_string(-k * spacing));
    auto lone = harness::build_vehicle_model(ck);
    const auto stk = lone->system->static_equilibrium(harness::static_options(*lone));
    const Eigen::VectorXd xk = run(*lone, stk, steps);
    const Eigen::Index o = train->train->offset(k);
    ASSERT_EQ(xk.size(), train->car(k).size());
    const Eigen::VectorXd seg = x.segment(o, xk.size());
    const double peak = xk.cwiseAbs().maxCoeff();
    // Integration round-off only: the same equations with loads that are exactly zero.
    EXPECT_LE((seg - xk).cwiseAbs().maxCoeff(), 1e-12 * peak) << "car " << k + 1;
    // The defect moved the car (10 mm dip: the wheelsets follow it by mm).
    EXPECT_GT((xk - stk.x).cwiseAbs().maxCoeff(), 1e-4) << "car " << k + 1 << " must have moved";
  }
}

// The OpenMP car loop (schedule(static)) gives identical bits for 1 and 2 threads (the
// no-allocation check of the train is in coupled_system_test.cpp, beside the counting allocator).
TEST(CoupledTrain, ThreadCountDoesNotChangeABit) {
  // Rigid track (the parallel loop is the cars' and connections'; the track is serial), 3 cars,
  // the defect under car 1 at once, the real connections, 2000 steps of 5e-5 s (0.1 s).
  auto once = [](int threads) {
    parallel::set_thread_count(threads);
    auto c = ttm_case();
    c.tree.set("track.model", "rigid");
    c.tree.set("run.dt", "5.0e-5");
    c.tree.set("irregularity.start", "10.5");  // 0.5 m ahead of car 1's leading wheelset
    c.tree.set("formation.cars", "3");
    auto s = harness::build_vehicle_model(c);
    const auto st = s->system->static_equilibrium(harness::static_options(*s));
    return run(*s, st, 2000);
  };
  const Eigen::VectorXd x1 = once(1), x2 = once(2);
  parallel::set_thread_count(1);
  ASSERT_EQ(x1.size(), x2.size());
  long differing = 0;
  for (Eigen::Index i = 0; i < x1.size(); ++i) differing += x1[i] != x2[i];
  EXPECT_EQ(differing, 0);
  EXPECT_GT(x1.cwiseAbs().maxCoeff(), 1e-4);  // the defect moved the train (mm)
}

// The window must hold the train and both clearances (docs/model.md §6); the message says how long.
TEST(CoupledTrain, WindowTooShortForTheTrainIsRefused) {
  auto c = ttm_case();
  c.tree.set("track.window_length", "300.0");
  try {
    harness::build_vehicle_model(c);
    FAIL() << "a 300 m window cannot hold 60 + 195 + 60 m";
  } catch (const harness::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("track.window_length"), std::string::npos) << m;
    EXPECT_NE(m.find("315"), std::string::npos) << m;  // 60 + 195 + 60 m
  }
}

}  // namespace coupled_train_test

// The train coupled to the track (model/system/coupled_train_track.hpp, issue 5), built from the
// case files through the harness as `ttdyn run` builds it:
//  - at rest on level tangent flexible track the inter-car connections carry (almost) nothing and
//    every car's wheel loads are those of the single car (VTM) in the same window;
//  - on the rigid track a train whose inter-car elements are inert reproduces the lone car (VTM)
//    car by car — there the cars interact through nothing else. (On the flexible track the cars
//    also interact through the rails, so a lone car is not the reference there; it is not tested.)
//  - the OpenMP car loop gives the same bits with 1 and 2 threads, and a step allocates nothing;
//  - a window too short for the train is refused with a message that names the length needed.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/system/threads.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/run/vehicle_case.hpp"

#include "suites/support/counting_allocator.hpp"

namespace {

using namespace ttdyn;

harness::LoadedCase ttm_case() {
  return harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/TTM-V1v-quick.toml");
}

// Runs `steps` steps from the coupled static state; returns the final state.
Eigen::VectorXd run(harness::VehicleSetup& s, const system::CoupledStaticResult& st, long steps,
                    long* allocs = nullptr) {
  auto& sys = *s.system;
  integrator::ZhaiExplicit integ(sys.size(), s.dt);
  integ.initialize(sys, 0.0, st.x, Eigen::VectorXd::Zero(sys.size()));
  const long before = ttdyn::test::allocation_count();
  for (long n = 0; n < steps; ++n) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
  }
  if (allocs) *allocs = ttdyn::test::allocation_count() - before;
  return integ.x();
}

TEST(CoupledTrain, AtRestOnFlexibleTrackConnectionsAreFreeAndWheelLoadsAreASingleCars) {
  auto c = ttm_case();
  auto train = harness::build_vehicle_model(c);
  ASSERT_EQ(train->system->cars(), 8);
  const auto st = train->system->static_equilibrium();
  ASSERT_TRUE(st.converged);
  const double weight = train->car(0).weight();
  // Issue 5 must-show: connection forces below 1e-6 of a car's weight at rest. They arise only
  // from the cars settling by slightly different amounts on rails that neighbouring bogies
  // deflect (the coupled static solve includes them).
  EXPECT_LT(st.max_connection_force_relative, 1e-6);
  std::printf("8-car static on the flexible track: %d alternations, largest connection load "
              "%.3e N (%.2e of a car's weight)\n",
              st.iterations, st.max_connection_force, st.max_connection_force_relative);

  // The single car (VTM) in the same window at car 1's place.
  auto c1 = ttm_case();
  c1.tree.set("formation.cars", "1");
  auto vtm = harness::build_vehicle_model(c1);
  const auto st1 = vtm->system->static_equilibrium();
  double worst = 0.0, sum = 0.0;
  for (int car = 0; car < 8; ++car)
    for (int k = 0; k < 4; ++k)
      for (int side = 0; side < 2; ++side) {
        const double P = st.wheel_loads[car][k][side], P1 = st1.wheel_loads[0][k][side];
        worst = std::max(worst, std::abs(P - P1) / P1);
        sum += P;
      }
  // The load split of a car follows its own statics (symmetric car, level track); the rails
  // under the inner bogies of a train sink by a few µm more than under a lone car's (the
  // neighbour's bogie 5 m away), which moves the split by far less than 1e-5 (observed: see the
  // print). 1e-5 of P0 = 0.65 N.
  EXPECT_LT(worst, 1e-5);
  EXPECT_NEAR(sum / (8.0 * weight), 1.0, 1e-8);  // the cars' Newton bound, 1e-9 per body
  std::printf("largest wheel-load difference to the lone car %.3e of P\n", worst);
}

// On the rigid track with inert inter-car elements (coupler slack beyond any motion, dampers and
// diaphragm without stiffness or damping) each car of a 3-car train is the lone car at its place.
TEST(CoupledTrain, InertConnectionsOnRigidTrackReproduceTheLoneCarCarByCar) {
  auto inert = [](harness::LoadedCase& c) {
    c.tree.set("track.model", "rigid");
    c.tree.set("intercar.coupler.slack", "0.5");
    c.tree.set("intercar.coupler.stage_change", "1.0");
    c.tree.set("intercar.damper.damping_low", "0.0");
    c.tree.set("intercar.damper.damping_high", "0.0");
    c.tree.set("intercar.damper.stop_stiffness", "0.0");
    c.tree.set("intercar.diaphragm.translational_stiffness", "0.0");
    c.tree.set("intercar.diaphragm.rotational_stiffness", "0.0");
  };
  // The defect starts 2 m ahead of car 1's leading wheelset; in 80000 steps (1.12 s, 93 m) car
  // 3's last wheelset (60 m behind car 1's centre) has passed it too, so every car moves.
  auto defect_near = [](harness::LoadedCase& c) { c.tree.set("irregularity.start", "12.0"); };
  auto c = ttm_case();
  inert(c);
  defect_near(c);
  c.tree.set("formation.cars", "3");
  auto train = harness::build_vehicle_model(c);
  const auto st = train->system->static_equilibrium();
  const long steps = 80000;
  const Eigen::VectorXd x = run(*train, st, steps);
  const double spacing = train->intercar.car_centre_spacing;
  for (int k = 0; k < 3; ++k) {
    auto ck = ttm_case();
    inert(ck);
    defect_near(ck);
    ck.tree.set("formation.cars", "1");
    ck.tree.set("run.start", std::to_string(-k * spacing));
    auto lone = harness::build_vehicle_model(ck);
    const auto stk = lone->system->static_equilibrium();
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

// The OpenMP car loop (schedule(static)) gives identical bits for 1 and 2 threads; no step
// allocates (with the threads' pool already started by the static solve).
TEST(CoupledTrain, ThreadCountDoesNotChangeABitAndAStepDoesNotAllocate) {
  auto once = [](int threads, long* allocs) {
    system::set_thread_count(threads);
    auto c = ttm_case();
    c.tree.set("track.model", "equivalent");
    auto s = harness::build_vehicle_model(c);
    const auto st = s->system->static_equilibrium();
    return run(*s, st, 2000, allocs);
  };
  long a1 = -1, a2 = -1;
  const Eigen::VectorXd x1 = once(1, &a1), x2 = once(2, &a2);
  system::set_thread_count(1);
  ASSERT_EQ(x1.size(), x2.size());
  long differing = 0;
  for (Eigen::Index i = 0; i < x1.size(); ++i) differing += x1[i] != x2[i];
  EXPECT_EQ(differing, 0);
  EXPECT_GT(x1.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a1, 0);
  EXPECT_EQ(a2, 0);
}

// The window must hold the train and both clearances (DESIGN §6); the message says how long.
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

}  // namespace

// The coupled car–track system (model/system/coupled_train_track.hpp; VTM = its one-car formation): no allocation per
// integrator step, bit-identical repeated runs, the rigid track reproducing the car alone, and the
// load points placed in the window as docs/model.md §6 asks. This file replaces the global operator new
// of unit_system with a counting one (read only around the calls under test).
#include <vector>
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/coupled_train_track.hpp"
#include "model/system/runaway_guard.hpp"
#include "model/parallel/thread_count.hpp"
#include "model/vehicle/static_equilibrium.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"

#include "suites/support/counting_allocator.hpp"

namespace {

using namespace ttdyn;

std::unique_ptr<harness::VehicleSetup> setup(const std::string& model, const std::string& file) {
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/" + file);
  c.tree.set("track.model", model);
  return harness::build_vehicle_model(c);
}

// Runs `steps` steps from the coupled static state at the case's Δt; returns the final state.
Eigen::VectorXd run(harness::VehicleSetup& s, long steps, long* allocs = nullptr) {
  auto& sys = *s.system;
  const auto st = sys.static_equilibrium(harness::static_options(s));
  integrator::ZhaiExplicit integ(sys.size(), s.config.dt);
  integ.initialize(sys, 0.0, st.x, Eigen::VectorXd::Zero(sys.size()));
  system::RunAwayGuard guard(sys, s.config.runaway);  // as the runner's loop: checked every step
  const long before = ttdyn::test::allocation_count();
  for (long n = 0; n < steps; ++n) {
    const double t0 = integ.time();
    integ.step(sys);
    sys.after_step(t0, integ.time(), integ.x_mut(), integ.v_mut());
    EXPECT_FALSE(guard.check(integ.time(), integ.x(), integ.v())) << guard.report().message();
  }
  if (allocs) *allocs = ttdyn::test::allocation_count() - before;
  return integ.x();
}

TEST(CoupledSystem, NoAllocationPerStepOnEveryTrack) {
  for (const char* model : {"flexible", "equivalent", "rigid"}) {
    auto s = setup(model, "V1v-quick.toml");
    long allocs = -1;
    // 3000 steps = 42 ms = 3.5 m: several sleepers re-enter the window (every 0.6 m).
    run(*s, 3000, &allocs);
    EXPECT_EQ(allocs, 0) << model;
  }
}

// A 3-car train (issue 5) on the flexible track with 2 car-loop threads (the parallel path): no
// step allocates (OpenMP's thread pool is started by the static solve, before the count).
TEST(CoupledSystem, NoAllocationPerStepForTheTrain) {
  parallel::set_thread_count(2);
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/TTM-V1v-quick.toml");
  c.tree.set("formation.cars", "3");
  auto s = harness::build_vehicle_model(c);
  long allocs = -1;
  run(*s, 300, &allocs);
  EXPECT_EQ(allocs, 0);
  parallel::set_thread_count(1);
}

TEST(CoupledSystem, TwoRunsAreBitIdentical) {
  for (const char* model : {"flexible", "equivalent"}) {
    auto a = setup(model, "V1l-quick.toml");
    auto b = setup(model, "V1l-quick.toml");
    const Eigen::VectorXd xa = run(*a, 1500), xb = run(*b, 1500);
    ASSERT_EQ(xa.size(), xb.size());
    long differing = 0;
    for (Eigen::Index i = 0; i < xa.size(); ++i) differing += xa[i] != xb[i];
    EXPECT_EQ(differing, 0) << model;
  }
}

// On the rigid track the coupled system has no track coordinates and zero rail motion: it must
// reproduce the car integrated on its own bit for bit (the VTM-rigid goldens depend on it).
TEST(CoupledSystem, RigidTrackReproducesTheCarAlone) {
  auto s = setup("rigid", "V1v-quick.toml");
  ASSERT_EQ(s->system->track_size(), 0);
  const auto car_static = vehicle::solve_static_equilibrium(s->car());
  integrator::ZhaiExplicit integ(s->car().size(), s->config.dt);
  integ.initialize(s->car(), 0.0, car_static.x, Eigen::VectorXd::Zero(s->car().size()));
  for (int n = 0; n < 1000; ++n) integ.step(s->car());
  const Eigen::VectorXd coupled = run(*s, 1000);
  ASSERT_EQ(coupled.size(), integ.x().size());
  for (Eigen::Index i = 0; i < coupled.size(); ++i) EXPECT_EQ(coupled[i], integ.x()[i]) << i;
}

// Placement (docs/model.md §6): the leading wheelset front_clearance behind the window front, the
// wheelsets at the car's axle spacing, and a window too short for 60 m at the rear refused.
TEST(CoupledSystem, LoadPointsFollowThePlacementRule) {
  auto s = setup("flexible", "V1v-quick.toml");
  const auto& sys = *s->system;
  const double l = 150.0, clear = 65.0;  // V1v-quick: window_length, front_clearance
  EXPECT_DOUBLE_EQ(sys.load_point(0), l - clear);
  const auto& b = s->car().bodies();
  for (int k = 1; k < 4; ++k)
    EXPECT_NEAR(sys.load_point(0) - sys.load_point(k),
                b[vehicle::Car::wheelset(0)].s_offset - b[vehicle::Car::wheelset(k)].s_offset,
                1e-12);
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/V1v-quick.toml");
  c.tree.set("track.front_clearance", "80.0");  // last wheelset then 50 m from the rear
  EXPECT_THROW(harness::build_vehicle_model(c), std::exception);
}

}  // namespace

// The allocation checks above are only meaningful if the counting operator new is the one linked.
TEST(CountingAllocator, CountsAHeapAllocationInThisProgram) {
  const long before = ttdyn::test::allocation_count();
  auto* p = new std::vector<double>(16);
  EXPECT_GE(ttdyn::test::allocation_count() - before, 1);
  delete p;
}

// The run-away guard (model/system/runaway_guard.hpp, issue 15 item 7): silent on a healthy state,
// and on a non-finite state, an excessive wheel–rail force or a penetration beyond its bound it
// names the car, the body or wheelset and the degree of freedom. (No allocation while silent:
// coupled_system_test.cpp runs it in its counted time loop.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/system/runaway_guard.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"

namespace {

using namespace ttdyn;
using vehicle::Car;

struct Fixture {
  std::unique_ptr<harness::VehicleSetup> s;
  Eigen::VectorXd x, v, a;
  Fixture() {
    const auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) +
                                      "/suites/cases/VTM-rigid-tangent-quick.toml");
    s = harness::build_vehicle_model(c);
    x = s->system->static_equilibrium(harness::static_options(*s)).x;
    v = Eigen::VectorXd::Zero(x.size());
    a = v;
  }
  // Evaluates the system at (x, v) so the cars' contact outputs belong to it, then checks.
  bool check(system::RunAwayGuard& g) {
    s->system->accelerations(0.25, x, v, a);
    return g.check(0.25, x, v);
  }
};

TEST(RunAwayGuard, SilentAtTheStaticState) {
  Fixture f;
  system::RunAwayGuard g(*f.s->system, {});
  f.s->system->accelerations(0.0, f.x, f.v, f.a);
  EXPECT_FALSE(g.check(0.0, f.x, f.v));
  EXPECT_FALSE(g.report().detected);
}

TEST(RunAwayGuard, NamesTheNonFiniteDegreeOfFreedom) {
  Fixture f;
  system::RunAwayGuard g(*f.s->system, {});
  f.v[Car::dof(Car::wheelset(1), vehicle::kYaw)] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(g.check(0.125, f.x, f.v));
  EXPECT_EQ(g.report().where, "car1 ws2 yaw");
  EXPECT_EQ(g.report().what, "velocity not finite (inf)");
  EXPECT_EQ(g.report().message(), "t = 0.125 s: car1 ws2 yaw: velocity not finite (inf)");
  system::RunAwayGuard h(*f.s->system, {});
  f.v.setZero();
  f.x[Car::dof(Car::bogie(0), vehicle::kRoll)] = std::nan("");
  EXPECT_TRUE(h.check(0.5, f.x, f.v));
  EXPECT_EQ(h.report().where, "car1 bogie1 roll");
  EXPECT_EQ(h.describe(Car::dof(Car::wheelset(3), vehicle::kPitch)), "car1 ws4 spin");
  EXPECT_EQ(h.describe(Car::dof(Car::kCarBody, vehicle::kPitch)), "car1 body pitch");
}

TEST(RunAwayGuard, StopsAWheelPressedBeyondTheForceBound) {
  Fixture f;
  system::RunAwayGuard g(*f.s->system, {});
  // 1 mm deeper: Hertz gives ≈ ((δ0 + 1 mm)/G)^1.5 ≈ 50·P0 (δ0 ≈ 0.08 mm, G ≈ 5e−8 m/N^2/3),
  // beyond the default 20·P0.
  f.x[Car::dof(Car::wheelset(0), vehicle::kZ)] += 1e-3;
  ASSERT_TRUE(f.check(g));
  EXPECT_EQ(g.report().where, "car1 ws1 z");
  EXPECT_NE(g.report().what.find("normal force P = "), std::string::npos) << g.report().what;
  EXPECT_NE(g.report().what.find("beyond 20·P0 = "), std::string::npos) << g.report().what;
}

TEST(RunAwayGuard, StopsAPenetrationBeyondItsBound) {
  Fixture f;
  system::RunAwayBounds b;
  b.force_factor = 1e6;       // the force alone would not trip
  b.max_penetration = 5e-4;   // m
  system::RunAwayGuard g(*f.s->system, b);
  f.x[Car::dof(Car::wheelset(2), vehicle::kZ)] += 1e-3;
  ASSERT_TRUE(f.check(g));
  EXPECT_EQ(g.report().where, "car1 ws3 z");
  EXPECT_NE(g.report().what.find("penetration"), std::string::npos) << g.report().what;
  // Within the bounds again: silent.
  system::RunAwayGuard quiet(*f.s->system, b);
  f.x[Car::dof(Car::wheelset(2), vehicle::kZ)] -= 1e-3;
  EXPECT_FALSE(f.check(quiet));
}

TEST(RunAwayBounds, RejectsNonsense) {
  system::RunAwayBounds b;
  b.force_factor = 0.5;
  EXPECT_THROW(b.validate(), std::invalid_argument);
  b = {};
  b.max_penetration = 0.0;
  EXPECT_THROW(b.validate(), std::invalid_argument);
}

}  // namespace

// A static solve that does not converge says where and by how much (issue 16): forced with an
// iteration cap of 1, the train's Newton throws vehicle::StaticNotConverged whose message names
// the worst body and gives its residual in N and as a fraction of its weight to four significant
// digits (%.3e), and those figures are the residual of the coupled train evaluated afresh at the
// returned state — not a bookkeeping value of the solver. The coupled system's message carries
// the same kind of figures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/system/coupled_train_track.hpp"
#include "model/system/train_static.hpp"
#include "model/vehicle/static_equilibrium.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "suites/support/rel_near.hpp"

namespace static_report_test {

using namespace ttdyn;
using vehicle::Car;

// %.3e prints four significant digits: a printed figure is within half a unit of the fourth.
constexpr double kPrintedDigits = 5e-4;

std::unique_ptr<harness::VehicleSetup> two_car_train() {
  // On a random track: ≈ 1 mm of irregularity under the wheels, so the zero state (the static
  // state on smooth rails) is far from the static state.
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/V2-quick.toml");
  c.tree.set("formation.cars", "2");
  c.tree.set("track.model", "rigid");
  return harness::build_vehicle_model(c);
}

std::string e3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

TEST(StaticReport, NonConvergedTrainSolveReportsTheWorstBodyInNewtonsAndOfItsWeight) {
  auto s = two_car_train();
  system::Train& train = *s->train;
  system::TrainStaticOptions o;
  o.newton.max_iterations = 1;
  o.start = Eigen::VectorXd::Zero(train.size());  // the smooth-rail state, on the random rails
  try {
    system::solve_train_static(train, o);
    FAIL() << "one Newton iteration from the zero state cannot reach 1e-9 of the weights";
  } catch (const vehicle::StaticNotConverged& e) {
    const std::string m = e.what();
    const auto& res = e.result();
    ASSERT_EQ(res.bodies.size(), 14u);  // 2 cars × 7 bodies
    const vehicle::BodyResidual& w = res.bodies[res.worst_body];
    EXPECT_GT(w.relative, o.newton.relative_bound);
    EXPECT_NE(m.find(w.name), std::string::npos) << m;
    EXPECT_NE(m.find(e3(w.relative) + " of"), std::string::npos) << m;
    EXPECT_NE(m.find(e3(w.force) + " N"), std::string::npos) << m;
    EXPECT_NE(m.find("after 1 Newton iterations"), std::string::npos) << m;
    // The same figure from a fresh evaluation of the train at the returned state.
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(train.size());
    Eigen::VectorXd a(train.size());
    train.accelerations(0.0, res.x, v, a);
    const int car = w.name.rfind("car2", 0) == 0 ? 1 : 0;
    const Car& c = train.car(car);
    int body = -1;
    for (int b = 0; b < Car::kBodies; ++b)
      if (w.name == "car" + std::to_string(car + 1) + " " + c.bodies()[b].name) body = b;
    ASSERT_GE(body, 0) << w.name;
    double force = 0.0;
    for (int d = 0; d < 3; ++d) {
      if (body == Car::kCarBody && d == vehicle::kX) continue;  // neutral
      const Eigen::Index i = train.offset(car) + Car::dof(body, d);
      force = std::max(force, std::abs(train.inertia()[i] * a[i]));
    }
    EXPECT_REL_NEAR(std::stod(e3(w.force)), force, kPrintedDigits) << m;
    std::printf("%s\n", m.c_str());
  }
}

TEST(StaticReport, NonConvergedCoupledSolveCarriesTheResidualFigures) {
  auto s = two_car_train();
  system::CoupledStaticOptions o = harness::static_options(*s);
  o.newton.max_iterations = 1;
  try {
    s->system->static_equilibrium(o);
    FAIL() << "one Newton iteration cannot reach 1e-9 of the weights";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("largest residual "), std::string::npos) << m;
    EXPECT_NE(m.find(" N, "), std::string::npos) << m;
    EXPECT_NE(m.find("of its weight"), std::string::npos) << m;
    EXPECT_NE(m.find("e-"), std::string::npos) << m;  // %.3e figures
    std::printf("%s\n", m.c_str());
  }
}

}  // namespace static_report_test

// The coupled static solution of a train whose vestibule diaphragms are ten times the estimated
// stiffness (issue 16: with ×4 the old car-by-car sweep stopped "without convergence"): it
// converges on the rigid and the flexible track; the wheel loads carry the train's weight, taken
// independently from the vehicle parameter file (total mass × g); and the residual of every body
// of every car, evaluated afresh by the coupled system at the returned state (as the integrator
// sees it at t = 0), is below the stated bound of its weight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/system/coupled_train_track.hpp"
#include "model/vehicle/car.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/params/param_tree.hpp"
#include "tools/harness/run/vehicle_case.hpp"
#include "suites/support/read_back.hpp"
#include "suites/support/rel_near.hpp"

namespace stiff_diaphragm_static_test {

using namespace ttdyn;
using vehicle::Car;

// The requirement for the sum of the wheel loads; with every body within 1e−8 of its
// weight the sum is expected to hold to ≈ 1e−8 of the train's weight.
constexpr double kWeightSumTolerance = 1e-6;
constexpr double kStiffening = 10.0;  // the issue's ×10 case
constexpr int kCars = 4;              // two cars with two neighbours: the stiff chain's middle
constexpr double kGravity = 9.81;     // m/s², standard gravity (the parameter file has no g)

// Train weight from the vehicle parameter file itself: (Mc + 2 Mb + 4 Mw)·g per car.
double weight_from_parameter_file(int cars) {
  const auto p = harness::ParamTree::from_file(std::string(TTDYN_SOURCE_DIR) +
                                               "/reference/data/params/crh380a.toml");
  const double car_mass =
      p.number("carbody.mass", ttdyn::test::kReadBack) +
      2.0 * p.number("bogie.mass", ttdyn::test::kReadBack) +
      4.0 * p.number("wheelset.mass", ttdyn::test::kReadBack);
  return cars * car_mass * kGravity;
}

void scale_key(harness::LoadedCase& c, const std::string& key, double factor) {
  char v[64];
  std::snprintf(v, sizeof v, "%.17g", c.tree.number(key, ttdyn::test::kReadBack) * factor);
  c.tree.set(key, v);
}

void check_stiff_train(const std::string& track_model) {
  auto c = harness::load_case(std::string(TTDYN_SOURCE_DIR) + "/suites/cases/V2-quick.toml");
  c.tree.set("formation.cars", std::to_string(kCars));
  c.tree.set("track.model", track_model);
  scale_key(c, "intercar.diaphragm.translational_stiffness", kStiffening);
  scale_key(c, "intercar.diaphragm.rotational_stiffness", kStiffening);
  auto s = harness::build_vehicle_model(c);
  auto& sys = *s->system;
  const system::CoupledStaticResult r = sys.static_equilibrium(harness::static_options(*s));
  ASSERT_TRUE(r.converged);
  // The stiff diaphragms are loaded: the cars stand on different irregularity heights.
  EXPECT_GT(r.max_connection_force, 10.0) << "N: the connections must take part";

  double sum = 0.0;
  for (const auto& car : r.wheel_loads)
    for (const auto& ws : car) sum += ws[0] + ws[1];
  const double weight = weight_from_parameter_file(kCars);
  EXPECT_REL_NEAR(sum, weight, kWeightSumTolerance) << track_model;

  // Fresh evaluation of the train at the static state, velocities zero, on the rails the static
  // state is defined on (the result's rails: the track's deflection under the wheels and the
  // vertical irregularity only; the lateral one acts from t = 0).
  auto& train = sys.train();
  const Eigen::Index nc = train.size();
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(nc);
  Eigen::VectorXd a(nc);
  ASSERT_EQ(r.rails.size(), static_cast<std::size_t>(kCars));
  EXPECT_EQ(r.rails[0][0].irregularity.lateral, 0.0) << "the lateral irregularity is left out";
  EXPECT_EQ(r.rails[0][0].irregularity.vertical, 1.0) << "the vertical irregularity is whole";
  train.accelerations(0.0, r.x.head(nc), v, a, r.rails);
  double worst = 0.0;
  for (int k = 0; k < kCars; ++k) {
    const Car& car = train.car(k);
    for (int b = 0; b < Car::kBodies; ++b) {
      const double W = car.bodies()[b].inertia.mass * car.parameters().gravity;
      for (int d = 0; d < vehicle::kDofPerBody; ++d) {
        // Neutral (no static stiffness, held): the car body's x and the wheelsets' spin.
        if ((b == Car::kCarBody && d == vehicle::kX) || (car.bodies()[b].spins && d == vehicle::kPitch))
          continue;
        const Eigen::Index i = train.offset(k) + Car::dof(b, d);
        const double rel = std::abs(train.inertia()[i] * a[i]) / W;  // moments per 1 m
        worst = std::max(worst, rel);
        EXPECT_LE(rel, r.bound) << track_model << " car" << k + 1 << " " << car.bodies()[b].name
                                << " dof " << d;
      }
    }
  }
  std::printf("%d cars, diaphragm x%.0f, %s track: %d alternations, %d Newton iterations, "
              "largest body residual %.3e of its weight (bound %.1e), sum of wheel loads / weight "
              "- 1 = %.3e, largest connection load %.3e N\n",
              kCars, kStiffening, track_model.c_str(), r.iterations, r.newton_iterations, worst,
              r.bound, sum / weight - 1.0, r.max_connection_force);
}

TEST(StiffDiaphragmStatic, TrainOnRigidTrackConvergesCarriesItsWeightAndEveryBodyIsInBound) {
  check_stiff_train("rigid");
}

TEST(StiffDiaphragmStatic, TrainOnFlexibleTrackConvergesCarriesItsWeightAndEveryBodyIsInBound) {
  check_stiff_train("flexible");
}

}  // namespace stiff_diaphragm_static_test

// The train (docs/model.md §5, §9): N cars in one state, connections applied via external loads;
// static equilibrium, VTM reproduction with inert connections, mirror symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train.hpp"
#include "model/system/train_static.hpp"
#include "model/vehicle/static_equilibrium.hpp"
#include "suites/unit/system/train_fixture.hpp"
#include "suites/support/rel_near.hpp"

namespace train_test {

using namespace ttdyn;
using namespace ttdyn::system;
using vehicle::Car;

constexpr double kSpeed = 300.0 / 3.6;
constexpr double kDt = 1e-4;  // ω_max·Δt ≈ 0.12 for the stiffest (Hertz) mode of the car
// Seven bodies per car within the Newton bound 1e-9 of their weights: the sum within 1e-8.
constexpr double kWheelLoadSum = 1e-8;

TEST(Train, LaysOutCarsFrontToRearInOneState) {
  ttest::Formation f(3);
  const line::Alignment line;
  Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {kSpeed, 100.0});
  ASSERT_EQ(train.cars(), 3);
  EXPECT_EQ(train.connections(), 2);
  EXPECT_EQ(train.size(), 3 * train.car(0).size());
  EXPECT_EQ(train.offset(2), 2 * train.car(0).size());
  EXPECT_DOUBLE_EQ(train.car_centre(0, 0.0), 100.0);
  EXPECT_DOUBLE_EQ(train.car_centre(2, 0.0), 50.0);  // 25 m spacing, car 1 in front
  EXPECT_EQ(train.car(1).running().first_wheelset_index, 4);
  EXPECT_THROW(Train(f.cars(), line, {f.pointers[0]}, ttest::crh380a_intercar(), {kSpeed, 0.0}),
               std::invalid_argument);
}

TEST(Train, AtRestOnLevelTangentTheConnectionsCarryNothingAndWheelLoadsAreSingleCars) {
  ttest::Formation f(4);
  const line::Alignment line;
  Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {kSpeed, 200.0});
  const TrainStaticResult r = solve_train_static(train);
  ASSERT_TRUE(r.converged);
  const double W = train.car(0).weight();
  // docs/model.md §5 must-show: below 1e−6 of a car's weight.
  EXPECT_LE(r.max_connection_force, 1e-6 * W);
  EXPECT_LE(r.max_relative_residual, 1e-9);
  for (int k = 0; k < train.connections(); ++k) {
    const auto& L = train.connection_loads(k);
    EXPECT_LE(std::abs(L.coupler.force), 1e-6 * W);
    EXPECT_LE(std::abs(L.damper[0].force), 1e-6 * W);
    EXPECT_LE(std::abs(L.damper[1].force), 1e-6 * W);
    EXPECT_LE(L.diaphragm.force.norm(), 1e-6 * W);
    EXPECT_LE(L.diaphragm.moment.norm(), 1e-6 * W * 1.0);
  }
  // The single car's static wheel loads (same solver, no connections).
  ttest::Formation one(1);
  Car single(one.car, line, *one.contacts[0], {kSpeed, 200.0, 0});
  const auto s = vehicle::solve_static_equilibrium(single);
  for (int k = 0; k < train.cars(); ++k)
    for (int w = 0; w < 4; ++w)
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(r.cars[k].wheel_loads[w][j], s.wheel_loads[w][j], 1e-9 * s.wheel_loads[w][j]);
}

TEST(Train, StaticSolverSettlesAFormationWhoseConnectionsAreLoaded) {
  // The middle car's contact is linearised about a load 30 % above its P0, so at its own static
  // state it rides ≈ 17 µm higher than its neighbours and the diaphragms take ≈ 8 N: the cars'
  // own states are not the train's. The train's Newton (the connections in its residual and its
  // Jacobian) settles them: every body within the bound, the connections loaded, and the wheel
  // loads still carrying the train's weight (the connection loads are internal: they cancel).
  ttest::Formation f(3);
  auto cp = vehicle::vtest::conical_contact(f.car);
  cp.static_load *= 1.3;
  vehicle::LinearConicalContact stiff(cp);
  f.pointers[1] = &stiff;
  const line::Alignment line;
  Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {kSpeed, 200.0});
  const TrainStaticResult r = solve_train_static(train);
  ASSERT_TRUE(r.converged);
  EXPECT_GE(r.iterations, 1);  // the cars' own states were not the train's
  EXPECT_GT(r.max_connection_force, 1.0);
  for (const auto& b : r.bodies) EXPECT_LE(b.relative, 1e-9) << b.name;
  double sum = 0.0;
  for (const auto& car : r.cars)
    for (const auto& ws : car.wheel_loads) sum += ws[0] + ws[1];
  const double weight = 3.0 * f.car.total_mass() * f.car.gravity;
  // Seven bodies per car within 1e-9 of their weights: the sum within 1e-8 of the weight.
  EXPECT_REL_NEAR(sum, weight, kWheelLoadSum);
}

TEST(Train, CarLoopIsOrderIndependentBitForBit) {
  // The car loop is meant to run in parallel: once the connection buffers are filled, each car
  // reads only its own segment and its own external load. Evaluating the cars in reverse order
  // (as a thread schedule might) must give the same bits as the train's own loop.
  const ttest::SineDefect defect(100.0, 20.0, 0.004, 0.003);
  ttest::Formation f(4, &defect);
  const line::Alignment line({{line::SegmentKind::tangent, 50.0},
                               {line::SegmentKind::transition, 100.0},
                               {line::SegmentKind::circle, 500.0, 600.0, 0.1}});
  Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {kSpeed, 150.0});
  Eigen::VectorXd x(train.size()), v(train.size()), a(train.size()), b(train.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {  // a deterministic, non-trivial state
    x[i] = 1e-3 * std::sin(0.37 * static_cast<double>(i));
    v[i] = 1e-2 * std::cos(0.21 * static_cast<double>(i));
  }
  const double t = 0.05;
  train.accelerations(t, x, v, a);
  EXPECT_GT(std::abs(train.connection_loads(0).damper[0].force), 0.0);  // connections loaded
  train.update_connections(t, x, v);
  for (int k = train.cars() - 1; k >= 0; --k) {
    const Eigen::Index o = train.offset(k), n = train.car(k).size();
    train.car(k).accelerations(t, x.segment(o, n), v.segment(o, n), b.segment(o, n));
  }
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

// Runs the train for n steps and returns the state history (every `every` steps).
std::vector<Eigen::VectorXd> run(Train& train, const Eigen::VectorXd& x0, int n, int every) {
  integrator::ZhaiExplicit z(train.size(), kDt);
  z.initialize(train, 0.0, x0, Eigen::VectorXd::Zero(train.size()));
  std::vector<Eigen::VectorXd> out;
  for (int i = 1; i <= n; ++i) {
    z.step(train);
    if (i % every == 0) out.push_back(z.x());
  }
  return out;
}

TEST(Train, InertConnectionsReproduceTheSingleCarsCarByCar) {
  // A 10 mm / 20 m vertical and 5 mm lateral sine defect under a 3-car train with every
  // connection stiffness and damping zero: each car must move exactly as a lone car (VTM) at
  // its position. The connection loads are exact zeros, so the sums match bit for bit; the
  // assertion allows integration round-off (1e−12 of the response).
  const ttest::SineDefect defect(115.0, 20.0, 0.010, 0.005);
  ttest::Formation f(3, &defect);
  const line::Alignment line;
  Train train(f.cars(), line, f.pointers, ttest::inert_intercar(), {kSpeed, 100.0});
  const auto st = solve_train_static(train);
  const int n = 9000, every = 100;  // 0.9 s: the defect passes all three cars
  const auto hist = run(train, st.x, n, every);
  for (int k = 0; k < 3; ++k) {
    ttest::Formation lone(1, &defect);
    Car car(lone.car, line, *lone.contacts[0], {kSpeed, 100.0 - 25.0 * k, 4 * k});
    const auto s = vehicle::solve_static_equilibrium(car);
    integrator::ZhaiExplicit z(car.size(), kDt);
    z.initialize(car, 0.0, s.x, Eigen::VectorXd::Zero(car.size()));
    double peak = 0.0, err = 0.0;
    for (int i = 1; i <= n; ++i) {
      z.step(car);
      if (i % every) continue;
      const Eigen::VectorXd seg = hist[i / every - 1].segment(train.offset(k), car.size());
      peak = std::max(peak, z.x().cwiseAbs().maxCoeff());
      err = std::max(err, (seg - z.x()).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(peak, 1e-4) << "car " << k + 1 << " was excited";
    EXPECT_LE(err, 1e-12 * peak) << "car " << k + 1;
  }
}

TEST(Train, TwoIdenticalCarsMirrorALateralDefect) {
  // Mirror symmetry about the track's vertical centre plane: a lateral defect +A and −A give
  // lateral, roll and yaw responses of opposite sign and identical longitudinal, vertical and
  // pitch responses, for both cars (coupled), and the left damper of one run carries the right
  // damper's force of the other. A vertical defect on both rails is added so the symmetric
  // part is non-trivial. Tolerance: 1e−9 of the peak (sums in a different order).
  auto simulate = [](double lateral, std::vector<Eigen::VectorXd>& hist,
                     std::vector<std::array<double, 3>>& forces) {
    const ttest::SineDefect defect(115.0, 20.0, 0.005, lateral);
    ttest::Formation f(2, &defect);
    const line::Alignment line;
    Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {kSpeed, 100.0});
    const auto st = solve_train_static(train);
    integrator::ZhaiExplicit z(train.size(), kDt);
    z.initialize(train, 0.0, st.x, Eigen::VectorXd::Zero(train.size()));
    for (int i = 1; i <= 6000; ++i) {  // 0.6 s: the defect passes both cars
      z.step(train);
      if (i % 50) continue;
      hist.push_back(z.x());
      const auto& L = train.connection_loads(0);
      forces.push_back({L.coupler.force, L.damper[0].force, L.damper[1].force});
    }
  };
  std::vector<Eigen::VectorXd> hp, hm;
  std::vector<std::array<double, 3>> fp, fm;
  simulate(0.005, hp, fp);
  simulate(-0.005, hm, fm);
  ASSERT_EQ(hp.size(), hm.size());
  double peak_lat = 0.0, peak_sym = 0.0, err_lat = 0.0, err_sym = 0.0, peak_f = 0.0, err_f = 0.0;
  const Eigen::Index car_size = hp[0].size() / 2;
  for (std::size_t i = 0; i < hp.size(); ++i) {
    for (int k = 0; k < 2; ++k)
      for (int b = 0; b < Car::kBodies; ++b)
        for (int d = 0; d < 6; ++d) {
          const Eigen::Index j = k * car_size + Car::dof(b, d);
          const bool antisym = d == vehicle::kY || d == vehicle::kRoll || d == vehicle::kYaw;
          if (antisym) {
            peak_lat = std::max(peak_lat, std::abs(hp[i][j]));
            err_lat = std::max(err_lat, std::abs(hp[i][j] + hm[i][j]));
          } else {
            peak_sym = std::max(peak_sym, std::abs(hp[i][j]));
            err_sym = std::max(err_sym, std::abs(hp[i][j] - hm[i][j]));
          }
        }
    peak_f = std::max({peak_f, std::abs(fp[i][1]), std::abs(fp[i][2])});
    err_f = std::max({err_f, std::abs(fp[i][0] - fm[i][0]), std::abs(fp[i][1] - fm[i][2]),
                      std::abs(fp[i][2] - fm[i][1])});
  }
  EXPECT_GT(peak_lat, 1e-4);  // the lateral defect really moved the cars
  EXPECT_GT(peak_f, 1.0);     // and loaded the inter-car dampers
  EXPECT_LE(err_lat, 1e-9 * peak_lat);
  EXPECT_LE(err_sym, 1e-9 * peak_sym);
  EXPECT_LE(err_f, 1e-9 * peak_f);
}

}  // namespace train_test

// Energy balance of the inter-car connections over a run (docs/model.md §5): a 3-car train on
// rigid tangent track, released from a displaced middle car body. Per connection, the work its
// loads do on the car bodies W = ∫(P_front + P_rear) dt, the energy its dampers dissipate ∫D dt
// and the change of its stored elastic energy ΔE must satisfy W + ∫D + ΔE = 0; every damper's
// dissipation must be ≥ 0 at every step.
//
// Independent of the model's own power bookkeeping: the powers are formed here from the applied
// loads and the integrator's body velocities, D from the bilinear damper law times the stroke
// rate, and E from the closed forms of the spring laws (connection_energy_reference.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "model/integrator/zhai_explicit.hpp"
#include "model/system/train.hpp"
#include "model/parallel/thread_count.hpp"
#include "model/system/train_static.hpp"
#include "model/vehicle/car.hpp"
#include "suites/unit/coupling/connection_energy_reference.hpp"
#include "suites/unit/system/train_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::system;
using vehicle::Car;

struct Ledger {
  double work = 0.0, dissipated = 0.0, e0 = 0.0, e = 0.0, e_max = 0.0;
  double min_dissipation = std::numeric_limits<double>::infinity(), max_dissipation = 0.0;
  double p_last = 0.0, d_last = 0.0;
  double max_coupler_stroke = 0.0;  // m
};

struct Sample {
  double body_power = 0.0, dissipation = 0.0, energy = 0.0, coupler_stroke = 0.0;
  std::array<double, 2> damper{};
};

Sample sample(const Train& train, int k, const Eigen::VectorXd& v) {
  const auto& L = train.connection_loads(k);
  const auto& p = train.connection(k).parameters();
  auto body = [&](int car) { return train.offset(car) + Car::dof(Car::kCarBody, 0); };
  const Eigen::Index a = body(k), b = body(k + 1);
  Sample s;
  s.body_power = L.front.force.dot(v.segment<3>(a)) + L.front.moment.dot(v.segment<3>(a + 3)) +
                 L.rear.force.dot(v.segment<3>(b)) + L.rear.moment.dot(v.segment<3>(b + 3));
  for (int j = 0; j < 2; ++j) {
    const double rate = L.damper[j].rate;
    s.damper[j] = coupling::eref::damping_force(rate, p.damper) * rate;
    s.dissipation += s.damper[j];
  }
  s.energy = coupling::eref::elastic_energy(L, p);
  s.coupler_stroke = std::abs(L.coupler.elongation);
  return s;
}

struct RunResult {
  std::vector<Ledger> ledgers;
};

// Runs `seconds` at step dt and accumulates every connection's ledger (trapezoidal rule on the
// step samples: the integrator evaluates once per step at exactly the recorded state).
RunResult run(double dt, double seconds, std::vector<coupling::ConnectionEnergyLedger>* model) {
  ttest::Formation f(3);
  const line::Alignment line;
  Train train(f.cars(), line, f.pointers, ttest::crh380a_intercar(), {200.0 / 3.6, 100.0});
  const TrainStaticResult st = solve_train_static(train);
  EXPECT_TRUE(st.converged);
  // The middle car body displaced in all six directions: the coupler past its 1 mm slack, the
  // dampers and the diaphragm in every mode they have.
  Eigen::VectorXd x0 = st.x;
  const Eigen::Index o = train.offset(1) + Car::dof(Car::kCarBody, 0);
  const double offsets[6] = {0.004, 0.010, 0.005, 0.002, 0.001, 0.002};  // m, m, m, rad, rad, rad
  for (int i = 0; i < 6; ++i) x0[o + i] += offsets[i];
  integrator::ZhaiExplicit z(train.size(), dt);
  z.initialize(train, 0.0, x0, Eigen::VectorXd::Zero(train.size()));
  RunResult r;
  r.ledgers.resize(train.connections());
  for (int k = 0; k < train.connections(); ++k) {
    const Sample s = sample(train, k, z.v());
    Ledger& l = r.ledgers[k];
    l.e0 = l.e = l.e_max = s.energy;
    l.p_last = s.body_power;
    l.d_last = s.dissipation;
    l.min_dissipation = std::min(s.damper[0], s.damper[1]);
  }
  const long steps = std::lround(seconds / dt);
  for (long n = 1; n <= steps; ++n) {
    z.step(train);
    for (int k = 0; k < train.connections(); ++k) {
      const Sample s = sample(train, k, z.v());
      Ledger& l = r.ledgers[k];
      l.work += 0.5 * dt * (l.p_last + s.body_power);
      l.dissipated += 0.5 * dt * (l.d_last + s.dissipation);
      l.max_coupler_stroke = std::max(l.max_coupler_stroke, s.coupler_stroke);
      l.p_last = s.body_power;
      l.d_last = s.dissipation;
      l.e = s.energy;
      l.e_max = std::max(l.e_max, s.energy);
      l.min_dissipation = std::min({l.min_dissipation, s.damper[0], s.damper[1]});
      l.max_dissipation = std::max({l.max_dissipation, s.damper[0], s.damper[1]});
    }
  }
  if (model)
    for (int k = 0; k < train.connections(); ++k) model->push_back(train.connection_energy(k));
  return r;
}

// The residual W + ∫D + ΔE is the discretisation error of the run, not of the model: the
// instantaneous powers balance to round-off (suites/unit/coupling/connection_power_test.cpp), and
// the explicit Zhai scheme's x_n and v_n are each second-order accurate, as is the trapezoidal
// rule on its samples, so the residual falls as Δt². Measured on this case (relative to
// ∫D + max E): 7.0e−6 at Δt = 1e−4 s, 1.77e−6 at 5e−5 s, 4.4e−7 at 2.5e−5 s (ratio 4.0 per
// halving); a higher-order quadrature of the power cannot beat the scheme's own O(Δt²). So the
// 1e−6 balance is asserted at Δt = 2.5e−5 s, and the Δt² convergence (a defect would leave a
// residual that does not shrink) between 5e−5 and 2.5e−5 s.
constexpr double kFineDt = 2.5e-5;     // s
constexpr double kSeconds = 1.5;       // s: several periods of the car bodies' 1–2 Hz modes
constexpr double kBalance = 1e-6;      // relative to ∫D + max E, the bound
constexpr double kRoundOff = 1e-12;    // relative round-off allowed on a dissipation ≥ 0
constexpr double kSameQuadrature = 1e-9;  // the model's ledger: same samples, other arithmetic

double relative_residual(const Ledger& l) {
  return std::abs(l.work + l.dissipated + l.e - l.e0) / (l.dissipated + l.e_max);
}

TEST(ConnectionEnergy, WorkOnTheCarsBalancesDissipationAndStoredEnergyOnTangentTrack) {
  // One thread: the result does not depend on it (Train's evaluation order), and a 3-car
  // train's parallel loops only spin-wait on a loaded machine.
  parallel::set_thread_count(1);
  std::vector<coupling::ConnectionEnergyLedger> model;
  const RunResult fine = run(kFineDt, kSeconds, &model);
  const RunResult coarse = run(2.0 * kFineDt, kSeconds, nullptr);
  const auto p = ttest::crh380a_intercar();
  ASSERT_EQ(fine.ledgers.size(), 2u);
  for (std::size_t k = 0; k < fine.ledgers.size(); ++k) {
    const Ledger& l = fine.ledgers[k];
    const double residual = l.work + l.dissipated + l.e - l.e0;
    std::printf("connection %zu: W = %.6e J, ∫D = %.6e J, ΔE = %.6e J, max E = %.6e J, "
                "residual = %.3e J (%.3e relative; %.3e at 2Δt), min D = %.3e W, max D = %.3e W, "
                "max coupler stroke %.3e m\n",
                k + 1, l.work, l.dissipated, l.e - l.e0, l.e_max, residual, relative_residual(l),
                relative_residual(coarse.ledgers[k]), l.min_dissipation, l.max_dissipation,
                l.max_coupler_stroke);
    // The run exercises the connection: the coupler leaves its slack, the dampers work.
    EXPECT_GT(l.max_coupler_stroke, p.coupler.slack);
    EXPECT_GT(l.dissipated, 1.0);  // J
    EXPECT_LE(relative_residual(l), kBalance) << "connection " << k + 1;
    const double order = relative_residual(coarse.ledgers[k]) / relative_residual(l);
    EXPECT_GT(order, 3.5) << "connection " << k + 1;  // Δt²: 4 per halving
    EXPECT_LT(order, 4.5) << "connection " << k + 1;
    EXPECT_GE(l.min_dissipation, -kRoundOff * l.max_dissipation) << "connection " << k + 1;
    // The run diagnostic (Train's ledger) integrates the same samples.
    const auto& m = model[k];
    const double scale = l.dissipated + l.e_max;
    EXPECT_NEAR(m.work_on_cars(), l.work, kSameQuadrature * scale);
    EXPECT_NEAR(m.dissipated(), l.dissipated, kSameQuadrature * scale);
    EXPECT_NEAR(m.stored_change(), l.e - l.e0, kSameQuadrature * scale);
    EXPECT_EQ(m.work_on_frame(), 0.0);  // tangent track
    EXPECT_NEAR(m.residual(), residual, kSameQuadrature * scale);
    EXPECT_GE(std::min(m.min_damper_dissipation(0), m.min_damper_dissipation(1)), 0.0);
  }
}

}  // namespace

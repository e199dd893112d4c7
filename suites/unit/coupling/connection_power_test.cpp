// Instantaneous energy balance of one inter-car connection (docs/model.md §5): the power of the
// loads it applies to the two car bodies against the rate of its elastic energy and the
// dissipation of its dampers. The reference is independent of the model's power bookkeeping: the
// closed-form elastic energies of the element laws (connection_energy_reference.hpp), differentiated
// by a central difference along a straight-line motion of both bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "model/coupling/connection_energy.hpp"
#include "model/coupling/intercar_connection.hpp"
#include "suites/unit/coupling/connection_energy_reference.hpp"
#include "suites/unit/system/train_fixture.hpp"

namespace {

using namespace ttdyn;
using namespace ttdyn::coupling;
using Vec3 = Eigen::Vector3d;

constexpr double kH = 1.52;  // crh380a car-body CG height above rail, m

double elastic_energy_ref(const ConnectionLoads& L, const InterCarParameters& p) {
  return eref::elastic_energy(L, p);
}

// Both bodies moved along straight lines in state space: u(t) = u + t·u̇, θ(t) = θ + t·θ̇.
CarBodyMotion advanced(CarBodyMotion m, double t) {
  m.u += t * m.du;
  m.theta += t * m.dtheta;
  return m;
}

// Body power of the applied loads (force·u̇ + moment·θ̇ in each body's frame), from the loads.
double body_power(const ConnectionLoads& L, const CarBodyMotion& a, const CarBodyMotion& b) {
  return L.front.force.dot(a.du) + L.front.moment.dot(a.dtheta) + L.rear.force.dot(b.du) +
         L.rear.moment.dot(b.dtheta);
}

// Random motions sized to reach the coupler's second stage and the dampers' end stops: up to
// 60 mm of relative translation (the stops sit at 80 mm of stroke, the coupler's stage change at
// 40 mm) and 5 mrad of rotation (12.25 m arms: ±60 mm at the body ends).
void random_motion(std::mt19937& rng, CarBodyMotion& m) {
  std::uniform_real_distribution<double> u(-0.06, 0.06), th(-0.005, 0.005), du(-0.3, 0.3),
      dth(-0.03, 0.03);
  for (int i = 0; i < 3; ++i) {
    m.u[i] = u(rng);
    m.theta[i] = th(rng);
    m.du[i] = du(rng);
    m.dtheta[i] = dth(rng);
  }
}

// Energy rate by central difference of the closed-form energy along the motion (4th order:
// Richardson on h and h/2). With E ~ 1e5 J, curvature over the step ≈ E·(v/L)²… the truncation
// at h = 1e-4 s is ~1e-12 relative; the round-off ~1e-16·E/h ≈ 1e-7 W against rates of ~1e4 W.
double energy_rate_by_difference(const InterCarConnection& c, const ConnectionFrame& fr,
                                 const CarBodyMotion& a, const CarBodyMotion& b) {
  auto E = [&](double t) {
    ConnectionLoads L;
    c.evaluate(fr, advanced(a, t), advanced(b, t), L);
    return elastic_energy_ref(L, c.parameters());
  };
  const double h = 1e-4;
  const double d1 = (E(h) - E(-h)) / (2 * h), d2 = (E(h / 2) - E(-h / 2)) / h;
  return (4.0 * d2 - d1) / 3.0;
}

// With the dampers' damping off, the connection is a pure spring system: the power of the loads
// it applies to the bodies must be minus the rate of its closed-form elastic energy (tangent
// track: the frames do not move). A wrong arm, sign or frame in any load breaks this at the
// order of the faulty term; the moments taken about the CGs with the rotated arm ρ + θ×ρ did (a
// second-order, non-conservative couple (θ×ρ)×f against the kinematics u + θ×ρ the elements use).
TEST(ConnectionPower, AppliedLoadsAreTheGradientOfTheClosedFormElasticEnergyOnTangentTrack) {
  auto p = system::ttest::crh380a_intercar();
  p.damper.damping_low = p.damper.damping_high = 0.0;
  const InterCarConnection c(p, kH, kH + 0.1);  // unequal CG heights: the rear arms differ
  const line::Alignment line;
  const auto fr = connection_frame(line, 100.0, 75.0);
  std::mt19937 rng(16);
  // Relative tolerance: the difference quotient's error (see above) over rates ≥ 1e2 W.
  constexpr double kRateTolerance = 1e-7;
  int loaded_stops = 0, second_stage = 0;
  for (int trial = 0; trial < 200; ++trial) {
    CarBodyMotion a, b;
    random_motion(rng, a);
    random_motion(rng, b);
    ConnectionLoads L;
    c.evaluate(fr, a, b, L);
    const double rate = energy_rate_by_difference(c, fr, a, b);
    const double scale = std::abs(L.front.force.dot(a.du)) + std::abs(L.front.moment.dot(a.dtheta)) +
                         std::abs(L.rear.force.dot(b.du)) + std::abs(L.rear.moment.dot(b.dtheta)) +
                         std::abs(rate);
    EXPECT_NEAR(body_power(L, a, b), -rate, kRateTolerance * scale) << "trial " << trial;
    // The model's own bookkeeping: its stored rate and energy against the same references.
    EXPECT_NEAR(L.power.stored_rate, rate, kRateTolerance * scale) << "trial " << trial;
    EXPECT_NEAR(L.power.stored_energy, elastic_energy_ref(L, p), 1e-12 * elastic_energy_ref(L, p));
    loaded_stops += std::abs(L.damper[0].elongation) > p.damper.stop_clearance;
    second_stage += std::abs(L.coupler.elongation) > p.coupler.stage_change;
  }
  EXPECT_GT(loaded_stops, 5);  // the draws do exercise every spring piece
  EXPECT_GT(second_stage, 5);
}

// With the dampers on: the balance closes to round-off at every evaluation and each damper
// dissipates F_damp(ΔV)·ΔV ≥ 0, the bilinear law's force (written out here) times its rate.
TEST(ConnectionPower, BalanceClosesAndDampersDissipateAtEveryEvaluation) {
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  const line::Alignment line;
  const auto fr = connection_frame(line, 100.0, 75.0);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    CarBodyMotion a, b;
    random_motion(rng, a);
    random_motion(rng, b);
    ConnectionLoads L;
    c.evaluate(fr, a, b, L);
    const ConnectionPower& w = L.power;
    const double scale = std::abs(w.front) + std::abs(w.rear) + std::abs(w.stored_rate) + w.dissipation();
    EXPECT_NEAR(w.residual(), 0.0, 1e-12 * scale) << "trial " << trial;  // round-off of ~30 terms
    EXPECT_EQ(w.frame, 0.0);  // tangent track: the frames do not move relative to each other
    for (int j = 0; j < 2; ++j) {
      const double v = L.damper[j].rate, f = eref::damping_force(v, p.damper);
      EXPECT_NEAR(w.damper_dissipation[j], f * v, 1e-12 * std::abs(f * v));
      EXPECT_GE(w.damper_dissipation[j], 0.0);
    }
  }
}

// On a curve transition the frames move: the elements' rates include that motion, the bodies'
// powers do not, and the difference is the frames' share; the balance still closes to round-off.
TEST(ConnectionPower, OnATransitionTheFramesShareClosesTheBalance) {
  const auto p = system::ttest::crh380a_intercar();
  const InterCarConnection c(p, kH, kH);
  const line::Alignment line({{line::SegmentKind::tangent, 500.0},
                               {line::SegmentKind::transition, 1000.0},
                               {line::SegmentKind::circle, 2000.0, 600.0, 0.1}});
  const double speed = 300.0 / 3.6;
  const double sf = 1000.0, sr = 975.0;
  const auto pose = vehicle::track_frame_pose(line, sf, line.at(sf), sr, line.at(sr));
  const auto fr = connection_frame(pose, sf, sr, speed, {}, {});
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    CarBodyMotion a, b;
    random_motion(rng, a);
    random_motion(rng, b);
    ConnectionLoads L;
    c.evaluate(fr, a, b, L);
    const ConnectionPower& w = L.power;
    const double scale = std::abs(w.front) + std::abs(w.rear) + std::abs(w.frame) +
                         std::abs(w.stored_rate) + w.dissipation();
    EXPECT_NEAR(w.residual(), 0.0, 1e-12 * scale) << "trial " << trial;
    EXPECT_GT(std::abs(w.frame), 0.0);  // the transition does move the frames
    EXPECT_GE(w.damper_dissipation[0], 0.0);
    EXPECT_GE(w.damper_dissipation[1], 0.0);
  }
}

}  // namespace

namespace {

using namespace ttdyn::coupling;

// The run ledger's trapezoidal rule and sampling rule, on prescribed powers whose integrals are
// closed forms: P_cars = 2t, D = 3 (per damper 1.5), E = 5 − t², P_frame = −1 → over [0, 1]:
// W_cars = 1, ∫D = 3, ΔE = −1, W_frame = −1 (trapezoidal rule exact for linear integrands), so
// the balance W_cars + W_frame + ∫D + ΔE = 1 − 1 + 3 − 1 = 2 (these powers are not a balanced
// connection: the ledger only integrates).
ConnectionLoads prescribed(double t) {
  ConnectionLoads L;
  L.power.front = 1.5 * t;
  L.power.rear = 0.5 * t;
  L.power.frame = -1.0;
  L.power.damper_dissipation = {1.5, 1.5};
  L.power.stored_energy = 5.0 - t * t;
  L.power.diaphragm_energy = 2.0;
  L.damper[0].rate = 0.3;
  L.damper[1].rate = -0.4;
  return L;
}

TEST(ConnectionEnergyLedger, IntegratesTheSamplesAndRestartsOnAnEarlierTime) {
  ConnectionEnergyLedger e;
  ConnectionLoads junk = prescribed(0.0);
  junk.power.front = 1e9;  // a static solve's evaluation at the start time: replaced
  junk.power.stored_energy = 1e9;
  e.sample(0.0, junk);
  for (int n = 0; n <= 10; ++n) e.sample(0.1 * n, prescribed(0.1 * n));
  constexpr double kTol = 1e-12;  // round-off of 10 trapezoids
  EXPECT_NEAR(e.work_on_cars(), 1.0, kTol);
  EXPECT_NEAR(e.dissipated(), 3.0, kTol);
  EXPECT_NEAR(e.stored_change(), -1.0, kTol);
  EXPECT_NEAR(e.work_on_frame(), -1.0, kTol);
  EXPECT_NEAR(e.residual(), 2.0, kTol);
  EXPECT_NEAR(e.max_stored_energy(), 5.0, kTol);
  EXPECT_NEAR(e.rms_damper_stroke_rate(0), 0.3, kTol);
  EXPECT_NEAR(e.rms_damper_stroke_rate(1), 0.4, kTol);
  EXPECT_NEAR(e.mean_dissipated_power(), 3.0, kTol);
  EXPECT_NEAR(e.mean_diaphragm_energy(), 2.0, kTol);
  EXPECT_EQ(e.min_damper_dissipation(0), 1.5);
  EXPECT_EQ(e.steps(), 10);
  e.sample(0.0, prescribed(0.0));  // an earlier time: a new run
  EXPECT_EQ(e.steps(), 0);
  EXPECT_EQ(e.work_on_cars(), 0.0);
  EXPECT_EQ(e.stored_change(), 0.0);
}

}  // namespace

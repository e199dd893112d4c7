// Zhai explicit integrator (docs/model.md §8, §10.10): order, energy, stability limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/integrator/stability.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/vehicle/linearization.hpp"

namespace {

using ttdyn::integrator::ZhaiExplicit;

struct Oscillator {
  double omega, zeta;
  void accelerations(double, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                     Eigen::VectorXd& a) const {
    a[0] = -omega * omega * x[0] - 2.0 * zeta * omega * v[0];
  }
};

// Exact free response of the damped oscillator from x(0) = 1, v(0) = 0.
double exact(double omega, double zeta, double t) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  return std::exp(-zeta * omega * t) * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t));
}

double error_at_end(double dt) {
  Oscillator sys{2.0 * M_PI, 0.05};
  ZhaiExplicit integ(1, dt);
  integ.initialize(sys, 0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  const long n = std::lround(1.0 / dt);
  for (long i = 0; i < n; ++i) integ.step(sys);
  return std::abs(integ.x()[0] - exact(sys.omega, sys.zeta, integ.time()));
}

TEST(ZhaiExplicit, SecondOrderOnDampedOscillator) {
  const double e1 = error_at_end(2e-3), e2 = error_at_end(1e-3), e3 = error_at_end(5e-4);
  // Second order: halving dt divides the error by 4 (3.6–4.4 allows the O(dt^3) remainder).
  EXPECT_NEAR(e1 / e2, 4.0, 0.4) << "errors " << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 4.0, 0.4) << "errors " << e2 << " " << e3;
  EXPECT_LT(e3, 1e-4);
}

TEST(ZhaiExplicit, NoEnergyDriftOnUndampedOscillator) {
  Oscillator sys{1.0, 0.0};
  const double dt = 0.05;  // omega*dt = 0.05
  ZhaiExplicit integ(1, dt);
  integ.initialize(sys, 0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
  auto energy = [&] { return 0.5 * (integ.v()[0] * integ.v()[0] + integ.x()[0] * integ.x()[0]); };
  double max_dev_early = 0.0, max_dev_late = 0.0;
  const long n = 200000;  // ~1600 periods
  for (long i = 1; i <= n; ++i) {
    integ.step(sys);
    const double dev = std::abs(energy() - 0.5);
    if (i <= 2000) max_dev_early = std::max(max_dev_early, dev);
    if (i > n - 2000) max_dev_late = std::max(max_dev_late, dev);
  }
  // Bounded oscillation of O((omega dt)^2) and no secular growth or decay.
  EXPECT_LT(max_dev_early, 0.5 * 0.05 * 0.05);
  EXPECT_LT(max_dev_late, 1.05 * max_dev_early + 1e-12)
      << "energy drift: early " << max_dev_early << ", late " << max_dev_late;
}

TEST(ZhaiStability, LimitIsTwoUndampedAndLowerWithDamping) {
  using namespace ttdyn::integrator;
  EXPECT_NEAR(stability_limit_omega_dt(0.0), 2.0, 1e-6);
  const double l2 = stability_limit_omega_dt(0.02);
  EXPECT_LT(l2, 2.0);
  EXPECT_NEAR(l2, 1.92, 0.02);  // docs/model.md §8: 1.92 with 2 % damping
  EXPECT_LT(stability_limit_omega_dt(0.1), l2);
}

// The matrix form (vehicle::time_step_estimate, which bounds the linearised car and the contact on
// the rail point) against the scalar oscillator's limit and against the closed form of a pure
// damper: with a = −r·v the velocity recursion v_{n+1} = (1 − (1+φ)rΔt)·v_n + φ·rΔt·v_{n−1} has
// the root z = −1 at rΔt = 2/(1+2φ).
TEST(ZhaiStability, MatrixLimitMatchesTheScalarOscillatorAndThePureDamper) {
  using namespace ttdyn::integrator;
  // ẍ = −K̂·x − Ĉ·ẋ is the linearisation Jx = −K̂, Jv = −Ĉ.
  auto limit = [](const Eigen::MatrixXd& K, const Eigen::MatrixXd& C, ZhaiParameters p = {}) {
    return ttdyn::vehicle::time_step_estimate(-K, -C, p).dt_limit;
  };
  const double omega = 3.0e4;  // rad/s
  for (double zeta : {0.0, 0.02, 0.5, 0.99, 3.0}) {
    const Eigen::MatrixXd K = Eigen::MatrixXd::Constant(1, 1, omega * omega);
    const Eigen::MatrixXd C = Eigen::MatrixXd::Constant(1, 1, 2.0 * zeta * omega);
    const double scalar = stability_limit_omega_dt(zeta) / omega;
    // Both bisections stop at ~1e-15 relative; the matrix form's tolerance 1e-6 on the spectral
    // radius moves the limit by less than 1e-5 (the radius rises steeply at the boundary).
    EXPECT_NEAR(limit(K, C), scalar, 1e-5 * scalar) << "zeta " << zeta;
  }
  for (double phi : {0.5, 0.25}) {
    const double r = 6.8e4;  // 1/s: creep damping over a rail-head point mass, c/m
    const Eigen::MatrixXd C = Eigen::MatrixXd::Constant(1, 1, r);
    const double closed = 2.0 / ((1.0 + 2.0 * phi) * r);
    EXPECT_NEAR(limit(Eigen::MatrixXd::Zero(1, 1), C, {0.5, phi}), closed, 1e-5 * closed);
  }
  // Two uncoupled rows: the smaller of the two limits.
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 2), C = Eigen::MatrixXd::Zero(2, 2);
  K(0, 0) = omega * omega;
  C(1, 1) = 1.0e5;
  const double expect = std::min(2.0 / omega, 1.0 / 1.0e5);
  EXPECT_NEAR(limit(K, C), expect, 1e-5 * expect);
  EXPECT_TRUE(std::isinf(limit(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 2))));
}

TEST(ZhaiStability, SimulationGrowsJustBeyondTheLimitAndNotBelow) {
  for (double omega_dt : {1.95, 2.05}) {
    Oscillator sys{1.0, 0.0};
    ZhaiExplicit integ(1, omega_dt);
    integ.initialize(sys, 0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
    for (int i = 0; i < 2000; ++i) integ.step(sys);
    if (omega_dt < 2.0) EXPECT_LT(std::abs(integ.x()[0]), 100.0);
    else EXPECT_FALSE(std::abs(integ.x()[0]) < 1e6);  // grows (or overflows to inf/nan)
  }
}

TEST(ZhaiStability, UnstableTimeStepIsRefusedWithTheLimitInTheMessage) {
  using ttdyn::integrator::require_stable_time_step;
  EXPECT_NO_THROW(require_stable_time_step(1.4e-5, 1.0e5, 0.0, "test mode"));
  try {
    require_stable_time_step(1e-4, 1.0e5, 0.0, "rail vertical shear branch k=1");
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rail vertical shear branch k=1"), std::string::npos) << m;
    EXPECT_NE(m.find("use dt <= 2e-05"), std::string::npos) << m;
  }
}

TEST(ZhaiExplicit, RejectsNonPositiveTimeStep) {
  EXPECT_THROW(ZhaiExplicit(1, 0.0), std::invalid_argument);
  EXPECT_THROW(ZhaiExplicit(1, -1e-5), std::invalid_argument);
}

}  // namespace

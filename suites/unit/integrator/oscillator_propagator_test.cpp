// Exact propagation of linear oscillators over a step (docs/model.md §8, the modal-exact scheme):
// against the closed-form responses to a step and a ramp load, undamped and damped, for Δt far
// beyond the explicit method's limit ω·Δt = 2.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "model/integrator/exact_linear_modes.hpp"
#include "model/integrator/oscillator_propagator.hpp"
#include "model/integrator/zhai_explicit.hpp"
#include "model/track/rail_modal.hpp"
#include "suites/support/rel_near.hpp"

namespace {

using ttdyn::integrator::OscillatorStep;
using ttdyn::integrator::scalar_oscillator_step;
using ttdyn::integrator::undamped_pair_step;

// Round-off of a few hundred steps of a transition whose entries are O(1) (relative to the
// static deflection F/k): each step rounds ~10 products, and the undamped error does not decay.
constexpr double kRoundOff = 1e-12;
// The closed-form reference itself: cos(ω·t) of an argument ω·t carries a rounding of ~eps·ω·t.
double reference_round_off(double omega_t) { return 4.0 * 2.2e-16 * omega_t; }
constexpr int kSteps = 200;

struct State {
  double x = 0.0, v = 0.0;
};

State advance(const OscillatorStep& s, State z, double f0, double r) {
  return {s.xx * z.x + s.xv * z.v + s.xf * f0 + s.xr * r,
          s.vx * z.x + s.vv * z.v + s.vf * f0 + s.vr * r};
}

// x'' + 2ζω x' + ω² x = F from rest: the step response in closed form (any ζ ≥ 0).
double step_response(double omega, double zeta, double F, double t) {
  const double k = omega * omega, st = F / k;
  if (zeta < 1.0) {
    const double wd = omega * std::sqrt(1.0 - zeta * zeta);
    return st * (1.0 - std::exp(-zeta * omega * t) *
                           (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t)));
  }
  if (zeta == 1.0) return st * (1.0 - std::exp(-omega * t) * (1.0 + omega * t));
  const double s = omega * std::sqrt(zeta * zeta - 1.0);
  const double r1 = -zeta * omega + s, r2 = -zeta * omega - s;
  return st * (1.0 - (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1));
}

void expect_step_response(double omega, double zeta, double dt) {
  const double F = 3.0e4;
  const OscillatorStep s = scalar_oscillator_step(omega * omega, 2.0 * zeta * omega, dt);
  State z;
  for (int n = 1; n <= kSteps; ++n) {
    z = advance(s, z, F, 0.0);
    const double exact = step_response(omega, zeta, F, n * dt);
    ASSERT_NEAR(z.x, exact, (kRoundOff + reference_round_off(omega * n * dt)) * F / (omega * omega))
        << "omega*dt = " << omega * dt << ", zeta = " << zeta << ", step " << n;
  }
}

TEST(OscillatorPropagator, UndampedStepLoadIsExactAtAnyOmegaDt) {
  // x(t) = F/k·(1 − cos ωt): below the series bound, at the explicit limit and far beyond it.
  const double omega = 2.0 * M_PI * 50.0;
  for (double wdt : {1e-3, 0.3, 1.0, 2.0, 7.0, 150.0}) expect_step_response(omega, 0.0, wdt / omega);
}

TEST(OscillatorPropagator, DampedStepLoadIsExact) {
  for (double zeta : {0.02, 0.5, 1.0, 3.0})
    for (double wdt : {0.05, 0.9, 4.0}) expect_step_response(800.0, zeta, wdt / 800.0);
}

TEST(OscillatorPropagator, LinearLoadIsExact) {
  // f(t) = ρ·t from rest: x(t) = (ρ/k)·(t − sin(ωt)/ω), each step carrying f_n = ρ·t_n and the
  // increment r = ρ·Δt.
  const double omega = 1.3e3, rho = 2.0e6;
  for (double wdt : {0.2, 3.0, 40.0}) {
    const double dt = wdt / omega;
    const OscillatorStep s = scalar_oscillator_step(omega * omega, 0.0, dt);
    State z;
    for (int n = 1; n <= kSteps; ++n) {
      z = advance(s, z, rho * (n - 1) * dt, rho * dt);
      const double t = n * dt;
      const double exact = rho / (omega * omega) * (t - std::sin(omega * t) / omega);
      ASSERT_NEAR(z.x, exact, (kRoundOff + reference_round_off(omega * t)) * rho * t / (omega * omega))
          << "omega*dt = " << wdt;
    }
  }
}

TEST(OscillatorPropagator, RejectsANonPositiveStiffness) {
  EXPECT_THROW(scalar_oscillator_step(0.0, 1.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(scalar_oscillator_step(1.0, -1.0, 1e-4), std::invalid_argument);
  EXPECT_THROW(undamped_pair_step(1.0, 1.0, 2.0, 1e-4), std::invalid_argument);
}

// The rail's pair (q, w) of mode k loaded on q by a step F: modal superposition over the two
// branches of Eigen's eigen-solution, q(t) = Σ_i e_iq²·F/λ_i·(1 − cos ω_i t).
void expect_pair_step_response(const ttdyn::track::TimoshenkoModalFamily& fam, int k, double dt) {
  const double a = fam.a(k), b = fam.b(k), c = fam.c(k);
  Eigen::Matrix2d K;
  K << a, -c, -c, b;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(K);
  const auto p = undamped_pair_step(a, b, c, dt);
  const double F = 1.0;
  double q = 0.0, w = 0.0, qd = 0.0, wd = 0.0;
  const double q_static = (K.inverse())(0, 0) * F;
  for (int n = 1; n <= kSteps; ++n) {
    const double q1 = p.xx[0] * q + p.xx[1] * w + p.xv[0] * qd + p.xv[1] * wd + p.xf[0] * F;
    const double w1 = p.xx[2] * q + p.xx[3] * w + p.xv[2] * qd + p.xv[3] * wd + p.xf[1] * F;
    const double qd1 = p.vx[0] * q + p.vx[1] * w + p.vv[0] * qd + p.vv[1] * wd + p.vf[0] * F;
    const double wd1 = p.vx[2] * q + p.vx[3] * w + p.vv[2] * qd + p.vv[3] * wd + p.vf[1] * F;
    q = q1, w = w1, qd = qd1, wd = wd1;
    double exact = 0.0;
    for (int i = 0; i < 2; ++i) {
      const double lam = es.eigenvalues()[i], e = es.eigenvectors()(0, i);
      exact += e * e * F / lam * (1.0 - std::cos(std::sqrt(lam) * n * dt));
    }
    // Eigen's eigenvalues carry a relative error of ~eps·λ_high, i.e. ~eps·λ_high/λ_low on the
    // bending root of k = 1 (the compensated determinant here does better): tolerance from that.
    const double ref_err = 1e-15 * es.eigenvalues()[1] / es.eigenvalues()[0];
    const double phase_err = reference_round_off(std::sqrt(es.eigenvalues()[1]) * n * dt);
    ASSERT_NEAR(q, exact, (kRoundOff + ref_err + phase_err) * std::abs(q_static))
        << "k = " << k << ", step " << n;
  }
}

TEST(OscillatorPropagator, RailPairStepLoadIsExactBeyondTheShearLimit) {
  // CHN60 lateral bending on the paper's 420 m / 1000 modes (docs/model.md §6): the shear branch of
  // k = 1000 is at 14 kHz (ω·Δt = 1.23 at the paper's 1.4e-5 s); Δt = 1e-4 s puts it at ω·Δt ≈ 9.
  const ttdyn::track::TimoshenkoModalFamily lat(2.059e11, 7.9e10, 7830.0, 7.745e-3, 5.24e-6, 0.4057,
                                               420.0, 1000);
  for (int k : {1, 30, 1000}) {
    ASSERT_GT(lat.omega_shear(k) * 1e-4, 2.0);
    expect_pair_step_response(lat, k, 1e-4);
  }
}

// The integrator with every coordinate exact: Zhai's update is overridden, so the undamped
// oscillator under a constant load follows F/k·(1 − cos ωt) at ω·Δt = 10.
struct LoadedOscillator {
  double k, F;
  void accelerations(double, const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& a) const {
    a[0] = F - k * x[0];
  }
};

TEST(OscillatorPropagator, ZhaiWithExactModesIsExactFarBeyondItsLimit) {
  const double omega = 500.0, dt = 10.0 / omega;
  LoadedOscillator sys{omega * omega, 7.0};
  ttdyn::integrator::ZhaiExplicit integ(1, dt);
  ttdyn::integrator::ExactLinearModes exact(dt);
  exact.add_scalar(0, sys.k);
  integ.set_exact_modes(&exact);
  integ.initialize(sys, 0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  for (int n = 1; n <= kSteps; ++n) {
    integ.step(sys);
    const double expected = sys.F / sys.k * (1.0 - std::cos(omega * integ.time()));
    ASSERT_NEAR(integ.x()[0], expected,
                (kRoundOff + reference_round_off(omega * integ.time())) * sys.F / sys.k)
        << "step " << n;
  }
}

TEST(OscillatorPropagator, LinearExtrapolationIsSecondOrderInTheCoupling) {
  // Two unit masses, the first exact on its spring k1, coupled to the second (explicit) by a soft
  // spring kc; the first's coupling load is taken from the step. Halving Δt must cut the error of
  // the first mass by ≈ 4 (second order), measured against a run at Δt/64.
  struct Two {
    double k1, kc, k2;
    void accelerations(double, const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& a) const {
      a[0] = -k1 * x[0] - kc * (x[0] - x[1]);
      a[1] = -k2 * x[1] - kc * (x[1] - x[0]);
    }
  };
  const Two sys{4.0e6, 1.0e4, 1.0e4};
  auto run = [&](double dt) {
    ttdyn::integrator::ZhaiExplicit integ(2, dt);
    ttdyn::integrator::ExactLinearModes exact(dt);
    exact.add_scalar(0, sys.k1);
    integ.set_exact_modes(&exact);
    Eigen::VectorXd x0(2);
    x0 << 0.0, 1e-3;
    integ.initialize(sys, 0.0, x0, Eigen::VectorXd::Zero(2));
    const long n = std::lround(0.2 / dt);
    for (long i = 0; i < n; ++i) integ.step(sys);
    return integ.x()[0];
  };
  // In the asymptotic range: ω_1·Δt = 0.2 and 0.1 (the coupling load varies at ω_1 too).
  const double ref = run(1e-4 / 64.0);
  const double e1 = std::abs(run(1e-4) - ref), e2 = std::abs(run(0.5e-4) - ref);
  // Order 2 gives a ratio of 4; between 3 and 5 leaves room for the higher-order terms.
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 5.0);
}

}  // namespace

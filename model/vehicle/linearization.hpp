#pragma once
// Linearisation of a second-order System (model/integrator/zhai_explicit.hpp concept) about a
// state by central differences, and from it the time-step limit of Zhai's method (docs/model.md §8): the
// exact spectral radius of one Zhai step applied to the linearised system, so stiffness, damping
// (creep, Maxwell relaxation) and their coupling all count — no per-element guesswork.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "model/integrator/zhai_explicit.hpp"

namespace ttdyn::vehicle {

// Jx = ∂a/∂x, Jv = ∂a/∂v at (t, x, v). Steps hx (m, rad) and hv (m/s, rad/s). Allocates.
template <class System>
void linearize(System& sys, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
               Eigen::MatrixXd& Jx, Eigen::MatrixXd& Jv, double hx = 1e-7, double hv = 1e-6) {
  const Eigen::Index n = x.size();
  Jx.resize(n, n);
  Jv.resize(n, n);
  Eigen::VectorXd xp = x, vp = v, ap(n), am(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    xp[j] = x[j] + hx;
    sys.accelerations(t, xp, v, ap);
    xp[j] = x[j] - hx;
    sys.accelerations(t, xp, v, am);
    xp[j] = x[j];
    Jx.col(j) = (ap - am) / (2.0 * hx);
    vp[j] = v[j] + hv;
    sys.accelerations(t, x, vp, ap);
    vp[j] = v[j] - hv;
    sys.accelerations(t, x, vp, am);
    vp[j] = v[j];
    Jv.col(j) = (ap - am) / (2.0 * hv);
  }
}

struct TimeStepEstimate {
  double omega_max = 0.0;  // largest |λ| of the linearised first-order system, rad/s
  double zeta = 0.0;       // −Re λ/|λ| of that pole
  double dt_limit = 0.0;   // largest Δt whose Zhai step amplifies no mode beyond e^{Re λ·Δt}
  // The fastest-growing pole of the linearisation (a physically unstable system has growth > 0
  // beyond the finite-difference round-off, ≈ 1e−5 1/s): its rate, its |Im λ| and the state
  // entry with the largest displacement in its mode shape (−1 when nothing grows).
  double growth = 0.0;        // max Re λ, 1/s
  double growth_omega = 0.0;  // rad/s
  Eigen::Index growing_dof = -1;
};

// Growth rate above which a linearisation counts as physically unstable: far above the ≈ 1e−5 1/s
// of the central-difference round-off, and an e-folding time of 100 s, longer than any case runs.
inline constexpr double kUnstableGrowthRate = 1e-2;  // 1/s

// The first-order form [[0, I], [Jx, Jv]] of ẍ = Jx·x + Jv·ẋ: its eigenvalues are the poles λ,
// the top half of its eigenvectors the mode shapes.
inline Eigen::MatrixXd first_order_matrix(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv) {
  const Eigen::Index n = Jx.rows();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  S.block(0, n, n, n).setIdentity();
  S.block(n, 0, n, n) = Jx;
  S.block(n, n, n, n) = Jv;
  return S;
}

// Spectral radius of one steady Zhai step (ψ, φ) on ẍ = Jx·x + Jv·ẋ.
inline double zhai_spectral_radius(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                   double dt, integrator::ZhaiParameters p = {}) {
  const Eigen::Index n = Jx.rows();
  // State (x_n, Δt·v_n, Δt²·a_{n−1}); a_n = Jx·x_n + Jv·v_n. The Δt scaling is a similarity
  // transform (same eigenvalues) that keeps every block O(1): unscaled, the a-row holds Jx itself
  // (~1e6 1/s² for the Hertz and stiff primary modes), and the eigensolver's error on the neutral
  // rolling mode (a defective eigenvalue 1, error ~ sqrt(ε·‖A‖)) reached 1e−4 at every Δt, above
  // the tolerance below: no Δt passed ("use dt <= 0 s", issue 15 item 7).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const double dt2 = dt * dt;
  A.block(0, 0, n, n) = I + (0.5 + p.psi) * dt2 * Jx;
  A.block(0, n, n, n) = I + (0.5 + p.psi) * dt * Jv;
  A.block(0, 2 * n, n, n) = -p.psi * I;
  A.block(n, 0, n, n) = (1.0 + p.phi) * dt2 * Jx;
  A.block(n, n, n, n) = I + (1.0 + p.phi) * dt * Jv;
  A.block(n, 2 * n, n, n) = -p.phi * I;
  A.block(2 * n, 0, n, n) = dt2 * Jx;
  A.block(2 * n, n, n, n) = dt * Jv;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

inline TimeStepEstimate time_step_estimate(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                           integrator::ZhaiParameters p = {}) {
  const Eigen::Index n = Jx.rows();
  const Eigen::MatrixXd S = first_order_matrix(Jx, Jv);
  Eigen::EigenSolver<Eigen::MatrixXd> es(S, false);
  TimeStepEstimate e;
  double growth = 0.0;  // largest physical growth rate max(0, Re λ), 1/s
  Eigen::Index growing = -1;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const auto l = es.eigenvalues()[i];
    if (l.real() > growth) {
      growth = l.real();
      growing = i;
    }
    if (std::abs(l) > e.omega_max) {
      e.omega_max = std::abs(l);
      e.zeta = -l.real() / std::abs(l);
    }
  }
  e.growth = growth;
  if (growth > kUnstableGrowthRate) {
    // Only then the mode shape (the eigenvectors cost a second decomposition).
    e.growth_omega = std::abs(es.eigenvalues()[growing].imag());
    Eigen::EigenSolver<Eigen::MatrixXd> ev(S, true);
    Eigen::Index best = 0;
    for (Eigen::Index i = 0; i < ev.eigenvalues().size(); ++i)
      if (std::abs(ev.eigenvalues()[i] - es.eigenvalues()[growing]) <
          std::abs(ev.eigenvalues()[best] - es.eigenvalues()[growing]))
        best = i;
    ev.eigenvectors().col(best).head(n).cwiseAbs().maxCoeff(&e.growing_dof);
  }
  if (e.omega_max == 0.0) {
    e.dt_limit = INFINITY;
    return e;
  }
  // Bisection on Δt: the limit lies below 4/ω_max for any damping. Numerical instability is a
  // step amplification beyond what the continuous system itself does over Δt: neutral modes
  // (radius 1) and physically growing ones (radius ≈ e^{Re λ·Δt}, including round-off-sized
  // growth from the finite-difference Jacobian) are admitted, as is the ≈ 1e−8 scatter of the
  // eigenvalue solver at the defective eigenvalue 1 of neutral modes (tolerance 1e−6; beyond the
  // true limit the radius leaves 1 steeply, so this moves the limit by ~1e−6 relative).
  double lo = 0.0, hi = 4.0 / e.omega_max;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double allowed = std::exp(growth * mid) + 1e-6;
    (zhai_spectral_radius(Jx, Jv, mid, p) <= allowed ? lo : hi) = mid;
  }
  e.dt_limit = lo;
  return e;
}

// Throws std::invalid_argument with the estimated limit when dt is beyond it.
inline void require_stable_dt(double dt, const TimeStepEstimate& e, const std::string& what) {
  if (dt > e.dt_limit) {
    std::ostringstream m;
    m << "time step dt = " << dt << " s is beyond the stability limit of the explicit Zhai method "
      << "for " << what << ": highest pole |lambda| = " << e.omega_max << " rad/s (f = "
      << e.omega_max / (2.0 * M_PI) << " Hz, damping ratio " << e.zeta << "); use dt <= "
      << e.dt_limit << " s";
    throw std::invalid_argument(m.str());
  }
}

}  // namespace ttdyn::vehicle

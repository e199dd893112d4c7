#include "model/vehicle/linearization.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ttdyn::vehicle {

Eigen::MatrixXd first_order_matrix(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv) {
  const Eigen::Index n = Jx.rows();
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  S.block(0, n, n, n).setIdentity();
  S.block(n, 0, n, n) = Jx;
  S.block(n, n, n, n) = Jv;
  return S;
}

FirstOrderPoles first_order_poles(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                  bool with_shapes) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(first_order_matrix(Jx, Jv), with_shapes);
  FirstOrderPoles p;
  p.poles = es.eigenvalues();
  if (with_shapes) p.shapes = es.eigenvectors();
  return p;
}

double zhai_spectral_radius(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv, double dt,
                            integrator::ZhaiParameters p) {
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

TimeStepEstimate time_step_estimate(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                    integrator::ZhaiParameters p) {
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

void require_stable_dt(double dt, const TimeStepEstimate& e, const std::string& what) {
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

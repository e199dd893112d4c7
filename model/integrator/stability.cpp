#include "model/integrator/stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ttdyn::integrator {

double amplification_spectral_radius(double omega_dt, double zeta, ZhaiParameters p) {
  // Work in units Δt = 1, ω = Ω. State s_n = (x_n, v_n, a_{n−1}); a_n = −Ω² x_n − 2ζΩ v_n.
  const double W = omega_dt;
  const double k = W * W, c = 2.0 * zeta * W;
  // a_n as a row over s_n:
  const Eigen::RowVector3d an(-k, -c, 0.0);
  const Eigen::RowVector3d aprev(0.0, 0.0, 1.0);
  Eigen::Matrix3d M;
  M.row(0) = Eigen::RowVector3d(1.0, 1.0, 0.0) + (0.5 + p.psi) * an - p.psi * aprev;
  M.row(1) = Eigen::RowVector3d(0.0, 1.0, 0.0) + (1.0 + p.phi) * an - p.phi * aprev;
  M.row(2) = an;  // a_n becomes a_{(n+1)−1}
  Eigen::EigenSolver<Eigen::Matrix3d> es(M, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

double stability_limit_omega_dt(double zeta, ZhaiParameters p) {
  double lo = 1e-6, hi = 4.0;
  if (amplification_spectral_radius(hi, zeta, p) <= 1.0 + 1e-12) return hi;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (amplification_spectral_radius(mid, zeta, p) <= 1.0 + 1e-12 ? lo : hi) = mid;
  }
  return lo;
}

double amplification_spectral_radius(const Eigen::MatrixXd& K_over_m,
                                     const Eigen::MatrixXd& C_over_m, double dt, ZhaiParameters p) {
  const Eigen::Index n = K_over_m.rows();
  // The scalar form's units Δt = 1, i.e. the state (x_n, Δt·v_n, Δt²·a_{n−1}) with
  // Δt²·a_n = −(K̂Δt²)·x_n − (ĈΔt)·(Δt·v_n): in dimensional units the acceleration rows would
  // be ~K̂ ≫ 1 and the eigenvalues of the (non-normal) matrix would lose their digits.
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n), O = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd an(n, 3 * n), aprev(n, 3 * n), xrow(n, 3 * n), vrow(n, 3 * n);
  an << -(dt * dt) * K_over_m, -dt * C_over_m, O;
  aprev << O, O, I;
  xrow << I, I, O;
  vrow << O, I, O;
  Eigen::MatrixXd M(3 * n, 3 * n);
  M.topRows(n) = xrow + (0.5 + p.psi) * an - p.psi * aprev;
  M.middleRows(n, n) = vrow + (1.0 + p.phi) * an - p.phi * aprev;
  M.bottomRows(n) = an;
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  return es.eigenvalues().cwiseAbs().maxCoeff();
}

double stability_limit_dt(const Eigen::MatrixXd& K_over_m, const Eigen::MatrixXd& C_over_m,
                          ZhaiParameters p) {
  if (K_over_m.isZero(0.0) && C_over_m.isZero(0.0)) return std::numeric_limits<double>::infinity();
  // A system with a growing pole of its own (rate σ > 0, e.g. a negative contact stiffness)
  // grows by e^{σ·dt} per step however small dt is: only growth beyond twice that is the
  // method's (an explicit scheme's instability leaves the unit circle near z = −1, fast).
  const Eigen::Index n = K_over_m.rows();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -K_over_m;
  A.bottomRightCorner(n, n) = -C_over_m;
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  const double sigma = std::max(0.0, es.eigenvalues().real().maxCoeff());
  const double fastest = es.eigenvalues().cwiseAbs().maxCoeff();  // 1/s
  auto stable = [&](double dt) {
    return amplification_spectral_radius(K_over_m, C_over_m, dt, p) <=
           std::exp(2.0 * sigma * dt) + 1e-6;
  };
  // Tolerance 1e-6: the slow poles make the amplification matrix nearly a Jordan block
  // ([1 dt; 0 1]), whose eigenvalues carry errors of order √ε ≈ 1e-8; at the boundary the
  // spectral radius rises steeply (it leaves through z = −1), so the limit moves by ~1e-6 only.
  // Bracket in units of the fastest pole: stable at |λ|·dt = 1e-3, unstable beyond |λ|·dt = 10
  // (Zhai's region ends at ω·Δt = 2, a damper's at r·Δt = 2/(1+2φ)).
  double lo = 1e-3 / fastest, hi = 10.0 / fastest;
  if (!stable(lo)) return 0.0;  // a defective input (not a number)
  if (stable(hi)) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

void require_stable_time_step(double dt, double omega_max, double zeta, const std::string& what,
                              ZhaiParameters p) {
  const double limit = stability_limit_omega_dt(zeta, p);
  if (omega_max * dt > limit) {
    std::ostringstream m;
    m << "time step dt = " << dt << " s is beyond the stability limit of the explicit Zhai method: "
      << what << " has omega = " << omega_max << " rad/s (f = " << omega_max / (2.0 * M_PI)
      << " Hz), omega*dt = " << omega_max * dt << " > " << limit << " (damping ratio " << zeta
      << "); use dt <= " << limit / omega_max << " s";
    throw std::invalid_argument(m.str());
  }
}

}  // namespace ttdyn::integrator

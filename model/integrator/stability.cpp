#include "model/integrator/stability.hpp"

#include <Eigen/Dense>
#include <cmath>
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

#pragma once
// Linearisation of a second-order System (model/integrator/zhai_explicit.hpp concept) about a
// state by central differences, and from it the time-step limit of Zhai's method (docs/model.md §8): the
// exact spectral radius of one Zhai step applied to the linearised system, so stiffness, damping
// (creep, Maxwell relaxation) and their coupling all count — no per-element guesswork. The
// eigenvalue work is compiled once, in linearization.cpp (Eigen's EigenSolver is costly to
// instantiate in every file that includes this header).
#include <Eigen/Core>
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
Eigen::MatrixXd first_order_matrix(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv);

// The poles λ of ẍ = Jx·x + Jv·ẋ (eigenvalues of first_order_matrix), and with `with_shapes` the
// eigenvectors, whose top n entries are the mode shapes (empty otherwise).
struct FirstOrderPoles {
  Eigen::VectorXcd poles;
  Eigen::MatrixXcd shapes;
};
FirstOrderPoles first_order_poles(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                  bool with_shapes);

// Spectral radius of one steady Zhai step (ψ, φ) on ẍ = Jx·x + Jv·ẋ.
double zhai_spectral_radius(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv, double dt,
                            integrator::ZhaiParameters p = {});

// The poles of the linearisation, its fastest-growing pole and the largest stable Δt of Zhai's
// step on it (bisection on the spectral radius; linearization.cpp says how it is judged).
TimeStepEstimate time_step_estimate(const Eigen::MatrixXd& Jx, const Eigen::MatrixXd& Jv,
                                    integrator::ZhaiParameters p = {});

// Throws std::invalid_argument with the estimated limit when dt is beyond it.
void require_stable_dt(double dt, const TimeStepEstimate& e, const std::string& what);

}  // namespace ttdyn::vehicle

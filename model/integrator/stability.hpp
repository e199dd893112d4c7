#pragma once
// Stability limit of Zhai's method for a damped linear oscillator x'' + 2ζω x' + ω² x = 0,
// computed from the spectral radius of the method's amplification matrix (not from a formula, so
// it holds for any ψ, φ and damping). With ψ = φ = 1/2 and ζ = 0 the limit is ω·Δt = 2
// (docs/model.md §8); damping lowers it.
#include <Eigen/Core>
#include <string>

#include "model/integrator/zhai_explicit.hpp"

namespace ttdyn::integrator {

// Spectral radius of one step (ψ, φ of the steady scheme) for Ω = ω·Δt and damping ratio ζ.
double amplification_spectral_radius(double omega_dt, double zeta, ZhaiParameters p = {});

// Largest Ω = ω·Δt for which the spectral radius stays ≤ 1 (+1e-12), by bisection on [0, 4].
double stability_limit_omega_dt(double zeta, ZhaiParameters p = {});

// The same for a small linear system x'' = −K̂·x − Ĉ·x' (K̂ = M⁻¹K, Ĉ = M⁻¹C, n×n, any
// symmetry: a creep damping matrix is not symmetric): the spectral radius of one step of size dt
// (a 3n×3n amplification matrix over (x_n, v_n, a_{n−1})), and the largest dt for which it stays
// ≤ e^{2σ·dt} + 1e-6 (σ ≥ 0: the growth rate of the system itself, 0 when it is stable), by
// bisection in log(dt) between 1e-3 and 10 over the fastest pole's |λ|; +∞ when K̂ = Ĉ = 0. For n = 1 with K̂ = ω², Ĉ = 2ζω
// it equals stability_limit_omega_dt(ζ)/ω; for a pure damper (K̂ = 0, Ĉ = r) it is
// 2/((1 + 2φ)·r), the root z = −1 of the velocity recursion (docs/model.md §8).
double amplification_spectral_radius(const Eigen::MatrixXd& K_over_m,
                                     const Eigen::MatrixXd& C_over_m, double dt,
                                     ZhaiParameters p = {});
double stability_limit_dt(const Eigen::MatrixXd& K_over_m, const Eigen::MatrixXd& C_over_m,
                          ZhaiParameters p = {});

// Throws std::invalid_argument naming `what` (e.g. "rail lateral shear branch, k = 1000") when
// omega_max·dt exceeds the limit for damping ratio zeta. The message states the largest stable Δt.
void require_stable_time_step(double dt, double omega_max, double zeta, const std::string& what,
                              ZhaiParameters p = {});

}  // namespace ttdyn::integrator

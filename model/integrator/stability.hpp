#pragma once
// Stability limit of Zhai's method for a damped linear oscillator x'' + 2ζω x' + ω² x = 0,
// computed from the spectral radius of the method's amplification matrix (not from a formula, so
// it holds for any ψ, φ and damping). With ψ = φ = 1/2 and ζ = 0 the limit is ω·Δt = 2
// (docs/model.md §8); damping lowers it.
#include <string>

#include "model/integrator/zhai_explicit.hpp"

namespace ttdyn::integrator {

// Spectral radius of one step (ψ, φ of the steady scheme) for Ω = ω·Δt and damping ratio ζ.
double amplification_spectral_radius(double omega_dt, double zeta, ZhaiParameters p = {});

// Largest Ω = ω·Δt for which the spectral radius stays ≤ 1 (+1e-12), by bisection on [0, 4].
double stability_limit_omega_dt(double zeta, ZhaiParameters p = {});

// Throws std::invalid_argument naming `what` (e.g. "rail lateral shear branch, k = 1000") when
// omega_max·dt exceeds the limit for damping ratio zeta. The message states the largest stable Δt.
void require_stable_time_step(double dt, double omega_max, double zeta, const std::string& what,
                              ZhaiParameters p = {});

}  // namespace ttdyn::integrator

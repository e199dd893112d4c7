#pragma once
// Force laws of the inter-vehicle connections (paper §2.2), corrected per docs/model.md §14.
#include <algorithm>
#include <cmath>

#include "model/coupling/intercar_parameters.hpp"
#include "model/vehicle/force_laws.hpp"

namespace ttdyn::coupling {

inline double sign_of(double x) { return (x > 0.0) - (x < 0.0); }

// Tight-lock coupler draft gear [Ling Eq. 8] with the sign(Δx) the paper drops (docs/model.md §5, §14):
//   F = 0                                             for |Δx| < Δx0   (slack)
//   F = sign(Δx)·K1·(|Δx| − Δx0)                      for Δx0 ≤ |Δx| ≤ X0
//   F = sign(Δx)·[K1·(X0 − Δx0) + K2·(|Δx| − X0)]     beyond
// Δx > 0 is elongation (the cars move apart); F > 0 is tension.
inline double coupler_force(double dx, const CouplerParameters& p) {
  const double a = std::abs(dx);
  if (a < p.slack) return 0.0;
  if (a <= p.stage_change) return sign_of(dx) * p.stiffness_stage1 * (a - p.slack);
  return sign_of(dx) * (p.stiffness_stage1 * (p.stage_change - p.slack) +
                        p.stiffness_stage2 * (a - p.stage_change));
}

// The inter-vehicle damper's two parts (its law below), apart for the energy balance: the damping
// part dissipates F_damp·ΔV ≥ 0 (odd and monotone in ΔV), the end-stop part stores energy.
inline double intercar_damper_damping_force(double dV, const InterCarDamperParameters& p) {
  // The same bilinear law as the suspension dampers (paper Eqs. (4), (6), (7)), no series spring.
  const vehicle::BilinearDamperParameters law{p.damping_low, p.break_velocity, p.damping_high, 0.0};
  return vehicle::bilinear_damper_force(law, dV);
}
inline double intercar_damper_stop_force(double dX, const InterCarDamperParameters& p) {
  const double stop = std::max(std::abs(dX) - p.stop_clearance, 0.0);
  return sign_of(dX) * p.stop_stiffness * stop;
}

// Inter-vehicle damper [Ling Eq. 9] with the damping kept beyond the end stop (docs/model.md §5, §14):
//   F = F_damp(ΔV) + sign(ΔX)·K_CD·max(|ΔX| − X_0CD, 0)
// ΔX is the elongation from the element's free length on straight, level track (on a curve the
// damper really strokes by its geometric length change, ≈ ±50 mm on R = 600 m, toward the stop),
// ΔV its rate. F > 0 is tension.
inline double intercar_damper_force(double dX, double dV, const InterCarDamperParameters& p) {
  return intercar_damper_damping_force(dV, p) + intercar_damper_stop_force(dX, p);
}

// Elastic energies (J): the integrals ∫₀^Δx F dx of the spring laws above, used by the energy
// balance of the connection (docs/model.md §5).
inline double coupler_energy(double dx, const CouplerParameters& p) {
  const double a = std::abs(dx);
  if (a < p.slack) return 0.0;
  if (a <= p.stage_change) return 0.5 * p.stiffness_stage1 * (a - p.slack) * (a - p.slack);
  const double s1 = p.stage_change - p.slack, s2 = a - p.stage_change;
  return 0.5 * p.stiffness_stage1 * s1 * s1 + p.stiffness_stage1 * s1 * s2 +
         0.5 * p.stiffness_stage2 * s2 * s2;
}
inline double intercar_damper_stop_energy(double dX, const InterCarDamperParameters& p) {
  const double stop = std::max(std::abs(dX) - p.stop_clearance, 0.0);
  return 0.5 * p.stop_stiffness * stop * stop;
}

}  // namespace ttdyn::coupling

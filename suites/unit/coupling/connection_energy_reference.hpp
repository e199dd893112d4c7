#pragma once
// Independent references for the inter-car connections' energy balance (docs/model.md §5): the
// closed-form elastic energies of the element laws, the integrals ∫F dx of the paper's Eq. (8)
// (two-stage coupler with slack) and Eq. (9)'s end stop, and ½Kδ² of the linear diaphragm, written
// out here from the laws, not from the model's own energy or power; and the bilinear damper force
// of Eqs. (4), (6), (7) whose product with the stroke rate is the dissipation.
#include <algorithm>
#include <cmath>

#include "model/coupling/intercar_connection.hpp"
#include "model/coupling/intercar_parameters.hpp"

namespace ttdyn::coupling::eref {

inline double coupler_energy(double x, const CouplerParameters& p) {
  const double a = std::abs(x);
  const double e1 = std::clamp(a - p.slack, 0.0, p.stage_change - p.slack);  // stage-1 stroke
  const double e2 = std::max(a - p.stage_change, 0.0);                       // stage-2 stroke
  const double f1 = p.stiffness_stage1 * e1;  // the force stage 1 has reached
  return 0.5 * p.stiffness_stage1 * e1 * e1 + f1 * e2 + 0.5 * p.stiffness_stage2 * e2 * e2;
}

inline double stop_energy(double x, const InterCarDamperParameters& p) {
  const double s = std::max(std::abs(x) - p.stop_clearance, 0.0);
  return 0.5 * p.stop_stiffness * s * s;
}

// Elastic energy of the whole connection from its element states (J).
inline double elastic_energy(const ConnectionLoads& L, const InterCarParameters& p) {
  double e = coupler_energy(L.coupler.elongation, p.coupler);
  for (const auto& d : L.damper) e += stop_energy(d.elongation, p.damper);
  e += 0.5 * p.diaphragm.translational_stiffness * L.diaphragm_deflection.squaredNorm();
  e += 0.5 * p.diaphragm.rotational_stiffness * L.diaphragm_rotation.squaredNorm();
  return e;
}

// Damping force of an inter-car damper at stroke rate v (N, > 0 in tension).
inline double damping_force(double v, const InterCarDamperParameters& p) {
  const double a = std::abs(v), v0 = p.break_velocity;
  return a < v0 ? p.damping_low * v
                : std::copysign(p.damping_low * v0 + p.damping_high * (a - v0), v);
}

}  // namespace ttdyn::coupling::eref

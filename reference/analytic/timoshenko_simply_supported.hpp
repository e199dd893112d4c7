#pragma once
// Natural frequencies of a simply supported (hinged–hinged) uniform Timoshenko beam, both branches.
// Source: S. Timoshenko, "On the correction for shear of the differential equation for transverse
// vibrations of prismatic bars", Phil. Mag. 41 (1921); frequency equation for w = W·sin(λx),
// ψ = Ψ·cos(λx), λ = kπ/L, e.g. Han, Benaroya & Wei, J. Sound Vib. 225 (1999) 935–988, §5:
//   ρA·ρI·ω⁴ − [ρA·(EIλ² + κGA) + ρI·κGA·λ²]·ω² + κGA·EI·λ⁴ = 0.
// The roots are evaluated without cancellation: the discriminant is written as a sum of
// non-negative terms and the small root as (product of roots)/(large root).
// Independent of model/ (docs/model.md §10.1).
#include <cmath>

namespace ttdyn::reference {

struct TimoshenkoFrequencies {
  double bending;  // lower branch [rad/s]
  double shear;    // upper (shear) branch [rad/s]
};

inline TimoshenkoFrequencies timoshenko_simply_supported(double E, double G, double rho, double A,
                                                         double I, double kappa, double L,
                                                         int k) {
  const double lam = k * M_PI / L;
  const double rhoA = rho * A, rhoI = rho * I, kGA = kappa * G * A, EI = E * I;
  const double u = rhoA * EI * lam * lam;   // bending
  const double w = rhoA * kGA;              // shear
  const double y = rhoI * kGA * lam * lam;  // rotary inertia × shear
  const double B = u + w + y;
  // B² − 4·ρAρI·κGA·EI·λ⁴ = B² − 4uy = (u − y)² + w² + 2w(u + y)
  const double disc = std::sqrt((u - y) * (u - y) + w * w + 2.0 * w * (u + y));
  const double hi = (B + disc) / (2.0 * rhoA * rhoI);
  const double lo = kGA * EI * lam * lam * lam * lam / (rhoA * rhoI * hi);
  return {std::sqrt(lo), std::sqrt(hi)};
}

}  // namespace ttdyn::reference

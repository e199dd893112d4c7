#pragma once
// Pinned–pinned frequency of a rail on discrete supports: the first bending mode of one span d
// between two supports, rail treated as a Timoshenko beam hinged at both supports (the wavelength
// of the mode is 2d, so the rail's nodes sit on the sleepers). Source: K.L. Knothe & S.L. Grassie,
// "Modelling of railway track and vehicle/track interaction at high frequencies", Vehicle System
// Dynamics 22 (1993) 209–262, §3; with the frequency equation of timoshenko_simply_supported.hpp.
// docs/model.md §10.5: ≈ 1.13 kHz vertical, ≈ 0.55 kHz lateral for CHN60 at d = 0.6 m.
#include <cmath>

#include "reference/analytic/timoshenko_simply_supported.hpp"

namespace ttdyn::reference {

inline double pinned_pinned_frequency_hz(double E, double G, double rho, double A, double I,
                                         double kappa, double span) {
  return timoshenko_simply_supported(E, G, rho, A, I, kappa, span, 1).bending / (2.0 * M_PI);
}

// Euler–Bernoulli value of the same, for comparison: (π/d)²·√(EI/(ρA))/(2π).
inline double pinned_pinned_frequency_euler_hz(double E, double rho, double A, double I,
                                               double span) {
  const double lam = M_PI / span;
  return lam * lam * std::sqrt(E * I / (rho * A)) / (2.0 * M_PI);
}

}  // namespace ttdyn::reference

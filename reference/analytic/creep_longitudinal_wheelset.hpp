#pragma once
// Free longitudinal oscillation of a rolling wheelset held by its primary longitudinal stiffness
// on rigid track, with linear longitudinal creep (Kalker's f11; derived here).
//
// Wheelset mass m, spin inertia I_y, rolling radius r, longitudinal stiffness k to a fixed bogie,
// speed v, both wheels' longitudinal creep coefficients summed Σf11 (2·f11 for equal wheels).
// The slip velocity at the contacts is u = ẋ + r·β̇ (β̇ the spin perturbation, ω_y = −v/r + β̇),
// the creepage ξx = u/v, the creep force on the wheelset −c·u with the creep damping c = Σf11/v:
//   m·ẍ = −k·x − c·(ẋ + r·β̇),        I_y·β̈ = −r·c·(ẋ + r·β̇).
// With J = I_y/r² and w = −r·β̇ (the speed at which the rolling wheel's contact would carry the
// axle) the second equation reads J·ẇ = c·(ẋ − w): the creep damper c connects the mass m to a
// free mass J. Laplace transform, eliminating w:
//   m·J·s³ + c·(m + J)·s² + k·J·s + k·c = 0.
// Limits: c → ∞ (no slip) gives the undamped oscillator of the effective mass m + J,
// ω0 = sqrt(k/(m + J)); c → 0 gives the wheelset alone, sqrt(k/m). In between the complex pair
// decays; to first order in 1/c (perturbing the no-slip roots ±iω0):
//   s ≈ ±iω0 − k·J²/(2·c·(m + J)²),
// so at railway creep coefficients (c ≫ sqrt(k·m)) the creep damping c = Σf11/v sets a decay
// rate σ ≈ k·J²/(2c·(m + J)²) that grows with v, and the effective mass is m + I_y/r². The third
// root is real, s ≈ −c·(m + J)/(m·J): the slip's own fast relaxation.
#include <algorithm>
#include <cmath>

namespace ttdyn::reference {

struct CreepLongitudinalRoots {
  double real_root = 0.0;  // the fast real pole, 1/s (< 0)
  double decay_rate = 0.0;  // σ = −Re of the complex pair, 1/s (> 0: decaying)
  double damped_omega = 0.0;  // Im of the complex pair, rad/s (0 if the pair is real)
};

// Roots of m·J·s³ + c·(m + J)·s² + k·J·s + k·c with J = I_y/r² and c = Σf11/v (all > 0).
inline CreepLongitudinalRoots creep_longitudinal_roots(double m, double spin_inertia, double r,
                                                       double k, double creep_damping) {
  const double J = spin_inertia / (r * r), c = creep_damping;
  // Monic: s³ + a2·s² + a1·s + a0, all coefficients > 0, so one real root lies in (−bound, 0)
  // with Cauchy's bound 1 + max|a_i|.
  const double a2 = c * (m + J) / (m * J), a1 = k / m, a0 = k * c / (m * J);
  auto p = [&](double s) { return ((s + a2) * s + a1) * s + a0; };
  double lo = -(1.0 + std::max({a2, a1, a0})), hi = 0.0;  // p(lo) < 0 < p(hi) = a0
  for (int i = 0; i < 300 && hi - lo > 1e-15 * std::abs(lo); ++i) {
    const double mid = 0.5 * (lo + hi);
    (p(mid) < 0.0 ? lo : hi) = mid;
  }
  double s1 = 0.5 * (lo + hi);
  for (int i = 0; i < 3; ++i) {  // Newton polish of the bracketed root
    const double dp = (3.0 * s1 + 2.0 * a2) * s1 + a1;
    if (dp != 0.0) s1 -= p(s1) / dp;
  }
  // Deflation: s³ + a2·s² + a1·s + a0 = (s − s1)(s² + B·s + D).
  const double B = a2 + s1, D = -a0 / s1;
  CreepLongitudinalRoots out;
  out.real_root = s1;
  out.decay_rate = 0.5 * B;
  const double disc = D - 0.25 * B * B;
  out.damped_omega = disc > 0.0 ? std::sqrt(disc) : 0.0;
  return out;
}

// First-order (large-c) forms above: the no-slip frequency and decay rate.
inline double rolling_longitudinal_omega(double m, double spin_inertia, double r, double k) {
  return std::sqrt(k / (m + spin_inertia / (r * r)));
}
inline double rolling_longitudinal_decay(double m, double spin_inertia, double r, double k,
                                         double creep_damping) {
  const double J = spin_inertia / (r * r);
  return k * J * J / (2.0 * creep_damping * (m + J) * (m + J));
}

}  // namespace ttdyn::reference

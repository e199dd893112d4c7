#pragma once
// Kik–Piotrowski normal force for a quadratic gap, closed form (independent of model/).
// Gap h(x, s) = A·x² + B·s² (A, B > 0 the relative curvatures along x and s), maximum
// interpenetration δ₀, virtual penetration factor ε (Piotrowski & Kik, Vehicle System Dynamics 46
// (2008) 27–48). The virtual region is the ellipse with semi-axes a_v² = εδ₀/A (along x) and
// b_v² = εδ₀/B (along s); with x_f(s)² = a_v²(1 − s²/b_v²) the pressure C·√(x_f² − x²) is the
// ellipsoid C·a_v·√(1 − x²/a_v² − s²/b_v²). Its elastic approach at the centre (both bodies, same
// material) is 2(1 − ν²)/(πE)·C·a_v·π·b_min·K(m), with b_min = min(a_v, b_v), m = 1 − b_min²/b_max²
// (Johnson, Contact Mechanics (1985) §3.7, the integral of the ellipsoidal pressure over 1/r), and
// the load is C·a_v·(2π/3)·a_v·b_v. Setting the approach to δ₀:
//   N = (π/3)·E·δ₀·a_v·b_v / ((1 − ν²)·b_min·K(m)).
// Circle (A = B): N = (2/3)·E·δ₀·a_v/(1 − ν²) = √(2ε)·N_Hertz.
// K(m) by the arithmetic–geometric mean: K = π / (2·AGM(1, √(1 − m))).
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ttdyn::reference {

inline double complete_elliptic_k_agm(double m) {
  double a = 1.0, b = std::sqrt(1.0 - m);
  for (int i = 0; i < 40 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return std::numbers::pi / (2.0 * a);
}

struct KikPiotrowskiEllipse {
  double normal_force = 0.0;  // [N]
  double a_v = 0.0, b_v = 0.0;  // virtual semi-axes along x and s [m]
  double area = 0.0;          // π·a_v·b_v [m²]
};

inline KikPiotrowskiEllipse kik_piotrowski_ellipse(double A, double B, double delta0, double epsilon,
                                                   double youngs_modulus, double poisson_ratio) {
  KikPiotrowskiEllipse r;
  r.a_v = std::sqrt(epsilon * delta0 / A);
  r.b_v = std::sqrt(epsilon * delta0 / B);
  const double lo = std::min(r.a_v, r.b_v), hi = std::max(r.a_v, r.b_v);
  const double k = complete_elliptic_k_agm(1.0 - (lo * lo) / (hi * hi));
  r.normal_force = std::numbers::pi / 3.0 * youngs_modulus * delta0 * r.a_v * r.b_v /
                   ((1.0 - poisson_ratio * poisson_ratio) * lo * k);
  r.area = std::numbers::pi * r.a_v * r.b_v;
  return r;
}

}  // namespace ttdyn::reference

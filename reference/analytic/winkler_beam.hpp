#pragma once
// Infinite Euler–Bernoulli beam on a Winkler foundation under a point load P (Zimmermann 1888;
// Hetényi, "Beams on elastic foundation", 1946, §2): β = (k/(4EI))^{1/4} [1/m],
// w(x) = w0·e^{−β|x|}·(cos β|x| + sin β|x|), w0 = P·β/(2k), k foundation modulus [N/m²].
// For a discretely supported rail, k = (support stiffness per seat)/(spacing) (docs/model.md §10.4).
#include <cmath>
#include <initializer_list>

namespace ttdyn::reference {

inline double winkler_beta(double k, double EI) { return std::pow(k / (4.0 * EI), 0.25); }

inline double winkler_deflection(double P, double k, double EI, double x) {
  const double b = winkler_beta(k, EI);
  const double u = b * std::abs(x);
  return P * b / (2.0 * k) * std::exp(-u) * (std::cos(u) + std::sin(u));
}

// Series stiffness of springs in a chain [N/m].
inline double series_stiffness(std::initializer_list<double> k) {
  double c = 0.0;
  for (double v : k) c += 1.0 / v;
  return 1.0 / c;
}

}  // namespace ttdyn::reference

#pragma once
// Free–free uniform Euler–Bernoulli beam (docs/model.md §10.2): the elastic modes have α·l the positive
// roots of cos(x)·cosh(x) = 1 and frequencies f_k = (α_k·l)²/(2π·l²)·√(E·I/μ), μ mass per metre.
// Source: Blevins, "Formulas for natural frequency and mode shape" (1979), Table 8-1, case 1.
// The roots are found here by bisection of g(x) = cos(x) − 1/cosh(x) on [kπ, (k+1)π], which
// brackets exactly one root for every k ≥ 1; nothing is copied from the table. Independent of
// model/.
#include <cmath>

namespace ttdyn::reference {

// k-th elastic root (k = 1, 2, …) of cos(x)·cosh(x) = 1.
inline double free_free_alpha_l(int k) {
  double lo = k * M_PI, hi = (k + 1) * M_PI;
  auto g = [](double x) { return std::cos(x) - 1.0 / std::cosh(x); };
  double glo = g(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double gm = g(mid);
    if ((gm < 0.0) == (glo < 0.0)) {
      lo = mid;
      glo = gm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Shape coefficient C_k = (cosh x − cos x)/(sinh x − sin x) at the root.
inline double free_free_c(int k) {
  const double x = free_free_alpha_l(k);
  return (std::cosh(x) - std::cos(x)) / (std::sinh(x) - std::sin(x));
}

// Natural frequency [Hz] of the k-th elastic mode.
inline double free_free_frequency_hz(int k, double E, double I, double mass_per_length,
                                     double length) {
  const double a = free_free_alpha_l(k);
  return a * a / (2.0 * M_PI * length * length) * std::sqrt(E * I / mass_per_length);
}

}  // namespace ttdyn::reference

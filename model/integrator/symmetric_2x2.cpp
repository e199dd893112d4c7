#include "model/integrator/symmetric_2x2.hpp"

#include <cmath>

namespace ttdyn::integrator {

TwoByTwoEigen symmetric_2x2_eigenvalues(double a, double b, double c) {
  // a·b − c² by Kahan's compensated difference of products: exact to about one ulp even when the
  // two products agree to 7 digits (the k = 1 bending mode of a 420 m rail).
  const double cc = c * c;
  const double err = std::fma(-c, c, cc);
  const double det = std::fma(a, b, -cc) + err;
  const double half_diff = 0.5 * (a - b);
  const double high = 0.5 * (a + b) + std::hypot(half_diff, c);
  return {det / high, high};
}

}  // namespace ttdyn::integrator

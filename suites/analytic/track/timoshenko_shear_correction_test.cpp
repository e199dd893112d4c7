// The closed form of reference/analytic/timoshenko_simply_supported.hpp against Timoshenko's own
// first-order result (S. Timoshenko, Phil. Mag. 41 (1921) 744): for a slender hinged–hinged beam
// the k-th bending frequency falls below the Euler–Bernoulli value ω_E = λ²·√(EI/ρA), λ = kπ/L, by
//   ω/ω_E ≈ 1 − ½·ε,   ε = (λ·r)²·(1 + E/(κG)),   r² = I/A,
// rotary inertia and shear together. The neglected terms are of order ε², which is the tolerance.
// A test of the reference itself, on a UIC60-like rail section.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "reference/analytic/timoshenko_simply_supported.hpp"
#include "suites/support/rel_near.hpp"

namespace ttdyn::test::timoshenko_correction {

constexpr double kE = 2.1e11, kG = 8.1e10, kRho = 7850.0;  // steel
constexpr double kA = 7.745e-3, kI = 3.217e-5, kKappa = 0.4;  // UIC60 vertical bending

TEST(TimoshenkoShearCorrection, SlenderBeamMatchesTimoshenko1921FirstOrder) {
  const double r = std::sqrt(kI / kA);
  for (const double slenderness : {100.0, 300.0, 1000.0}) {
    const double L = slenderness * r;
    for (int k = 1; k <= 3; ++k) {
      const double lam = k * std::numbers::pi / L;
      const double euler = lam * lam * std::sqrt(kE * kI / (kRho * kA));
      const double eps = lam * lam * r * r * (1.0 + kE / (kKappa * kG));
      const double exact =
          reference::timoshenko_simply_supported(kE, kG, kRho, kA, kI, kKappa, L, k).bending;
      // The first-order formula's error is the second-order term, bounded by ε².
      EXPECT_REL_NEAR(exact, euler * (1.0 - 0.5 * eps), eps * eps)
          << "L/r = " << slenderness << ", k = " << k;
      // And the correction itself is resolved: the exact value is not the Euler one.
      EXPECT_LT(exact, euler * (1.0 - 0.25 * eps)) << "L/r = " << slenderness << ", k = " << k;
    }
  }
}

}  // namespace ttdyn::test::timoshenko_correction

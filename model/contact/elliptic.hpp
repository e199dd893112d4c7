#pragma once
// Complete elliptic integrals.
//  * Carlson's symmetric R_F and R_D (B. C. Carlson, "Numerical computation of real or complex
//    elliptic integrals", Numer. Algorithms 10 (1995) 13–26: duplication theorem + Taylor tail):
//      K(m) = R_F(0, 1−m, 1),   K(m) − E(m) = (m/3)·R_D(0, 1−m, 1),   m = e² the parameter.
//  * The same two complete integrals by the arithmetic–geometric mean (Abramowitz & Stegun 17.6),
//    from the complementary modulus k = √(1−m): quadratic convergence, 4–7 square roots where the
//    duplication needs ~6 rounds of three (and ~25 as k → 0), which is what Hertz's ellipse solve
//    (hertz.cpp) evaluates repeatedly.
namespace ttdyn::contact {

double carlson_rf(double x, double y, double z);
double carlson_rd(double x, double y, double z);

struct CompleteElliptic {
  double K = 0.0;             // K(m) = R_F(0, k², 1)
  double K_minus_E_by_m = 0.0;  // (K(m) − E(m))/m = R_D(0, k², 1)/3
};

// k ∈ (0, 1] the complementary modulus and one_minus_k = 1 − k, passed separately so that m and the
// AGM's first difference carry no cancellation as k → 1 (pass −expm1(ln k)).
CompleteElliptic complete_elliptic(double k, double one_minus_k);

}  // namespace ttdyn::contact

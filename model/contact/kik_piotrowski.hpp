#pragma once
// Kik–Piotrowski normal contact of one interpenetration region (J. Piotrowski, W. Kik, "A simplified
// model of wheel/rail contact mechanics for non-Hertzian problems and its application in rail vehicle
// dynamic simulations", Vehicle System Dynamics 46 (2008) 27–48; docs/model.md §7.2).
//
// Why: Hertz needs constant curvatures over the patch. Where the S1002 wheel root meets the UIC60
// gauge corner the two profiles are nearly conformal, the deepest point of the wheel–rail distance
// slides along ~8 mm of arc within 0.1 mm of lateral shift, and a Hertz patch at that point changes
// its constants (and its force) stepwise. Kik–Piotrowski integrates over the whole region instead,
// so the force follows the region's shape continuously.
//
// The region is sampled in strips across the rolling direction (coordinate s: wheel-profile arc
// length, strip width h). Per strip: the rigid normal interpenetration p(s) and the wheel's
// curvature in the rolling direction κ(s) = cos(wheel slope)/r. With δ₀ = max p:
//   virtual penetration   g(s) = p(s) − (1 − ε)·δ₀            (ε = 0.55 in the paper; the contact
//                                                               area is where g > 0)
//   front edge            x_f(s)² = 2·g(s)/κ(s)                (the strip's half-length in x)
//   pressure              p(x, s) = C·√(x_f(s)² − x²)          (semi-elliptic along x)
//   strip load            f(s) = C·(π/2)·x_f(s)²·h
//   compatibility         the elastic approach of both bodies at the point of maximum
//                         interpenetration equals δ₀ (Boussinesq, same material on both sides):
//                         δ₀ = 2(1 − ν²)/(π E) · C · Σ_s J(x_f(s), s − s₀)·h,
//   where J(a, y) = ∫_{−a}^{a} √(a² − x²)/√(x² + y²) dx = (2/3)·a²·c²·R_D(0, y², c²), c² = a² + y²
//   (substituting x = a·sin θ gives 2c·(K(k) − E(k)), k = a/c; computed so, by the arithmetic–
//   geometric mean with K − E as a sum of positive terms: no cancellation). J has a logarithmic
//   singularity at y = 0: the strip through s₀ is integrated in closed form,
//   ∫_{−h/2}^{h/2} J dy ≈ 2·a·h·ln(8a/h) for h ≪ a.
// Departure from the paper (continuity): when the region holds several local maxima of g of
// nearly equal height, the paper's single compatibility point jumps from one to the other as they
// swap order. Here the compatibility is imposed on the prominence-weighted mean over the local
// maxima k (weight w_k = g_k − the higher of its two cols, an edge counting as g = 0):
//   Σ_k w_k·p_k = 2(1 − ν²)/(π E) · C · Σ_k w_k·I_k,
// which is the paper's condition when there is one maximum and continuous when a maximum appears,
// vanishes or swaps.
//
// Hertzian limit (a quadratic gap h(x, s) = A·x² + B·s²): the virtual region is the ellipse
// a_v² = εδ₀/A, b_v² = εδ₀/B, the pressure is Hertz's ellipsoid over it, and for a circle (A = B)
// the normal force is √(2ε) = 1.049 times Hertz's; reference/analytic/kik_piotrowski_ellipse.hpp has
// the closed form for any ratio (tested in suites/unit/contact/kik_piotrowski_test.cpp).
#include <cstddef>
#include <span>

namespace ttdyn::contact {

struct KikPiotrowskiStrip {
  double s = 0.0;                  // [m] strip centre (arc length)
  double penetration = 0.0;        // p [m] rigid normal interpenetration (≤ 0: no overlap)
  double rolling_curvature = 0.0;  // κ [1/m] > 0, wheel curvature in the rolling direction
};

struct KikPiotrowskiResult {
  double normal_force = 0.0;   // N = Σ f [N]
  double max_penetration = 0;  // δ₀ [m]
  double amplitude = 0.0;      // C [Pa/m]: p(x, s) = C·√(x_f² − x²)
  double max_pressure = 0.0;   // C·max x_f [Pa]
  double area = 0.0;           // Σ 2·x_f·h [m²]
  double centroid_s = 0.0;     // load-weighted mean of s [m]
  // Equivalent ellipse for the creep forces (docs/model.md §7.3): b from the area-weighted spread
  // of the region across the rolling direction (an ellipse of semi-axis b has variance b²/4),
  // a = area/(π·b). Both change continuously with the region.
  double equivalent_a = 0.0;   // along x [m]
  double equivalent_b = 0.0;   // along s [m]
};

// `strips`: uniformly spaced (step h) along s, covering the region; `strip_load` (same size) receives
// each strip's load f [N]. Throws std::invalid_argument for ε outside (0, 1], a non-positive κ in
// the loaded part, or mismatched sizes. No allocation.
KikPiotrowskiResult kik_piotrowski(std::span<const KikPiotrowskiStrip> strips, double h,
                                   double youngs_modulus, double poisson_ratio, double epsilon,
                                   std::span<double> strip_load);

// J(a, y) above [m]: the integral of √(a² − x²)/√(x² + y²) over |x| < a, for y ≠ 0 or a = 0.
double kik_piotrowski_strip_influence(double a, double y);

}  // namespace ttdyn::contact

#pragma once
// Hertz normal contact (paper Eq. (21), docs/model.md §7.2).
//
// Relative curvatures A (rolling direction x) and B (lateral, in the contact plane) [1/m]:
//   A = ½(wheel rolling curvature + rail longitudinal curvature (0)),
//   B = ½(wheel transverse curvature + rail transverse curvature),
// curvatures positive for surfaces convex toward the other body. Both must be positive (a Hertzian,
// non-conformal contact).
// With m = e² = 1 − k², k = (minor semi-axis)/(major semi-axis), the major axis lying along the
// direction of the smaller curvature, Hertz's relations (Johnson, Contact Mechanics, 1985, §4.2,
// eqs. 3.63–3.65 written with Carlson's R_F, R_D, see elliptic.hpp) are
//   B'/A' = (3·R_F − R_D) / (k²·R_D),       A' = min(A, B), B' = max(A, B),
//   a_major³ = N·R_D / (2π·E*·A'),           b_minor = k·a_major,
//   δ = 3N·R_F / (2π·a_major·E*),            p_max = 3N / (2π·a·b),
// R_F = R_F(0, k², 1), R_D = R_D(0, k², 1), 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂. Since a, b ∝ N^{1/3} and
// δ ∝ N^{2/3}, the contact constant G = δ / N^{2/3} depends on the curvatures only, and
// N = (δ_n / G)^{3/2} for δ_n > 0 (paper Eq. (21)).
//
// Conformal clamp (ContactMaterial::min_curvature_ratio, data: reference/data/params/contact-*.toml).
// A hollow wheel over a rail crown of nearly its own radius gives B → 0 (B ≤ 0: conformal, no
// Hertz ellipse at all); the contact model raises B to ratio·A so that a solution exists, and counts
// every patch where it does (run.toml [diagnostics]). What the ratio means, from the relation above
// solved for k (Johnson eqs. 3.63–3.65; reference/analytic/hertz_elliptic.hpp gives the same):
//   B/A = 0.0274 ↔ k = 0.100 (b/a = 10, the end of Kalker's creep table, kalker.hpp: beyond it the
//                  creep coefficients are already held at the table's last node);
//   B/A = 0.01   ↔ k = 0.055 (b/a = 18.2); at a 65 kN wheel load on an r0 = 0.46 m wheel the lateral
//                  semi-axis is then ≈ 43 mm, wider than a rail head's running band: Hertz's
//                  half-space premise (semi-axes small against the radii and the surfaces' extent,
//                  Johnson §4.1) no longer holds.
// So a clamped patch is outside Hertz theory whatever the ratio; 0.01 is a floor that keeps the
// ellipse finite (not a physical bound), and the count in the diagnostics says how often a run
// relied on it.
namespace ttdyn::contact {

// E* for two bodies of the same material: E / (2(1 − ν²)).
double contact_modulus(double youngs_modulus, double poisson_ratio);

struct HertzShape {
  double a1 = 0.0;  // semi-axis along x (rolling) at N = 1 N [m]
  double b1 = 0.0;  // semi-axis along y (lateral) at N = 1 N [m]
  double G = 0.0;   // contact constant: approach δ = G·N^{2/3} [m/N^{2/3}]
  double k = 1.0;   // minor/major axis ratio
};

// k from B'/A' on ln k with the AGM integrals (elliptic.hpp), from a constant table's start and
// Newton steps to |residual| ≤ 1e-15 (docs/model.md §7.2). Throws std::invalid_argument unless A > 0,
// B > 0, E* > 0.
HertzShape hertz_shape(double A, double B, double e_star);

struct HertzContact {
  double a = 0.0, b = 0.0;   // semi-axes [m], a along x (rolling), b along y
  double approach = 0.0;     // δ [m]
  double max_pressure = 0.0; // p_max [Pa]
  double G = 0.0;            // [m/N^{2/3}]
};

HertzContact hertz_contact(const HertzShape& shape, double load);

// Zhai's empirical contact constants (docs/model.md §7.2), R the wheel radius [m]: G [m/N^{2/3}].
double zhai_G_conical(double wheel_radius);  // 4.57·R^−0.149·1e−8
double zhai_G_worn(double wheel_radius);     // 3.86·R^−0.115·1e−8

// Nonlinear unilateral spring [Ling Eq. 21]: N = (δ_n/G)^{3/2} for δ_n > 0, else 0.
double hertz_normal_force(double normal_approach, double G);

}  // namespace ttdyn::contact

namespace ttdyn::contact {

// The `ttdyn hertz` inputs: principal radii [m] of wheel (rolling, transverse) and rail (rolling,
// transverse); ±inf for a straight direction, negative for a concave one. A = ½(1/R_w,roll +
// 1/R_r,roll), B = ½(1/R_w,trans + 1/R_r,trans). Throws std::invalid_argument naming the radius
// pair when A or B is not positive.
HertzContact hertz_from_radii(double load, double wheel_rolling_radius,
                              double wheel_transverse_radius, double rail_rolling_radius,
                              double rail_transverse_radius, double youngs_modulus,
                              double poisson_ratio);

}  // namespace ttdyn::contact

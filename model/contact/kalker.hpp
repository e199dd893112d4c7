#pragma once
// Kalker's linear creep coefficients C11, C22, C23, C33 (docs/model.md §7.2 table: Kalker 1990 Table E3 for
// ν = 0.25 and 0.5), interpolated linearly in ν and piecewise linearly over the table's nodes in the
// ellipse ratio: a/b = 0.1 … 1.0 (step 0.1), then b/a = 0.9 … 0.1 (step 0.1), i.e. linear in a/b on
// the first branch and in b/a on the second. a is the semi-axis in the rolling direction.
// Outside a/b ∈ [0.1, 10] the end value is used (clamped); ν must be in [0.25, 0.5].
namespace ttdyn::contact {

struct KalkerCoefficients {
  double c11 = 0, c22 = 0, c23 = 0, c33 = 0;
};

// Throws std::invalid_argument for a/b ≤ 0 or ν outside [0.25, 0.5].
KalkerCoefficients kalker_coefficients(double a_over_b, double poisson_ratio);

}  // namespace ttdyn::contact

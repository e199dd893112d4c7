#pragma once
// Eigenvalues of the symmetric 2×2 [[a, −c], [−c, b]] (the stiffness of a rail mode's
// bending/shear pair, docs/model.md §6), without the cancellation that a naive quadratic formula
// suffers for the small root when b ≫ a.
namespace ttdyn::integrator {

struct TwoByTwoEigen {
  double low, high;
};
// The determinant uses an fma-compensated a·b − c², the small root is det / large root.
TwoByTwoEigen symmetric_2x2_eigenvalues(double a, double b, double c);

}  // namespace ttdyn::integrator

#pragma once
// Vertical modes of a sleeper: a uniform Euler–Bernoulli beam with free–free ends (paper
// Eqs. (16)–(17) with the errata of docs/model.md §14). Mode 0 is rigid heave, mode 1 rigid roll, modes
// j ≥ 2 the elastic free–free modes with α·l_s the roots of cos(x)·cosh(x) = 1 and modal stiffness
// (α/l_s)⁴·E_s·I_s/μ_s (not the pinned (kπ/l_s)⁴ of the printed Eq. (16)). All shapes are normalized
// with the total mass M_s (∫ μ_s·Z_j·Z_m dy = δ_jm when μ_s·l_s = M_s):
//   Z_0 = √(1/M_s),  Z_1 = √(3/M_s)·(1 − 2y/l_s),
//   Z_j = √(1/M_s)·[cosh αy + cos αy − C(sinh αy + sin αy)],  C = (cosh αl − cos αl)/(sinh αl − sin αl)
// with y measured from the left end (y = 0) to the right end (y = l_s); z is down, so a positive
// roll coordinate lowers the left end.
#include <Eigen/Core>
#include <vector>

#include "model/track/track_parameters.hpp"

namespace ttdyn::track {

// j-th root (j = 1, 2, …) of cos(x)·cosh(x) = 1, x > 0, by Newton's method from (2j+1)π/2.
double free_free_root(int j);
// C_j = (cosh x − cos x)/(sinh x − sin x) at x = free_free_root(j).
double free_free_shape_coefficient(int j);

class SleeperModal {
 public:
  SleeperModal() = default;
  // `modes` ≥ 2: heave, roll and modes−2 elastic modes.
  // Modal stiffness of the free–free modes [Ling Eq. 16], corrected per docs/model.md §14.
  SleeperModal(const SleeperParameters& p, int modes);

  int modes() const { return static_cast<int>(stiffness_.size()); }
  double length() const { return length_; }
  // Mass-normalized shape of mode m (0-based) at y ∈ [0, l_s].
  // [Ling Eq. 17], normalized with the total mass M_s (docs/model.md §14).
  double shape(int m, double y) const;
  // Modal stiffness ω_m² [1/s²] (0 for the rigid modes).
  const Eigen::VectorXd& stiffness() const { return stiffness_; }
  double omega(int m) const;
  // α·l_s of elastic mode m (m ≥ 2).
  double alpha_l(int m) const { return alpha_l_[m]; }

  // Integrals of the shapes over the left half [0, l_s/2] and right half [l_s/2, l_s], for the
  // uniformly distributed sleeper–ballast support (docs/model.md §6): Gram[h](j,m) = ∫_h Z_j Z_m dy,
  // mean[h](j) = ∫_h Z_j dy  [units: 1/kg · m]. Gauss–Legendre, exact to rounding.
  const Eigen::MatrixXd& half_gram(int half) const { return gram_[half]; }
  const Eigen::VectorXd& half_integral(int half) const { return integral_[half]; }

 private:
  double mass_ = 0.0, length_ = 0.0;
  Eigen::VectorXd stiffness_;
  std::vector<double> alpha_l_, one_minus_c_, c_;
  Eigen::MatrixXd gram_[2];
  Eigen::VectorXd integral_[2];
};

}  // namespace ttdyn::track

#pragma once
// Modal synthesis of one rail (paper Eqs. (10)–(15) with the errata of docs/model.md §14): Timoshenko
// bending, hinged at both ends of the window, in sine modes kπx/l_r, each mode a pair of generalized
// coordinates (deflection q_k, section rotation w_k) whose 2×2 stiffness is
//     K_k = [ κGA/(ρA)·λ²            −κGA·λ/√(ρA·ρI)     ]     λ = kπ/l_r
//           [ −κGA·λ/√(ρA·ρI)        κGA/(ρI) + E·I/(ρI)·λ² ]
// (unit modal mass; Eq. (10) with I_rz for the printed I_rx), and St-Venant torsion with
// stiffness G·K_r/(ρI_0)·λ² (Eq. (12)). Shape functions are mass-normalized sines
// Y_k = Z_k = √(2/(ρA·l_r))·sin(λx) (Eqs. (13), (14)), Φ_k = √(2/(ρI_0·l_r))·sin(λx) (Eq. (15)).
// The section rotation carries no external load; the point forces act on q_k only.
#include <Eigen/Core>

#include "model/integrator/symmetric_2x2.hpp"

namespace ttdyn::track {

// Eigenvalues (ω², ascending) of a mode's 2×2 stiffness (model/integrator/symmetric_2x2.hpp).
using integrator::TwoByTwoEigen;
using integrator::symmetric_2x2_eigenvalues;

class TimoshenkoModalFamily {
 public:
  TimoshenkoModalFamily() = default;
  // E, G [Pa], rho [kg/m³], A [m²], I [m⁴] about the bending axis, kappa shear coefficient,
  // length l_r [m], `modes` = number of sine modes k = 1..modes.
  // Modal stiffness of the rail's lateral [Ling Eq. 10] or vertical [Ling Eq. 11] bending.
  TimoshenkoModalFamily(double E, double G, double rho, double A, double I, double kappa,
                        double length, int modes);

  int modes() const { return static_cast<int>(a_.size()); }
  double length() const { return length_; }
  // √(2/(ρA·l_r)): the amplitude of the mass-normalized deflection shape.
  // Y_k = Z_k = amplitude·sin(kπx/l_r): [Ling Eq. 13] [Ling Eq. 14].
  double shape_amplitude() const { return shape_amplitude_; }
  // Entries of the 2×2 modal stiffness of mode k (1-based): [[a, −c], [−c, b]].
  double a(int k) const { return a_[k - 1]; }
  double b(int k) const { return b_[k - 1]; }
  double c(int k) const { return c_[k - 1]; }
  const Eigen::VectorXd& a_all() const { return a_; }
  const Eigen::VectorXd& b_all() const { return b_; }
  const Eigen::VectorXd& c_all() const { return c_; }
  // Natural angular frequencies of mode k from the model's 2×2 stiffness [rad/s].
  double omega_bending(int k) const;
  double omega_shear(int k) const;

 private:
  Eigen::VectorXd a_, b_, c_;
  double length_ = 0.0, shape_amplitude_ = 0.0;
};

class TorsionModalFamily {
 public:
  TorsionModalFamily() = default;
  // G [Pa], K_r torsion constant [m⁴], rho [kg/m³], I0 polar moment [m⁴].
  // St-Venant torsion modes of the rail [Ling Eq. 12].
  TorsionModalFamily(double G, double K_torsion, double rho, double I0, double length, int modes);
  int modes() const { return static_cast<int>(k_.size()); }
  // Φ_k = amplitude·sin(kπx/l_r) [Ling Eq. 15].
  double shape_amplitude() const { return shape_amplitude_; }  // √(2/(ρI_0·l_r))
  double stiffness(int k) const { return k_[k - 1]; }
  const Eigen::VectorXd& stiffness_all() const { return k_; }
  double omega(int k) const;

 private:
  Eigen::VectorXd k_;
  double shape_amplitude_ = 0.0;
};

}  // namespace ttdyn::track

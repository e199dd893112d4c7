#include "model/track/rail_modal.hpp"

#include <cmath>
#include <stdexcept>

namespace ttdyn::track {

TimoshenkoModalFamily::TimoshenkoModalFamily(double E, double G, double rho, double A, double I,
                                             double kappa, double length, int modes)
    : a_(modes), b_(modes), c_(modes), length_(length) {
  if (modes < 1) throw std::invalid_argument("rail modes: must be >= 1");
  const double rhoA = rho * A, rhoI = rho * I, kGA = kappa * G * A;
  shape_amplitude_ = std::sqrt(2.0 / (rhoA * length));
  const double coupling = kGA / std::sqrt(rhoA * rhoI);
  for (int k = 1; k <= modes; ++k) {
    const double lam = k * M_PI / length;
    a_[k - 1] = kGA / rhoA * lam * lam;
    b_[k - 1] = kGA / rhoI + E * I / rhoI * lam * lam;
    c_[k - 1] = coupling * lam;
  }
}

double TimoshenkoModalFamily::omega_bending(int k) const {
  return std::sqrt(symmetric_2x2_eigenvalues(a(k), b(k), c(k)).low);
}
double TimoshenkoModalFamily::omega_shear(int k) const {
  return std::sqrt(symmetric_2x2_eigenvalues(a(k), b(k), c(k)).high);
}

TorsionModalFamily::TorsionModalFamily(double G, double K_torsion, double rho, double I0,
                                       double length, int modes)
    : k_(modes) {
  if (modes < 1) throw std::invalid_argument("rail torsion modes: must be >= 1");
  shape_amplitude_ = std::sqrt(2.0 / (rho * I0 * length));
  for (int k = 1; k <= modes; ++k) {
    const double lam = k * M_PI / length;
    k_[k - 1] = G * K_torsion / (rho * I0) * lam * lam;
  }
}

double TorsionModalFamily::omega(int k) const { return std::sqrt(stiffness(k)); }

}  // namespace ttdyn::track

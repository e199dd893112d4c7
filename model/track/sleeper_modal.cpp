#include "model/track/sleeper_modal.hpp"

#include <cmath>
#include <stdexcept>

namespace ttdyn::track {
namespace {

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n; Golub–Welsch not needed at n = 8).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) {
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
}

}  // namespace

double free_free_root(int j) {
  if (j < 1) throw std::invalid_argument("free_free_root: j must be >= 1");
  // f(x) = cos x − 1/cosh x has the same roots as cos·cosh − 1 and stays O(1) for large x.
  double x = (2.0 * j + 1.0) * M_PI / 2.0;
  for (int it = 0; it < 60; ++it) {
    const double ch = std::cosh(x);
    const double f = std::cos(x) - 1.0 / ch;
    const double df = -std::sin(x) + std::tanh(x) / ch;
    const double dx = f / df;
    x -= dx;
    if (std::abs(dx) < 1e-15 * x) break;
  }
  return x;
}

double free_free_shape_coefficient(int j) {
  const double x = free_free_root(j);
  return (std::cosh(x) - std::cos(x)) / (std::sinh(x) - std::sin(x));
}

SleeperModal::SleeperModal(const SleeperParameters& p, int modes)
    : mass_(p.mass), length_(p.length), stiffness_(Eigen::VectorXd::Zero(modes)),
      alpha_l_(modes, 0.0), one_minus_c_(modes, 0.0), c_(modes, 0.0) {
  if (modes < 2) throw std::invalid_argument("sleeper modes: must be >= 2 (heave and roll)");
  for (int m = 2; m < modes; ++m) {
    const double x = free_free_root(m - 1);
    alpha_l_[m] = x;
    const double denom = std::sinh(x) - std::sin(x);
    c_[m] = (std::cosh(x) - std::cos(x)) / denom;
    // 1 − C without cancellation: (sinh − sin − cosh + cos)/(sinh − sin), sinh − cosh = −e^{−x}.
    one_minus_c_[m] = (-std::exp(-x) - std::sin(x) + std::cos(x)) / denom;
    const double beta = x / p.length;
    // docs/model.md §14 (Eq. (16)): elastic modal stiffness (α_k/l_s)⁴·E_s·I_s/μ_s.
    stiffness_[m] = std::pow(beta, 4) * p.E * p.I / p.mass_per_length;
  }
  // Shape integrals over each half: composite Gauss–Legendre, 16 panels × 8 points per half.
  std::vector<double> gx, gw;
  gauss_legendre(8, gx, gw);
  const int panels = 16;
  for (int h = 0; h < 2; ++h) {
    gram_[h] = Eigen::MatrixXd::Zero(modes, modes);
    integral_[h] = Eigen::VectorXd::Zero(modes);
    const double y0 = h * 0.5 * length_, span = 0.5 * length_ / panels;
    Eigen::VectorXd z(modes);
    for (int pnl = 0; pnl < panels; ++pnl) {
      for (std::size_t i = 0; i < gx.size(); ++i) {
        const double y = y0 + span * (pnl + 0.5 * (gx[i] + 1.0));
        const double wt = 0.5 * span * gw[i];
        for (int m = 0; m < modes; ++m) z[m] = shape(m, y);
        gram_[h].noalias() += wt * z * z.transpose();
        integral_[h] += wt * z;
      }
    }
  }
}

double SleeperModal::shape(int m, double y) const {
  const double norm = std::sqrt(1.0 / mass_);
  if (m == 0) return norm;
  if (m == 1) return std::sqrt(3.0) * norm * (1.0 - 2.0 * y / length_);
  const double u = alpha_l_[m] * y / length_;
  // cosh u − C sinh u = e^{−u} + (1 − C) sinh u: no cancellation of two huge terms.
  return norm * (std::exp(-u) + one_minus_c_[m] * std::sinh(u) + std::cos(u) - c_[m] * std::sin(u));
}

double SleeperModal::omega(int m) const { return std::sqrt(stiffness_[m]); }

}  // namespace ttdyn::track

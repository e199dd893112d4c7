#pragma once
// The harness's smoke-test model (case H0): a 2-DOF quarter vehicle — sprung mass on a
// spring–damper over an unsprung mass on a linear (bilateral) contact spring–damper — running
// over a rigid base with an irregularity z_r(s). z is downward (docs/model.md §3) and displacements are
// measured from static equilibrium, so gravity only appears in the contact load P.
//   m_s·z̈_s = −k_s(z_s − z_u) − c_s(ż_s − ż_u)
//   m_u·z̈_u =  k_s(z_s − z_u) + c_s(ż_s − ż_u) − k_c(z_u − z_r) − c_c(ż_u − ż_r)
// The contact is kept linear and bilateral so that the closed-form transfer function
// (reference/analytic/quarter_car_transfer.hpp) is exact for it.
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "model/excitation/harmonic_irregularity.hpp"

namespace ttdyn::vehicle {

struct QuarterCarParameters {
  double sprung_mass = 0.0;          // kg
  double unsprung_mass = 0.0;        // kg
  double suspension_stiffness = 0.0; // N/m
  double suspension_damping = 0.0;   // N·s/m
  double contact_stiffness = 0.0;    // N/m
  double contact_damping = 0.0;      // N·s/m
  double gravity = 9.81;             // m/s²

  // Checks every row of quarter_car_parameter_fields(); throws parameters::ParameterError with the
  // key of the first bad field.
  void validate() const;
};

class QuarterCar {
 public:
  // State x = (z_s, z_u).
  QuarterCar(const QuarterCarParameters& p, excitation::HarmonicIrregularity irr, double speed)
      : p_(p), irr_(irr), v_(speed) {
    p_.validate();
    if (!(speed > 0.0)) throw std::invalid_argument("run.speed must be > 0");
  }

  void accelerations(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                     Eigen::VectorXd& a) const {
    const double fs = suspension_force(x, xd);
    const double fc = contact_dynamic_force(t, x, xd);
    a[0] = -fs / p_.sprung_mass;
    a[1] = (fs - fc) / p_.unsprung_mass;
  }

  // Force of the suspension on the unsprung mass, positive downward (compression).
  double suspension_force(const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const {
    return p_.suspension_stiffness * (x[0] - x[1]) + p_.suspension_damping * (xd[0] - xd[1]);
  }
  // Dynamic part of the contact force (positive = more load on the base).
  double contact_dynamic_force(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const {
    const double s = v_ * t;
    return p_.contact_stiffness * (x[1] - irr_.z(s)) +
           p_.contact_damping * (xd[1] - v_ * irr_.dz_ds(s));
  }
  // Total contact load P = static weight + dynamic part.
  double contact_load(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const {
    return (p_.sprung_mass + p_.unsprung_mass) * p_.gravity + contact_dynamic_force(t, x, xd);
  }

  // Highest natural circular frequency (rad/s) of the undamped 2-DOF system, for the Δt check.
  double highest_circular_frequency() const {
    const double ms = p_.sprung_mass, mu = p_.unsprung_mass;
    const double ks = p_.suspension_stiffness, kc = p_.contact_stiffness;
    // det(K − ω²M) = 0: ms·mu·λ² − (ks·mu + (ks + kc)·ms)·λ + ks·kc = 0, λ = ω².
    const double b = ks * mu + (ks + kc) * ms, disc = b * b - 4.0 * ms * mu * ks * kc;
    return std::sqrt((b + std::sqrt(disc)) / (2.0 * ms * mu));
  }
  // Largest modal damping ratio bound (for the stability limit): contact damper on the unsprung mass.
  double unsprung_damping_ratio() const {
    return (p_.suspension_damping + p_.contact_damping) /
           (2.0 * std::sqrt((p_.suspension_stiffness + p_.contact_stiffness) * p_.unsprung_mass));
  }

  double speed() const { return v_; }
  const excitation::HarmonicIrregularity& irregularity() const { return irr_; }
  const QuarterCarParameters& parameters() const { return p_; }

 private:
  QuarterCarParameters p_;
  excitation::HarmonicIrregularity irr_;
  double v_;
};

}  // namespace ttdyn::vehicle
